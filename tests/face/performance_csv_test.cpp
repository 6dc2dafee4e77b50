#include "ira/face/performance_csv.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "ira/core/atomic_file.h"
#include "test_data.h"

namespace ira::face {
namespace {
namespace fs = std::filesystem;

const char* kAngles = "HeadYaw,HeadPitch,HeadRoll,LeftEyeYaw,LeftEyePitch,LeftEyeRoll,RightEyeYaw,RightEyePitch,RightEyeRoll";

std::string header(const std::string& extra = "") {
  std::string h = "Timecode,BlendShapeCount";
  for (const std::string& n : arkitShapeNames()) h += "," + n;
  return h + extra + "," + kAngles;
}

// A row with weight value w for every shape except JawOpen (0.5) and angles 0.01 * (k + 1).
std::string row(const std::string& timecode, int count = 61, const std::string& jaw = "0.50000",
                const std::string& weight = "0.25000") {
  std::string r = timecode + "," + std::to_string(count);
  for (const std::string& n : arkitShapeNames()) r += "," + (n == "JawOpen" ? jaw : weight);
  for (int k = 0; k < 9; ++k) r += "," + std::to_string(0.01 * (k + 1));
  return r;
}

fs::path writeCsv(const std::string& name, const std::string& text) {
  fs::path p = test::scratchDir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string errorOf(const fs::path& p) {
  Expected<Performance> perf = readPerformanceCsv(p);
  EXPECT_FALSE(perf.ok()) << "expected an error reading " << p;
  return perf.ok() ? std::string() : perf.error().message();
}

TEST(PerformanceCsv, ParsesValuesByColumnName) {
  const fs::path p = writeCsv("ok.csv", header() + "\n" + row("00:00:00:00.000") + "\n" +
                                            row("00:00:00:01.033", 61, "0.75000") + "\n");
  Expected<Performance> perf = readPerformanceCsv(p);
  ASSERT_TRUE(perf) << perf.error().message();
  EXPECT_EQ(perf->frameCount(), 2);
  ASSERT_EQ(perf->shapeNames, arkitShapeNames());
  EXPECT_DOUBLE_EQ(perf->fps, 30.0);  // does not cross a second: default
  const int jaw = perf->shapeIndex("JawOpen");
  ASSERT_EQ(jaw, 17);
  EXPECT_EQ(perf->shapeIndex("NoSuchShape"), -1);
  EXPECT_FLOAT_EQ(perf->weights(0, jaw), 0.5f);
  EXPECT_FLOAT_EQ(perf->weights(1, jaw), 0.75f);
  EXPECT_FLOAT_EQ(perf->weights(1, 0), 0.25f);
  EXPECT_FLOAT_EQ(perf->head(0, 0), 0.01f);
  EXPECT_FLOAT_EQ(perf->head(0, 2), 0.03f);
  EXPECT_FLOAT_EQ(perf->leftEye(1, 0), 0.04f);
  EXPECT_FLOAT_EQ(perf->rightEye(1, 2), 0.09f);
  EXPECT_EQ(perf->timecodes[1], "00:00:00:01.033");
}

TEST(PerformanceCsv, ToleratesCrlfAndBlankLinesAndDerivesFps) {
  std::string text = header() + "\r\n";
  for (int f = 0; f < 62; ++f) text += row(formatTimecode(f / 60.0, 60)) + "\r\n";
  text += "\r\n";
  Expected<Performance> perf = readPerformanceCsv(writeCsv("crlf.csv", text));
  ASSERT_TRUE(perf) << perf.error().message();
  EXPECT_EQ(perf->frameCount(), 62);
  EXPECT_DOUBLE_EQ(perf->fps, 60.0);  // frames 00..59 within a second
  CsvReadOptions forced;
  forced.fps = 24;
  EXPECT_DOUBLE_EQ(readPerformanceCsv(writeCsv("crlf.csv", text), forced)->fps, 24.0);
}

TEST(PerformanceCsv, WriteReadRoundTripIsExact) {
  Performance perf;
  perf.shapeNames = arkitShapeNames();
  const int n = 7;
  perf.weights.resize(n, 52);
  perf.head.resize(n, 3);
  perf.leftEye.resize(n, 3);
  perf.rightEye.resize(n, 3);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < 52; ++c) perf.weights(r, c) = static_cast<float>((r * 53 + c * 7) % 101) / 100.0f * 0.99f + 1e-7f * c;
    for (int c = 0; c < 3; ++c) {
      perf.head(r, c) = -0.3f + 0.0123456789f * static_cast<float>(r + c);
      perf.leftEye(r, c) = 0.1f / static_cast<float>(r + c + 1);
      perf.rightEye(r, c) = -1e-6f * static_cast<float>(r * c);
    }
  }
  const fs::path dir = test::scratchDir();
  const fs::path a = dir / "a.csv";
  ASSERT_TRUE(writePerformanceCsv(a, perf));
  Expected<Performance> back = readPerformanceCsv(a);
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(back->shapeNames, perf.shapeNames);
  EXPECT_EQ(back->weights, perf.weights);
  EXPECT_EQ(back->head, perf.head);
  EXPECT_EQ(back->leftEye, perf.leftEye);
  EXPECT_EQ(back->rightEye, perf.rightEye);
  EXPECT_EQ(back->timecodes[3], "00:00:00:03.100");
  // Writing what was read reproduces the file byte for byte.
  const fs::path b = dir / "b.csv";
  ASSERT_TRUE(writePerformanceCsv(b, *back));
  EXPECT_EQ(*readTextFile(a), *readTextFile(b));
  // Values that have 5 decimals are printed like Live Link Face prints them.
  EXPECT_NE(readTextFile(a)->find(",0.09900,"), std::string::npos);
}

TEST(PerformanceCsv, FiveDecimalInputIsRewrittenIdentically) {
  const std::string text = header() + "\n" + row("00:00:00:00.000", 61, "0.12345", "0.00013") + "\n";
  const fs::path in = writeCsv("in.csv", text);
  Expected<Performance> perf = readPerformanceCsv(in);
  ASSERT_TRUE(perf) << perf.error().message();
  const fs::path out = test::scratchDir() / "out.csv";
  ASSERT_TRUE(writePerformanceCsv(out, *perf));
  Expected<std::string> written = readTextFile(out);
  ASSERT_TRUE(written);
  EXPECT_NE(written->find(",0.12345,"), std::string::npos);
  EXPECT_NE(written->find(",0.00013,"), std::string::npos);
  EXPECT_NE(written->find(",0.01000,"), std::string::npos);
}

TEST(PerformanceCsv, MissingHeaderColumnIsNamed) {
  std::string h = header();
  h.replace(h.find(",HeadYaw"), 8, "");
  const std::string msg = errorOf(writeCsv("nohead.csv", h + "\n"));
  EXPECT_NE(msg.find("nohead.csv: header: missing column 'HeadYaw'"), std::string::npos) << msg;
  std::string h2 = header();
  h2.replace(h2.find(",JawOpen"), 8, "");
  const std::string msg2 = errorOf(writeCsv("nojaw.csv", h2 + "\n"));
  EXPECT_NE(msg2.find("header: missing column 'JawOpen'"), std::string::npos) << msg2;
}

TEST(PerformanceCsv, WrongValueCountNamesTheLine) {
  std::string bad = row("00:00:00:01.033");
  bad = bad.substr(0, bad.rfind(','));
  bad = bad.substr(0, bad.rfind(','));
  const std::string msg =
      errorOf(writeCsv("short.csv", header() + "\n" + row("00:00:00:00.000") + "\n" + bad + "\n"));
  EXPECT_NE(msg.find("short.csv:3: expected 63 values, got 61"), std::string::npos) << msg;
}

TEST(PerformanceCsv, NonNumericValueNamesLineAndColumn) {
  const std::string msg = errorOf(writeCsv("abc.csv", header() + "\n" + row("00:00:00:00.000", 61, "abc") + "\n"));
  EXPECT_NE(msg.find("abc.csv:2: 'JawOpen (column 20)': expected a number, got 'abc'"), std::string::npos) << msg;
}

TEST(PerformanceCsv, NanAndInfinityAreErrors) {
  EXPECT_NE(errorOf(writeCsv("nan.csv", header() + "\n" + row("00:00:00:00.000", 61, "nan") + "\n"))
                .find(":2: 'JawOpen (column 20)': expected a number, got 'nan'"),
            std::string::npos);
  EXPECT_NE(errorOf(writeCsv("inf.csv", header() + "\n" + row("00:00:00:00.000", 61, "inf") + "\n"))
                .find("got 'inf'"),
            std::string::npos);
}

TEST(PerformanceCsv, BlendShapeCountMustAgreeWithHeader) {
  const std::string msg = errorOf(writeCsv("count.csv", header() + "\n" + row("00:00:00:00.000", 60) + "\n"));
  EXPECT_NE(msg.find("count.csv:2: 'BlendShapeCount (column 2)': says 60 values follow, but the header has 61"),
            std::string::npos)
      << msg;
}

TEST(PerformanceCsv, EmptyFileAndHeaderOnlyAreErrors) {
  EXPECT_NE(errorOf(writeCsv("empty.csv", "")).find("empty.csv: empty file"), std::string::npos);
  EXPECT_NE(errorOf(writeCsv("blank.csv", "\r\n\n")).find("empty file"), std::string::npos);
  EXPECT_NE(errorOf(writeCsv("hdr.csv", header() + "\n")).find("hdr.csv: no frames"), std::string::npos);
  EXPECT_FALSE(readPerformanceCsv(test::scratchDir() / "does_not_exist.csv").ok());
}

TEST(PerformanceCsv, MalformedTimecodeIsAnError) {
  const std::string msg = errorOf(writeCsv("tc.csv", header() + "\n" + row("00:00:xx:00.000") + "\n"));
  EXPECT_NE(msg.find("tc.csv:2: 'Timecode (column 1)': expected a timecode"), std::string::npos) << msg;
}

TEST(PerformanceCsv, OutOfRangeWeightsAreClamped) {
  Expected<Performance> perf = readPerformanceCsv(
      writeCsv("range.csv", header() + "\n" + row("00:00:00:00.000", 61, "1.20000", "-0.00002") + "\n"));
  ASSERT_TRUE(perf) << perf.error().message();
  EXPECT_EQ(perf->weights(0, perf->shapeIndex("JawOpen")), 1.0f);
  EXPECT_EQ(perf->weights(0, 0), 0.0f);
  EXPECT_GE(perf->weights.minCoeff(), 0.0f);
  EXPECT_LE(perf->weights.maxCoeff(), 1.0f);
}

TEST(PerformanceCsv, UnknownColumnsAreKeptAsExtraShapes) {
  std::string r = row("00:00:00:00.000", 62);
  // Insert the extra value after the 52 ARKit weights (before the 9 angles).
  size_t pos = r.size();
  for (int k = 0; k < 9; ++k) pos = r.rfind(',', pos - 1);
  r.insert(pos, ",0.40000");
  Expected<Performance> perf = readPerformanceCsv(writeCsv("extra.csv", header(",MyCustomShape") + "\n" + r + "\n"));
  ASSERT_TRUE(perf) << perf.error().message();
  ASSERT_EQ(perf->shapeNames.size(), 53u);
  EXPECT_EQ(perf->shapeNames.back(), "MyCustomShape");
  EXPECT_FLOAT_EQ(perf->weights(0, 52), 0.4f);
  EXPECT_FLOAT_EQ(perf->head(0, 0), 0.01f);
}

TEST(PerformanceCsv, DuplicateColumnIsAnError) {
  const std::string msg = errorOf(writeCsv("dup.csv", header(",JawOpen") + "\n"));
  EXPECT_NE(msg.find("column 'JawOpen' appears twice"), std::string::npos) << msg;
}

TEST(Timecode, ParsesAndFormatsLiveLinkFaceTimecodes) {
  EXPECT_DOUBLE_EQ(*parseTimecode("00:00:00:00.000", 30), 0.0);
  EXPECT_NEAR(*parseTimecode("00:00:01:03.100", 30), 1.1, 1e-12);
  EXPECT_NEAR(*parseTimecode("01:02:03:15", 30), 3723.5, 1e-12);
  EXPECT_FALSE(parseTimecode("00:00:00", 30));
  EXPECT_FALSE(parseTimecode("00:00:00:00.", 30));
  EXPECT_FALSE(parseTimecode("00:00:00:00.000x", 30));
  EXPECT_FALSE(parseTimecode("00:61:00:00", 30));
  EXPECT_EQ(formatTimecode(1.0 / 30, 30), "00:00:00:01.033");
  EXPECT_EQ(formatTimecode(2.0 / 30, 30), "00:00:00:02.066");
  EXPECT_EQ(formatTimecode(3.0 / 30, 30), "00:00:00:03.100");
  EXPECT_EQ(formatTimecode(29.0 / 30, 30), "00:00:00:29.966");
  EXPECT_EQ(formatTimecode(3723.5, 30), "01:02:03:15.500");
  for (int f = 0; f < 300; ++f) {
    EXPECT_NEAR(*parseTimecode(formatTimecode(f / 30.0, 30), 30), f / 30.0, 1e-9) << f;
  }
}

}  // namespace
}  // namespace ira::face
