#pragma once
// A calibrated capture camera in OpenCV conventions (DESIGN.md section 3): pinhole intrinsics
// fx fy cx cy (pixels), distortion k1 k2 p1 p2 k3 (cv::projectPoints' radial-tangential model),
// extrinsics R t mapping world to camera, x_cam = R x_world + t (world in cm, as ICT-FaceKit).
// The camera looks along its +z, image x to the right, y DOWN; pixel (u, v) = (0, 0) is the
// CENTRE of the top-left pixel (OpenCV). Ira's image sampling puts that centre at (0.5, 0.5)
// (ira/image/sampling.h), so an Ira sampling position is (u + 0.5, v + 0.5).
//
// Relation to ira::render::Camera (a symmetric perspective camera looking along its -z with y up,
// Vulkan clip space with y down, pixel centres at +0.5): for a W x H image and vertical field of
// view fov,  fx = fy = (H / 2) / tan(fov / 2),  cx = W / 2 - 0.5,  cy = H / 2 - 0.5,  no
// distortion,  R = diag(1, -1, -1) * V.linear(),  t = diag(1, -1, -1) * V.translation()  with V
// the render camera's view matrix (the flip turns "-z forward, y up" into "+z forward, y down").
//
// Based on: OpenCV camera model (calib3d, "Camera Calibration and 3D Reconstruction");
// course notes lines 530-531 (cameras calibrated for intrinsics and extrinsics after each take).
#include <array>
#include <string>

#include "ira/core/math.h"
#include "ira/render/camera.h"

namespace ira::capture {

struct CaptureCamera {
  std::string name;                     // unique in a capture, e.g. "cam0"
  int width = 0, height = 0;            // pixels, > 0
  double fx = 0, fy = 0;                // focal lengths, pixels, > 0
  double cx = 0, cy = 0;                // principal point, pixels (OpenCV pixel-centre origin)
  std::array<double, 5> distortion{};   // k1, k2, p1, p2, k3 (all 0 = ideal pinhole)
  Mat3d R = Mat3d::Identity();          // world -> camera rotation (orthonormal, det +1)
  Vec3d t = Vec3d::Zero();              // world -> camera translation, cm

  // Camera centre in world coordinates, -R^T t (cm).
  Vec3d centre() const;
  // World point (cm) -> camera coordinates R x + t.
  Vec3d toCamera(const Vec3d& world) const;
  // OpenCV pixel (u, v) of a world point, with distortion. Points at or behind the camera
  // (z <= 0) give NaN.
  Vec2d project(const Vec3d& world) const;
  // Unit world direction of the ray through OpenCV pixel (u, v): the inverse of project's
  // distortion by 10 fixed-point steps (exact for the ideal pinhole).
  Vec3d pixelRay(double u, double v) const;
};

// OpenCV intrinsics/extrinsics of a render camera for a width x height image (see above).
// Contract: width, height > 0; camera as ira::render::Camera's contract.
CaptureCamera cameraFromRender(const render::Camera& camera, int width, int height,
                               std::string name = "cam0");

// The same camera at another image size (e.g. quarter resolution for graph construction):
// fx, fy scaled by newWidth / width and newHeight / height, the principal point mapped so that
// pixel-area geometry is preserved: c' = (c + 0.5) * s - 0.5. Contract: sizes > 0.
CaptureCamera scaleCamera(const CaptureCamera& camera, int newWidth, int newHeight);

}  // namespace ira::capture
