#include "ira/correspond/fill_unknown.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace ira::correspond {
namespace {

image::Image linearField(int w, int h) {
  image::Image field(w, h, 2);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      field.at(x, y, 0) = 0.3f * float(x) - 0.1f * float(y) + 2.0f;
      field.at(x, y, 1) = -0.2f * float(x) + 0.05f * float(y);
    }
  }
  return field;
}

TEST(FillUnknown, RecoversALinearFieldInsideAHoleAndKeepsTheKnownPixels) {
  const image::Image truth = linearField(96, 80);
  image::Image field = truth;
  image::Image known(96, 80, 1, 1.0f);
  for (int y = 20; y < 60; ++y) {
    for (int x = 25; x < 75; ++x) {
      known.at(x, y) = 0.0f;
      field.at(x, y, 0) = 100.0f;  // garbage the fill must replace
      field.at(x, y, 1) = -50.0f;
    }
  }
  fillUnknown(field, known, 40);
  double maxKnown = 0.0, maxHole = 0.0;
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 96; ++x) {
      for (int c = 0; c < 2; ++c) {
        const double e = std::abs(double(field.at(x, y, c)) - double(truth.at(x, y, c)));
        (known.at(x, y) >= 0.5f ? maxKnown : maxHole) = std::max(known.at(x, y) >= 0.5f ? maxKnown : maxHole, e);
      }
    }
  }
  EXPECT_EQ(maxKnown, 0.0);
  // A harmonic fill reproduces a linear field; the pyramid start and 40 sweeps get close to it
  // (the garbage was 100 away).
  EXPECT_LT(maxHole, 0.5);
}

TEST(FillUnknown, FillsFromFewScatteredKnownPixelsWithinTheirRange) {
  image::Image field(64, 48, 1, 7.0f);
  image::Image known(64, 48, 1, 0.0f);
  known.at(3, 3) = 1.0f;
  field.at(3, 3) = 1.0f;
  known.at(60, 44) = 1.0f;
  field.at(60, 44) = 3.0f;
  fillUnknown(field, known);
  EXPECT_EQ(field.at(3, 3), 1.0f);
  EXPECT_EQ(field.at(60, 44), 3.0f);
  for (float v : field.values()) {
    EXPECT_GE(v, 1.0f - 1e-4f);  // maximum principle: no value outside the known range
    EXPECT_LE(v, 3.0f + 1e-4f);
  }
  EXPECT_LT(field.at(10, 8), field.at(55, 40));  // nearer the 1 than the 3
}

TEST(FillUnknown, NothingKnownGivesZeroAndEverythingKnownIsUnchanged) {
  image::Image field = linearField(17, 9);
  const image::Image copy = field;
  fillUnknown(field, image::Image(17, 9, 1, 1.0f));
  EXPECT_EQ(field.values(), copy.values());
  fillUnknown(field, image::Image(17, 9, 1, 0.0f));
  EXPECT_TRUE(std::all_of(field.values().begin(), field.values().end(), [](float v) { return v == 0.0f; }));
}

}  // namespace
}  // namespace ira::correspond
