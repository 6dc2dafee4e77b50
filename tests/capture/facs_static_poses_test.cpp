// The 30-pose FACS-inspired static set (facs_static_poses.h): well-formed without the data
// (expression names are ICT-FaceKit shapes that the ARKit mapping drives, key regions are region
// names, names unique, strides as notes line 551), and it extends the default set.
#include "ira/capture/facs_static_poses.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "ira/capture/static_poses.h"
#include "ira/face/arkit_mapping.h"
#include "ira/face/face_regions.h"

namespace ira::capture {
namespace {

std::set<std::string> ictShapesOfTheArkitMapping() {
  std::set<std::string> shapes;
  for (const auto& [arkit, targets] : face::defaultIctMapping().map) {
    for (const face::ArkitTarget& t : targets) shapes.insert(t.shape);
  }
  return shapes;
}

TEST(FacsStaticPoses, ThirtyPosesStartingWithTheDefaultSet) {
  const std::vector<StaticPose> facs = facsStaticPoses();
  const std::vector<StaticPose> defaults = defaultStaticPoses();
  EXPECT_EQ(facs.size(), 30u);
  ASSERT_GE(facs.size(), defaults.size());
  for (std::size_t i = 0; i < defaults.size(); ++i) {
    EXPECT_EQ(facs[i].name, defaults[i].name);
    EXPECT_EQ(facs[i].weights, defaults[i].weights) << facs[i].name;
    EXPECT_EQ(facs[i].frameStride, defaults[i].frameStride) << facs[i].name;
    EXPECT_EQ(facs[i].keyRegions, defaults[i].keyRegions) << facs[i].name;
  }
}

TEST(FacsStaticPoses, NamesUniqueAndOnlyEyesClosedEveryFrame) {
  std::set<std::string> names;
  for (const StaticPose& p : facsStaticPoses()) {
    EXPECT_TRUE(names.insert(p.name).second) << "duplicate name " << p.name;
    EXPECT_FALSE(p.name.empty());
    EXPECT_TRUE(p.images.empty()) << p.name;
    EXPECT_EQ(p.frameStride, p.name == "eyes_closed" ? 1 : 5) << p.name;
  }
  EXPECT_EQ(names.count("eyes_closed"), 1u);
  EXPECT_EQ(names.count("neutral"), 1u);
}

TEST(FacsStaticPoses, ExpressionNamesAreIctShapesAndWeightsInRange) {
  const std::set<std::string> ict = ictShapesOfTheArkitMapping();
  ASSERT_GT(ict.size(), 40u);
  for (const StaticPose& p : facsStaticPoses()) {
    EXPECT_TRUE(p.name == "neutral" || !p.weights.empty()) << p.name;
    for (const auto& [shape, weight] : p.weights) {
      EXPECT_EQ(ict.count(shape), 1u) << p.name << ": '" << shape
                                      << "' is not an ICT-FaceKit shape of the ARKit mapping";
      EXPECT_GT(weight, 0.0f) << p.name << " " << shape;
      EXPECT_LE(weight, 1.0f) << p.name << " " << shape;
    }
  }
}

TEST(FacsStaticPoses, KeyRegionsAreRegionNames) {
  const auto& regionNames = face::faceRegionNames();
  for (const StaticPose& p : facsStaticPoses()) {
    EXPECT_TRUE(p.name == "neutral" || !p.keyRegions.empty()) << p.name;
    std::set<std::string> seen;
    for (const std::string& r : p.keyRegions) {
      EXPECT_TRUE(std::find(regionNames.begin(), regionNames.end(), r) != regionNames.end())
          << p.name << ": '" << r << "' is not a region";
      EXPECT_TRUE(seen.insert(r).second) << p.name << ": region " << r << " twice";
    }
  }
}

// "selected to span nearly the entire range of possible shapes for each part of the face" and
// "combining FACS action units from the upper and lower half of the face" (notes line 529).
TEST(FacsStaticPoses, SpansTheShapesAndCombinesUpperAndLowerFace) {
  const std::vector<StaticPose> facs = facsStaticPoses();
  std::set<std::string> used;
  for (const StaticPose& p : facs) {
    for (const auto& [shape, weight] : p.weights) used.insert(shape);
  }
  // Every shape the performances can drive, gaze (eyeLook*: the eyeballs, not the skin) aside.
  for (const std::string& shape : ictShapesOfTheArkitMapping()) {
    if (shape.rfind("eyeLook", 0) == 0) continue;
    EXPECT_EQ(used.count(shape), 1u) << shape << " is in no pose";
  }
  auto upper = [](const std::string& s) { return s.rfind("brow", 0) == 0 || s.rfind("eye", 0) == 0; };
  auto lower = [](const std::string& s) {
    return s.rfind("mouth", 0) == 0 || s.rfind("jaw", 0) == 0 || s.rfind("cheekPuff", 0) == 0;
  };
  int combined = 0;
  for (const StaticPose& p : facs) {
    bool u = false, l = false;
    for (const auto& [shape, weight] : p.weights) u = u || upper(shape), l = l || lower(shape);
    combined += u && l ? 1 : 0;
  }
  EXPECT_GE(combined, 6);
  // No two scans are the same pose.
  for (std::size_t i = 0; i < facs.size(); ++i) {
    for (std::size_t j = i + 1; j < facs.size(); ++j) {
      EXPECT_NE(facs[i].weights, facs[j].weights) << facs[i].name << " " << facs[j].name;
    }
  }
}

}  // namespace
}  // namespace ira::capture
