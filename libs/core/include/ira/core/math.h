#pragma once
// Math aliases over Eigen used across Ira. Positions are in centimetres (ICT-FaceKit units),
// reported errors in millimetres (DESIGN.md section 3).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ira {

using Vec2f = Eigen::Vector2f;
using Vec3f = Eigen::Vector3f;
using Vec4f = Eigen::Vector4f;
using Vec2d = Eigen::Vector2d;
using Vec3d = Eigen::Vector3d;
using Vec4d = Eigen::Vector4d;
using Vec2i = Eigen::Vector2i;
using Vec3i = Eigen::Vector3i;
using Mat3f = Eigen::Matrix3f;
using Mat4f = Eigen::Matrix4f;
using Mat3d = Eigen::Matrix3d;
using Mat4d = Eigen::Matrix4d;
using Quatf = Eigen::Quaternionf;
using Affine3f = Eigen::Affine3f;
using AlignedBox3f = Eigen::AlignedBox3f;

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace ira
