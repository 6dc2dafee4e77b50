#include "ira/capture/facs_static_poses.h"

#include <initializer_list>
#include <string>
#include <utility>

#include "ira/capture/static_poses.h"

namespace ira::capture {
namespace {

// Weights are given for "<shape>" (one shape) or "<shape>_LR" (both sides: <shape>_L and <shape>_R).
StaticPose pose(std::string name, std::initializer_list<std::pair<const char*, float>> weights,
                std::vector<std::string> keyRegions) {
  StaticPose p;
  p.name = std::move(name);
  for (const auto& [shape, weight] : weights) {
    const std::string s = shape;
    if (s.size() > 3 && s.compare(s.size() - 3, 3, "_LR") == 0) {
      const std::string base = s.substr(0, s.size() - 3);
      p.weights[base + "_L"] = weight;
      p.weights[base + "_R"] = weight;
    } else {
      p.weights[s] = weight;
    }
  }
  p.frameStride = 5;
  p.keyRegions = std::move(keyRegions);
  return p;
}

}  // namespace

std::vector<StaticPose> facsStaticPoses() {
  std::vector<StaticPose> poses = defaultStaticPoses();
  const std::vector<StaticPose> more = {
      pose("brow_raise_cheek_puff", {{"browInnerUp_LR", 1.0f}, {"browOuterUp_LR", 1.0f}, {"cheekPuff_LR", 0.8f}},
           {"forehead", "brow_L", "brow_R", "cheek_L", "cheek_R", "mouth"}),
      pose("eyes_wide_jaw_open_wide", {{"eyeWide_LR", 0.8f}, {"jawOpen", 1.0f}}, {"eye_L", "eye_R", "mouth", "chin"}),
      pose("brow_inner_up_frown", {{"browInnerUp_LR", 0.9f}, {"mouthFrown_LR", 0.8f}},
           {"forehead", "brow_L", "brow_R", "mouth", "chin"}),
      pose("nose_wrinkle_upper_lip_up", {{"noseSneer_LR", 0.8f}, {"mouthUpperUp_LR", 0.7f}},
           {"nose", "cheek_L", "cheek_R", "mouth"}),
      pose("brow_down_lip_press", {{"browDown_LR", 0.8f}, {"mouthPress_LR", 0.8f}}, {"brow_L", "brow_R", "mouth"}),
      pose("lower_lip_down", {{"mouthLowerDown_LR", 0.8f}}, {"mouth", "chin"}),
      pose("chin_raise", {{"mouthShrugLower", 0.8f}}, {"mouth", "chin"}),
      pose("lip_stretch", {{"mouthStretch_LR", 0.8f}}, {"mouth", "cheek_L", "cheek_R", "chin"}),
      pose("lip_funnel", {{"mouthFunnel", 0.8f}}, {"mouth"}),
      pose("lip_suck", {{"mouthRollLower", 0.8f}, {"mouthRollUpper", 0.8f}}, {"mouth", "chin"}),
      pose("dimple", {{"mouthDimple_LR", 0.8f}}, {"mouth", "cheek_L", "cheek_R"}),
      pose("jaw_left", {{"jawLeft", 0.7f}}, {"mouth", "chin", "jaw_L", "jaw_R"}),
      pose("jaw_right", {{"jawRight", 0.7f}}, {"mouth", "chin", "jaw_L", "jaw_R"}),
      pose("jaw_forward", {{"jawForward", 0.7f}}, {"mouth", "chin", "jaw_L", "jaw_R"}),
      pose("mouth_left", {{"mouthLeft", 0.8f}}, {"mouth", "chin"}),
      pose("mouth_right", {{"mouthRight", 0.8f}}, {"mouth", "chin"}),
      pose("wink_L_smile_L", {{"eyeBlink_L", 1.0f}, {"mouthSmile_L", 0.8f}}, {"eye_L", "mouth", "cheek_L"}),
      pose("wink_R_smile_R", {{"eyeBlink_R", 1.0f}, {"mouthSmile_R", 0.8f}}, {"eye_R", "mouth", "cheek_R"}),
      pose("brow_outer_up_shrug_upper", {{"browOuterUp_LR", 0.8f}, {"mouthShrugUpper", 0.8f}},
           {"forehead", "brow_L", "brow_R", "mouth"}),
      pose("jaw_half_open", {{"jawOpen", 0.35f}}, {"mouth", "chin"}),
      pose("big_smile", {{"mouthSmile_LR", 1.0f}, {"cheekSquint_LR", 0.6f}, {"jawOpen", 0.25f}},
           {"mouth", "cheek_L", "cheek_R", "chin"}),
      pose("jaw_open_lips_closed", {{"jawOpen", 0.4f}, {"mouthClose", 0.4f}}, {"mouth", "chin"}),
      pose("brow_down_lip_funnel", {{"browDown_LR", 0.6f}, {"mouthFunnel", 0.6f}, {"mouthPucker", 0.3f}},
           {"brow_L", "brow_R", "mouth"}),
  };
  poses.insert(poses.end(), more.begin(), more.end());
  return poses;
}

}  // namespace ira::capture
