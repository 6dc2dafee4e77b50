#pragma once
// A performance as a glTF-ready morph-target animation: the model's expression shapes as morph
// targets, the mapped weights per frame, and the rigid head turn as the node's animation.
// Eye gaze reaches the file through the eyeLook* shapes only (glTF morph targets cannot rotate
// the eyeballs); ira::face::BlendshapeRig's eye rotation is not in it.

#include "ira/face/arkit_mapping.h"
#include "ira/face/face_model.h"
#include "ira/face/morph_animation_gltf.h"
#include "ira/face/performance.h"

namespace ira::face {

// Frames [frameBegin, frameEnd) of `performance`. The result points at model.neutral (keep the
// model alive while writing). Contract: mapped comes from mapToRig(performance, ..., the model's
// expressionNames); 0 <= frameBegin < frameEnd <= performance.frameCount().
MorphAnimation makePerformanceAnimation(const FaceModel& model, const Performance& performance,
                                        const MappedPerformance& mapped, int frameBegin, int frameEnd);

}  // namespace ira::face
