#pragma once
// A paper-sized static scan set: 30 FACS-inspired poses as ICT-FaceKit expression weights (notes
// line 529: "around 30 poses largely inspired by the Facial Action Coding System (FACS) ...
// selected to span nearly the entire range of possible shapes for each part of the face ... some
// poses with the subject combining FACS action units from the upper and lower half of the face.
// For example, combining eyebrows raise and cheeks puff into a single scan"; line 545: "the 30
// static poses based on FACS ought to span the space of performances").
#include <vector>

#include "ira/capture/capture_folder.h"

namespace ira::capture {

// The 30 poses, in this order (AU = FACS action unit; weights are ICT-FaceKit expression weights,
// _L/_R both sides unless one side is named; every shape is one the ARKit mapping drives, so the
// performances can activate every pose; key regions are the twelve-region names where the pose
// differs from neutral, used by graph_evaluation.h):
//  0-6  defaultStaticPoses() unchanged (neutral; eyes_closed; jaw_open; smile; brow_raise; squint;
//       pucker_brow_down), so captures with either set share poses 0-6.
//  7  brow_raise_cheek_puff      AU1+2+34: browInnerUp, browOuterUp 1.0, cheekPuff 0.8 (the
//                                notes' example); forehead, brow_L/R, cheek_L/R, mouth
//  8  eyes_wide_jaw_open_wide    AU5+27: eyeWide 0.8, jawOpen 1.0; eye_L/R, mouth, chin
//  9  brow_inner_up_frown        AU1+15: browInnerUp 0.9, mouthFrown 0.8; forehead, brow_L/R, mouth, chin
// 10  nose_wrinkle_upper_lip_up  AU9+10: noseSneer 0.8, mouthUpperUp 0.7; nose, cheek_L/R, mouth
// 11  brow_down_lip_press        AU4+24: browDown 0.8, mouthPress 0.8; brow_L/R, mouth
// 12  lower_lip_down             AU16: mouthLowerDown 0.8; mouth, chin
// 13  chin_raise                 AU17: mouthShrugLower 0.8; mouth, chin
// 14  lip_stretch                AU20: mouthStretch 0.8; mouth, cheek_L/R, chin
// 15  lip_funnel                 AU22: mouthFunnel 0.8; mouth
// 16  lip_suck                   AU28: mouthRollLower, mouthRollUpper 0.8; mouth, chin
// 17  dimple                     AU14: mouthDimple 0.8; mouth, cheek_L/R
// 18  jaw_left                   AU30 left: jawLeft 0.7; mouth, chin, jaw_L, jaw_R
// 19  jaw_right                  AU30 right: jawRight 0.7; mouth, chin, jaw_L, jaw_R
// 20  jaw_forward                AU29: jawForward 0.7; mouth, chin, jaw_L, jaw_R
// 21  mouth_left                 mouthLeft 0.8; mouth, chin
// 22  mouth_right                mouthRight 0.8; mouth, chin
// 23  wink_L_smile_L             AU46 + AU12, left side: eyeBlink_L 1.0, mouthSmile_L 0.8; eye_L, mouth, cheek_L
// 24  wink_R_smile_R             the same on the right: eyeBlink_R 1.0, mouthSmile_R 0.8; eye_R, mouth, cheek_R
// 25  brow_outer_up_shrug_upper  AU2 + upper lip shrug: browOuterUp 0.8, mouthShrugUpper 0.8;
//                                forehead, brow_L/R, mouth
// 26  jaw_half_open              AU25+26 partly: jawOpen 0.35; mouth, chin
// 27  big_smile                  AU6+12+25: mouthSmile 1.0, cheekSquint 0.6, jawOpen 0.25;
//                                mouth, cheek_L/R, chin
// 28  jaw_open_lips_closed       jawOpen 0.4 with mouthClose 0.4 (lips together, jaw dropped); mouth, chin
// 29  brow_down_lip_funnel       AU4+22: browDown 0.6, mouthFunnel 0.6, mouthPucker 0.3; brow_L/R, mouth
// Frame stride 5 for all but eyes_closed, which has 1 (notes line 551: "for the eyes-closed scan we
// use every dynamic frame in order to catch rapid eye blinks"). images are left empty (filled by
// the writer). Names are unique.
std::vector<StaticPose> facsStaticPoses();

}  // namespace ira::capture
