#include "ira/correspond/occlusion_fill.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ira::correspond {
namespace {

TEST(OcclusionRegions, CoversTheDilatedHullOfAGroupOnly) {
  LandmarkPairs pairs;
  const std::vector<Vec2f> square = {{20.5f, 20.5f}, {40.5f, 20.5f}, {40.5f, 40.5f}, {20.5f, 40.5f}};
  for (int i = 0; i < 4; ++i) {
    pairs.source.push_back(square[std::size_t(i)]);
    pairs.target.push_back(square[std::size_t(i)]);
    pairs.pinned.push_back(false);
    pairs.ids.push_back(60 + i);
  }
  OcclusionFillParams params;
  params.dilation = 0.0f;
  const image::Image r = occlusionRegions(pairs, 64, 64, params);
  EXPECT_EQ(r.at(30, 30), 1.0f);
  EXPECT_EQ(r.at(10, 30), 0.0f);
  EXPECT_EQ(r.at(45, 30), 0.0f);
  params.dilation = 8.0f * 1024.0f / 64.0f;  // 8 px at 64 px
  const image::Image d = occlusionRegions(pairs, 64, 64, params);
  EXPECT_EQ(d.at(45, 30), 1.0f);
  EXPECT_EQ(d.at(55, 30), 0.0f);
  pairs.ids.clear();  // hand-made pairs without ids: no region
  const image::Image none = occlusionRegions(pairs, 64, 64, params);
  for (float v : none.values()) EXPECT_EQ(v, 0.0f);
}

TEST(MembraneFill, ReproducesALinearFieldAndLeavesTheOutsideAlone) {
  image::Image field(48, 40, 2);
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 48; ++x) {
      field.at(x, y, 0) = 0.3f * float(x) - 0.1f * float(y) + 2.0f;
      field.at(x, y, 1) = -0.2f * float(x) + 0.05f * float(y);
    }
  }
  const image::Image truth = field;
  image::Image region(48, 40, 1, 0.0f);
  for (int y = 10; y < 30; ++y) {
    for (int x = 12; x < 36; ++x) {
      region.at(x, y) = 1.0f;
      field.at(x, y, 0) = 100.0f;  // garbage the fill must replace
      field.at(x, y, 1) = -50.0f;
    }
  }
  membraneFill(field, region);
  double maxErr = 0.0;
  for (std::size_t i = 0; i < field.valueCount(); ++i) maxErr = std::max(maxErr, double(std::abs(field.data()[i] - truth.data()[i])));
  EXPECT_LT(maxErr, 0.01);  // linear functions are harmonic
  EXPECT_EQ(field.at(5, 5, 0), truth.at(5, 5, 0));
}

}  // namespace
}  // namespace ira::correspond
