#include "ira/flow/flo_io.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>

#include "ira/flow/flow_field.h"
#include "test_data.h"

namespace ira::flow {
namespace {

void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string header(float tag, std::int32_t w, std::int32_t h) {
  std::string bytes(12, '\0');
  std::memcpy(bytes.data(), &tag, 4);
  std::memcpy(bytes.data() + 4, &w, 4);
  std::memcpy(bytes.data() + 8, &h, 4);
  return bytes;
}

// Expects readFlo(path) to fail with kInvalidInput, naming the file and containing `what`.
void expectBad(const std::filesystem::path& path, const std::string& what) {
  const Expected<image::Image> r = readFlo(path);
  ASSERT_FALSE(r.ok()) << path;
  EXPECT_EQ(r.error().code(), ErrorCode::kInvalidInput);
  EXPECT_NE(r.error().message().find(path.filename().string()), std::string::npos)
      << r.error().message();
  EXPECT_NE(r.error().message().find(what), std::string::npos) << r.error().message();
}

TEST(FloIo, RoundTripIsBitExact) {
  image::Image flow = makeFlowField(13, 7);
  for (std::size_t i = 0; i < flow.valueCount(); ++i) {
    flow.data()[i] = static_cast<float>(i) * 0.37f - 11.3f + 1e-7f * static_cast<float>(i * i);
  }
  flow.at(3, 2, 0) = kUnknownFlowValue;
  flow.at(4, 5, 1) = -std::numeric_limits<float>::denorm_min();
  flow.at(0, 0, 1) = std::numeric_limits<float>::max();
  const auto path = test::scratchDir() / "round.flo";
  ASSERT_TRUE(writeFlo(path, flow).ok());
  EXPECT_EQ(std::filesystem::file_size(path), 12u + 8u * 13u * 7u);
  const Expected<image::Image> back = readFlo(path);
  ASSERT_TRUE(back.ok()) << back.error().message();
  ASSERT_TRUE(back->sameShape(flow));
  EXPECT_EQ(std::memcmp(back->data(), flow.data(), flow.valueCount() * sizeof(float)), 0);
  EXPECT_EQ(back->channelNames(), (std::vector<std::string>{"u", "v"}));
}

TEST(FloIo, BadFilesNameTheFileAndTheProblem) {
  const auto dir = test::scratchDir();
  const std::string payload(8 * 4 * 3, '\0');

  writeBytes(dir / "empty.flo", "");
  expectBad(dir / "empty.flo", "shorter than the 12-byte");

  writeBytes(dir / "short_header.flo", header(202021.25f, 4, 3).substr(0, 7));
  expectBad(dir / "short_header.flo", "shorter than the 12-byte");

  writeBytes(dir / "wrong_tag.flo", header(123.0f, 4, 3) + payload);
  expectBad(dir / "wrong_tag.flo", "tag");

  writeBytes(dir / "truncated.flo", header(202021.25f, 4, 3) + payload.substr(0, 50));
  expectBad(dir / "truncated.flo", "truncated");

  writeBytes(dir / "trailing.flo", header(202021.25f, 4, 3) + payload + "x");
  expectBad(dir / "trailing.flo", "trailing");

  writeBytes(dir / "zero_width.flo", header(202021.25f, 0, 3));
  expectBad(dir / "zero_width.flo", "width");

  writeBytes(dir / "negative_height.flo", header(202021.25f, 4, -3) + payload);
  expectBad(dir / "negative_height.flo", "height");

  writeBytes(dir / "huge.flo", header(202021.25f, 1 << 20, 1 << 20) + payload);
  expectBad(dir / "huge.flo", "width");
}

TEST(FloIo, MissingFileIsAnErrorNamingIt) {
  const auto path = test::scratchDir() / "does_not_exist.flo";
  const Expected<image::Image> r = readFlo(path);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("does_not_exist.flo"), std::string::npos);
}

TEST(FloIo, WriteRejectsNonFlowAndLeavesNoFile) {
  const auto path = test::scratchDir() / "bad.flo";
  const Status s = writeFlo(path, image::Image(4, 4, 3));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code(), ErrorCode::kInvalidInput);
  EXPECT_NE(s.error().message().find("bad.flo"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(writeFlo(path, image::Image()).ok());
}

}  // namespace
}  // namespace ira::flow
