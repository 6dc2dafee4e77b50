#pragma once
// One frame of an ARKit-style performance as a rig pose: the mapped blendshape weights, the eye
// gaze and the rigid head rotation.

#include "ira/core/math.h"
#include "ira/face/arkit_mapping.h"
#include "ira/face/blendshape_rig.h"
#include "ira/face/face_model.h"
#include "ira/face/performance.h"

namespace ira::face {

// The point the head turns about: the centroid of the model's rigid (skull) vertices, or of all
// vertices when it has none. Centimetres.
Vec3f headPivot(const FaceModel& model);

// Rigid head rotation from Live Link Face angles (radians): yaw about +y, pitch about +x, roll
// about +z, composed R = Ry(yaw) Rx(pitch) Rz(roll), about `pivot`.
Affine3f headTransform(float yaw, float pitch, float roll, const Vec3f& pivot);

// Fills `pose` for frame f: expression weights from mapped.weights (row f), eye yaw/pitch from
// the performance's LeftEye/RightEye columns, head from its Head columns about `pivot`.
// Contract: 0 <= f < performance.frameCount() == mapped.weights.rows().
void poseFromPerformance(const Performance& performance, const MappedPerformance& mapped, int f,
                         const Vec3f& pivot, RigPose& pose);

}  // namespace ira::face
