#include "ira/face/face_model.h"

#include <cmath>

#include "ira/core/check.h"

namespace ira::face {

SparseDelta makeSparseDelta(const std::vector<Vec3f>& neutral, const std::vector<Vec3f>& shape,
                            float threshold) {
  IRA_CHECK(neutral.size() == shape.size(), "makeSparseDelta: shape and neutral sizes differ");
  IRA_CHECK(threshold >= 0.0f, "makeSparseDelta: threshold must be >= 0");
  SparseDelta delta;
  for (std::size_t v = 0; v < neutral.size(); ++v) {
    const Vec3f d = shape[v] - neutral[v];
    if (d.cwiseAbs().maxCoeff() > threshold) {
      delta.vertices.push_back(static_cast<std::uint32_t>(v));
      delta.offsets.push_back(d);
    }
  }
  return delta;
}

int FaceModel::expressionIndex(std::string_view name) const {
  for (std::size_t i = 0; i < expressionNames.size(); ++i)
    if (expressionNames[i] == name) return static_cast<int>(i);
  return -1;
}

int FaceModel::identityIndex(std::string_view name) const {
  for (std::size_t i = 0; i < identityNames.size(); ++i)
    if (identityNames[i] == name) return static_cast<int>(i);
  return -1;
}

const GeometryPart* FaceModel::part(std::string_view name) const {
  for (const GeometryPart& p : parts)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<GeometryPart> ictGeometryParts() {
  // README ranges [a:b] are inclusive; stored half-open.
  struct Row {
    const char* name;
    std::uint32_t v0, v1, f0, f1;
  };
  static constexpr Row kRows[] = {
      {"Face", 0, 9408, 0, 9229},
      {"Head and Neck", 9409, 11247, 9230, 11143},
      {"Mouth socket", 11248, 13293, 11144, 13225},
      {"Eye socket left", 13294, 13677, 13226, 13629},
      {"Eye socket right", 13678, 14061, 13630, 14033},
      {"Gums and tongue", 14062, 17038, 14034, 17005},
      {"Teeth", 17039, 21450, 17006, 21495},
      {"Eyeball left", 21451, 23020, 21496, 23093},
      {"Eyeball right", 23021, 24590, 23094, 24691},
      {"Lacrimal fluid left", 24591, 24794, 24692, 24854},
      {"Lacrimal fluid right", 24795, 24998, 24855, 25017},
      {"Eye blend left", 24999, 25022, 25018, 25032},
      {"Eye blend right", 25023, 25046, 25033, 25047},
      {"Eye occlusion left", 25047, 25198, 25048, 25175},
      {"Eye occlusion right", 25199, 25350, 25176, 25303},
      {"Eyelashes left", 25351, 26034, 25304, 25843},
      {"Eyelashes right", 26035, 26718, 25844, 26383},
      {"Narrow face area", 0, 6705, 0, 6559},
      {"Sclera left", 21451, 22220, 21496, 22295},
      {"Iris left", 22221, 23020, 22296, 23093},
      {"Sclera right", 23021, 23790, 23094, 23893},
      {"Iris right", 23791, 24590, 23894, 24691},
  };
  std::vector<GeometryPart> parts;
  for (const Row& r : kRows) parts.push_back({r.name, r.v0, r.v1 + 1, r.f0, r.f1 + 1});
  return parts;
}

std::vector<std::uint32_t> ictLandmarks68() {
  return {1225, 1888, 1052, 367,  1719, 1722, 2199, 1447, 966,  3661, 4390, 3927, 3924, 2608,
          3272, 4088, 3443, 268,  493,  1914, 2044, 1401, 3615, 4240, 4114, 2734, 2509, 978,
          4527, 4942, 4857, 1140, 2075, 1147, 4269, 3360, 1507, 1542, 1537, 1528, 1518, 1511,
          3742, 3751, 3756, 3721, 3725, 3732, 5708, 5695, 2081, 0,    4275, 6200, 6213, 6346,
          6461, 5518, 5957, 5841, 5702, 5711, 5533, 6216, 6207, 6470, 5517, 5966};
}

}  // namespace ira::face
