#pragma once
// A facial performance: per-frame ARKit-style blendshape weights plus head and eye rotations, in
// the layout the Live Link Face app exports (DESIGN.md section 3).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace ira::face {

// The 52 ARKit blendshape names in the column order Live Link Face writes them.
const std::vector<std::string>& arkitShapeNames();

// One recorded performance. All matrices have frameCount() rows.
//
// Angles are in radians, exactly as Live Link Face exports them (no conversion is applied):
//  - head: columns yaw, pitch, roll (HeadYaw, HeadPitch, HeadRoll) of the head relative to the
//    phone camera; yaw turns about the vertical axis, pitch nods about the horizontal axis,
//    roll tilts about the viewing axis. The signs are those of the app's export (ARKit's
//    right-handed, y-up face-anchor frame); Ira does not flip them.
//  - leftEye / rightEye: columns yaw, pitch, roll (LeftEyeYaw, ... RightEyeRoll) of each eye
//    relative to the head, same conventions. "Left" is the performer's left, as in ARKit.
struct Performance {
  // Frames per second of the rows (default 30, Live Link Face's usual rate). > 0.
  double fps = 30;
  // The blendshape column names in file order (the 52 ARKit names for a Live Link Face file,
  // plus any extra shape columns the file carried).
  std::vector<std::string> shapeNames;
  // One timecode per frame, "HH:MM:SS:FF.mmm" (FF = frame within the second at fps,
  // mmm = milliseconds within the second). May be empty for a synthetic performance.
  std::vector<std::string> timecodes;
  // #frames × #shapes, column j is shapeNames[j]; values in [0, 1].
  Eigen::MatrixXf weights;
  // #frames × 3: yaw, pitch, roll in radians.
  Eigen::MatrixXf head;
  // #frames × 3 each: yaw, pitch, roll in radians.
  Eigen::MatrixXf leftEye;
  Eigen::MatrixXf rightEye;

  // Number of frames (rows of weights).
  int frameCount() const { return static_cast<int>(weights.rows()); }
  // Index of a shape column by exact (case-sensitive) name, or -1 when absent.
  int shapeIndex(std::string_view name) const;
};

// Parses a Live Link Face timecode "HH:MM:SS:FF" or "HH:MM:SS:FF.mmm" into seconds,
// HH*3600 + MM*60 + SS + FF/fps (the .mmm part, the app's rounded milliseconds, is checked for
// syntax but not used). Empty when the text is not of that form or fps <= 0.
std::optional<double> parseTimecode(std::string_view text, double fps);

// Formats seconds (>= 0) as "HH:MM:SS:FF.mmm" at fps (> 0): FF = floor(fraction * fps),
// mmm = floor(fraction * 1000), as Live Link Face writes them (frame 1 at 30 fps is "...:01.033").
std::string formatTimecode(double seconds, double fps);

}  // namespace ira::face
