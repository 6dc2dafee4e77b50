#include "ira/face/resample.h"

#include <gtest/gtest.h>

namespace ira::face {
namespace {

Performance makePerf(int frames, double fps) {
  Performance perf;
  perf.fps = fps;
  perf.shapeNames = {"A", "B"};
  perf.weights.resize(frames, 2);
  perf.head.resize(frames, 3);
  perf.leftEye.resize(frames, 3);
  perf.rightEye.resize(frames, 3);
  for (int i = 0; i < frames; ++i) perf.timecodes.push_back(formatTimecode(i / fps, fps));
  return perf;
}

TEST(Resample, FrameCountIsFloorOfDurationTimesFpsPlusOne) {
  EXPECT_EQ(resample(makePerf(31, 30), 60).frameCount(), 61);
  EXPECT_EQ(resample(makePerf(31, 30), 24).frameCount(), 25);   // 1 s
  EXPECT_EQ(resample(makePerf(30, 30), 24).frameCount(), 24);   // 29/30 s * 24 = 23.2
  EXPECT_EQ(resample(makePerf(240, 30), 60).frameCount(), 479);
  EXPECT_EQ(resample(makePerf(1, 30), 60).frameCount(), 1);
  EXPECT_EQ(resample(makePerf(0, 30), 60).frameCount(), 0);
}

TEST(Resample, ConstantStaysConstant) {
  Performance perf = makePerf(20, 30);
  perf.weights.col(0).setConstant(0.3f);
  perf.weights.col(1).setConstant(1.0f);
  perf.head.setConstant(-0.2f);
  perf.leftEye.setConstant(0.05f);
  perf.rightEye.setConstant(0.07f);
  for (double fps : {24.0, 25.0, 48.0, 60.0, 59.94, 7.0}) {
    const Performance out = resample(perf, fps);
    EXPECT_EQ(out.fps, fps);
    EXPECT_EQ(out.shapeNames, perf.shapeNames);
    EXPECT_NEAR((out.weights.col(0).array() - 0.3f).abs().maxCoeff(), 0.0f, 1e-6f) << fps;
    EXPECT_NEAR((out.weights.col(1).array() - 1.0f).abs().maxCoeff(), 0.0f, 1e-6f) << fps;
    EXPECT_NEAR((out.head.array() + 0.2f).abs().maxCoeff(), 0.0f, 1e-6f) << fps;
    EXPECT_NEAR((out.rightEye.array() - 0.07f).abs().maxCoeff(), 0.0f, 1e-6f) << fps;
    EXPECT_EQ(static_cast<int>(out.timecodes.size()), out.frameCount());
  }
}

TEST(Resample, LinearRampStaysLinear) {
  const int n = 31;
  Performance perf = makePerf(n, 30);
  for (int i = 0; i < n; ++i) {
    const double t = i / 30.0;
    perf.weights(i, 0) = static_cast<float>(t);          // 0..1 over one second
    perf.weights(i, 1) = static_cast<float>(1.0 - t);
    perf.head.row(i).setConstant(static_cast<float>(0.1 - 0.3 * t));
    perf.leftEye.row(i).setConstant(static_cast<float>(0.2 * t));
    perf.rightEye.row(i).setConstant(static_cast<float>(-0.2 * t));
  }
  for (double fps : {24.0, 60.0, 100.0}) {
    const Performance out = resample(perf, fps);
    for (int i = 0; i < out.frameCount(); ++i) {
      const double t = i / fps;
      EXPECT_NEAR(out.weights(i, 0), t, 1e-5) << fps << " " << i;
      EXPECT_NEAR(out.weights(i, 1), 1.0 - t, 1e-5);
      EXPECT_NEAR(out.head(i, 1), 0.1 - 0.3 * t, 1e-5);
      EXPECT_NEAR(out.leftEye(i, 2), 0.2 * t, 1e-5);
      EXPECT_NEAR(out.rightEye(i, 0), -0.2 * t, 1e-5);
    }
  }
}

TEST(Resample, UpAndDownRecoversTheFrames) {
  const int n = 45;
  Performance perf = makePerf(n, 30);
  for (int i = 0; i < n; ++i) {
    perf.weights(i, 0) = static_cast<float>((i * 37) % 100) / 100.0f;
    perf.weights(i, 1) = static_cast<float>((i * 11) % 17) / 17.0f;
    for (int c = 0; c < 3; ++c) {
      perf.head(i, c) = 0.01f * static_cast<float>(((i + c) * 7) % 13) - 0.05f;
      perf.leftEye(i, c) = 0.02f * static_cast<float>((i * c) % 5);
      perf.rightEye(i, c) = -0.03f * static_cast<float>((i + 2 * c) % 3);
    }
  }
  const Performance up = resample(perf, 60);
  ASSERT_EQ(up.frameCount(), 2 * n - 1);
  const Performance back = resample(up, 30);
  ASSERT_EQ(back.frameCount(), n);
  EXPECT_EQ(back.weights, perf.weights);
  EXPECT_EQ(back.head, perf.head);
  EXPECT_EQ(back.leftEye, perf.leftEye);
  EXPECT_EQ(back.rightEye, perf.rightEye);
  EXPECT_EQ(back.timecodes, perf.timecodes);
  // The in-between 60 fps frames are midpoints.
  EXPECT_NEAR(up.weights(1, 0), 0.5f * (perf.weights(0, 0) + perf.weights(1, 0)), 1e-6f);
  EXPECT_EQ(up.timecodes[1], "00:00:00:01.016");
  EXPECT_EQ(up.timecodes[60], "00:00:01:00.000");
}

TEST(Resample, KeepsTheStartTimecode) {
  Performance perf = makePerf(3, 30);
  perf.weights.setZero();
  perf.head.setZero();
  perf.leftEye.setZero();
  perf.rightEye.setZero();
  perf.timecodes = {"10:20:30:15.500", "10:20:30:16.533", "10:20:30:17.566"};
  const Performance out = resample(perf, 60);
  ASSERT_EQ(out.frameCount(), 5);
  EXPECT_EQ(out.timecodes[0], "10:20:30:30.500");
  EXPECT_EQ(out.timecodes[4], "10:20:30:34.566");
}

TEST(Resample, RejectsNonPositiveFps) {
  EXPECT_ANY_THROW((void)resample(makePerf(3, 30), 0));
  Performance bad = makePerf(3, 30);
  bad.fps = 0;
  EXPECT_ANY_THROW((void)resample(bad, 30));
}

}  // namespace
}  // namespace ira::face
