#pragma once
// The static expression poses of a synthetic capture, as ICT-FaceKit expression weights: a
// 7-pose FACS-inspired subset of the paper's ~30 scans (notes lines 513-514: "around 30 poses
// largely inspired by FACS ... combining action units from the upper and lower half of the
// face"); the paper-sized 30-pose set is facs_static_poses.h.
#include <vector>

#include "ira/capture/capture_folder.h"

namespace ira::capture {

// neutral; eyes_closed (eyeBlink_L/R 1, frame_stride 1: notes line 549); jaw_open (jawOpen 0.7);
// smile (mouthSmile_L/R 0.8); brow_raise (browInnerUp_L/R, browOuterUp_L/R 0.8); squint
// (eyeSquint_L/R 0.8, cheekSquint_L/R 0.5); pucker (mouthPucker 0.8, with brows down
// browDown_L/R 0.6, an upper/lower combination as in the paper). Each with the regions in which
// it differs from neutral (key_regions). images are left empty (filled by the writer).
std::vector<StaticPose> defaultStaticPoses();

}  // namespace ira::capture
