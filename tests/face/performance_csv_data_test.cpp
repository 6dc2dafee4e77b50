#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "ira/face/arkit_mapping.h"
#include "ira/face/performance_csv.h"
#include "test_data.h"

namespace ira::face {
namespace {

std::vector<std::string> ictExpressionNames() {
  std::ifstream in(test::dataPath("ict-facekit/FaceXModel/vertex_indices.json"));
  EXPECT_TRUE(in.good());
  if (!in.good()) return {};
  const nlohmann::json j = nlohmann::json::parse(in);
  return j.at("expressions").get<std::vector<std::string>>();
}

void checkPerformance(const char* file, int frames) {
  Expected<Performance> perf = readPerformanceCsv(test::dataPath(file));
  ASSERT_TRUE(perf) << perf.error().message();
  EXPECT_EQ(perf->frameCount(), frames) << file;
  EXPECT_DOUBLE_EQ(perf->fps, 30.0) << file;  // derived from the timecodes (frames 00..29)
  EXPECT_EQ(perf->shapeNames, arkitShapeNames()) << file;
  EXPECT_EQ(perf->weights.cols(), 52);
  EXPECT_EQ(perf->head.rows(), frames);
  EXPECT_EQ(perf->head.cols(), 3);
  EXPECT_EQ(perf->leftEye.cols(), 3);
  EXPECT_EQ(perf->rightEye.cols(), 3);
  EXPECT_EQ(static_cast<int>(perf->timecodes.size()), frames);
  EXPECT_GE(perf->weights.minCoeff(), 0.0f);
  EXPECT_LE(perf->weights.maxCoeff(), 1.0f);
  EXPECT_GT(perf->weights.maxCoeff(), 0.1f) << "a performance that never moves";
  for (const Eigen::MatrixXf* m : {&perf->head, &perf->leftEye, &perf->rightEye}) {
    EXPECT_TRUE(m->allFinite());
    EXPECT_LT(m->cwiseAbs().maxCoeff(), 1.6f) << "angles must be radians";
  }
  EXPECT_GT(perf->head.cwiseAbs().maxCoeff(), 0.0f) << "head never moves";
  // Frame i is at i / 30 s.
  EXPECT_NEAR(*parseTimecode(perf->timecodes.back(), 30.0), (frames - 1) / 30.0, 1e-9);

  // Mapping onto the ICT-FaceKit expressions leaves only TongueOut unmapped and misses nothing.
  const std::vector<std::string> ict = ictExpressionNames();
  ASSERT_EQ(ict.size(), 53u);
  Expected<MappedPerformance> mapped = mapToRig(*perf, defaultIctMapping(), ict);
  ASSERT_TRUE(mapped) << mapped.error().message();
  EXPECT_EQ(mapped->unmappedShapes, std::vector<std::string>{"TongueOut"});
  EXPECT_TRUE(mapped->missingTargets.empty());
  EXPECT_EQ(mapped->weights.rows(), frames);
  EXPECT_EQ(mapped->weights.cols(), 53);
  const auto col = [&](const std::string& name) {
    return static_cast<Eigen::Index>(std::find(ict.begin(), ict.end(), name) - ict.begin());
  };
  EXPECT_EQ(mapped->weights.col(col("jawOpen")), perf->weights.col(perf->shapeIndex("JawOpen")));
  EXPECT_EQ(mapped->weights.col(col("browInnerUp_R")), perf->weights.col(perf->shapeIndex("BrowInnerUp")));

  // Written back and read again, the file gives the same floats.
  const auto out = test::scratchDir() / "copy.csv";
  ASSERT_TRUE(writePerformanceCsv(out, *perf));
  Expected<Performance> back = readPerformanceCsv(out);
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(back->weights, perf->weights);
  EXPECT_EQ(back->head, perf->head);
  EXPECT_EQ(back->timecodes, perf->timecodes);
}

TEST(PerformanceCsvData, Speech8sLoads) { checkPerformance("performances/speech_8s.csv", 240); }

TEST(PerformanceCsvData, Expressive6sLoads) { checkPerformance("performances/expressive_6s.csv", 180); }

}  // namespace
}  // namespace ira::face
