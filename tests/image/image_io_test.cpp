#include "ira/image/image_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>

#include "ira/image/color.h"
#include "test_data.h"
#include "test_images.h"

namespace ira::image {
namespace {
namespace fs = std::filesystem;
using testing::maxAbsDiff;
using testing::randomImage;
using testing::testPicture;

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Files in dir, names only (to prove that no temporary file is left behind).
std::vector<std::string> listDir(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Floats that stress a lossless format: signs, zero, denormals, tiny, huge, ordinary.
Image awkwardFloats(int w, int h, int c, std::uint32_t seed) {
  Image img = randomImage(w, h, c, -2.0f, 2.0f, seed);
  const float specials[] = {0.0f, -0.0f, 1e-30f, -3.5e-38f, 1.0e-40f /* denormal */, 3.0e38f,
                            -1.0e30f, 1.0f, 65504.0f, 1.0e-7f};
  for (std::size_t i = 0; i < std::size(specials) && i < img.valueCount(); ++i) img.values()[i * 3 % img.valueCount()] = specials[i];
  return img;
}

bool bitEqual(const Image& a, const Image& b) {
  return a.sameShape(b) && std::memcmp(a.data(), b.data(), a.valueCount() * sizeof(float)) == 0;
}

TEST(ImageIo, ExrFloatRoundTripIsBitExactWithChannelNames) {
  const fs::path dir = ira::test::scratchDir();
  const std::vector<std::vector<std::string>> names = {
      {"Y"}, {"R", "G", "B"}, {"R", "G", "B", "A"},
      // Not in sorted order, with layers: OpenEXR sorts channels, loadImage restores the order.
      {"diffuse.R", "diffuse.G", "diffuse.B", "Z", "N.x", "N.y", "mask"}};
  for (const auto& channelNames : names) {
    const int c = static_cast<int>(channelNames.size());
    Image img = awkwardFloats(13, 7, c, 10 + c);
    img.setChannelNames(channelNames);
    const fs::path path = dir / ("float" + std::to_string(c) + ".exr");
    ASSERT_TRUE(saveImage(path, img)) << c;
    auto loaded = loadImage(path);
    ASSERT_TRUE(loaded) << loaded.error().message();
    EXPECT_TRUE(bitEqual(img, *loaded)) << c << " channels";
    EXPECT_EQ(loaded->channelNames(), channelNames);

    auto info = readImageInfo(path);
    ASSERT_TRUE(info);
    EXPECT_EQ(info->width, 13);
    EXPECT_EQ(info->height, 7);
    EXPECT_EQ(info->channels, c);
    EXPECT_EQ(info->format, "openexr");
    EXPECT_EQ(info->pixelType, "float");
    EXPECT_EQ(info->channelNames, channelNames);
    EXPECT_FALSE(info->srgb);
  }
}

TEST(ImageIo, ExrFlowChannelNamesSurvive) {
  const fs::path path = ira::test::scratchDir() / "flow.exr";
  for (const std::vector<std::string>& names : {std::vector<std::string>{"u", "v"}, {"v", "u"}}) {
    Image flow = randomImage(8, 5, 2, -3.0f, 3.0f);
    flow.setChannelNames(names);
    ASSERT_TRUE(saveImage(path, flow));
    auto loaded = loadImage(path);
    ASSERT_TRUE(loaded);
    EXPECT_EQ(loaded->channelNames(), names);
    EXPECT_TRUE(bitEqual(flow, *loaded));
  }
}

TEST(ImageIo, ExrHalfIsWithinHalfPrecision) {
  const fs::path path = ira::test::scratchDir() / "half.exr";
  Image img = randomImage(16, 9, 3, -1000.0f, 1000.0f, 3);
  for (float& v : img.values()) {
    if (std::fabs(v) < 1e-3f) v = 0.5f;  // stay clear of half denormals
  }
  ASSERT_TRUE(saveImage(path, img, {.format = PixelFormat::kHalf}));
  auto info = readImageInfo(path);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->pixelType, "half");
  auto loaded = loadImage(path);
  ASSERT_TRUE(loaded);
  ASSERT_TRUE(loaded->sameShape(img));
  float worst = 0.0f;
  for (std::size_t i = 0; i < img.valueCount(); ++i) {
    const float a = img.values()[i], b = loaded->values()[i];
    worst = std::max(worst, std::fabs(a - b) / std::fabs(a));
  }
  EXPECT_LE(worst, 1.0f / 2048.0f);  // half: 10 mantissa bits, round to nearest
  EXPECT_GT(worst, 0.0f);            // it really was stored as half
}

// 256 linear values whose sRGB encodings are exactly the codes 0..255.
Image allCodesLinear() {
  Image img(256, 1, 1);
  for (int k = 0; k < 256; ++k) img.at(k, 0) = srgbToLinear(static_cast<float>(k) / 255.0f);
  return img;
}

TEST(ImageIo, Png8SrgbRoundTripKeepsEveryCode) {
  const fs::path dir = ira::test::scratchDir();
  const Image linear = allCodesLinear();
  ASSERT_TRUE(saveImage(dir / "codes.png", linear));  // kAuto: uint8, sRGB-encoded
  auto info = readImageInfo(dir / "codes.png");
  ASSERT_TRUE(info);
  EXPECT_EQ(info->pixelType, "uint8");
  EXPECT_TRUE(info->srgb);

  auto raw = loadImage(dir / "codes.png", {.colorSpace = ColorSpace::kLinear});
  ASSERT_TRUE(raw);
  for (int k = 0; k < 256; ++k) {
    EXPECT_EQ(raw->at(k, 0), static_cast<float>(k) / 255.0f) << "code " << k;
  }
  auto decoded = loadImage(dir / "codes.png");  // kAuto: sRGB -> linear
  ASSERT_TRUE(decoded);
  for (int k = 0; k < 256; ++k) {
    EXPECT_EQ(decoded->at(k, 0), srgbToLinear(static_cast<float>(k) / 255.0f)) << "code " << k;
  }
  // linear -> sRGB -> file -> linear -> sRGB -> file: every code within one step of where it began.
  ASSERT_TRUE(saveImage(dir / "again.png", *decoded));
  auto again = loadImage(dir / "again.png", {.colorSpace = ColorSpace::kLinear});
  ASSERT_TRUE(again);
  for (int k = 0; k < 256; ++k) {
    EXPECT_LE(std::fabs(again->at(k, 0) * 255.0f - static_cast<float>(k)), 1.0f) << "code " << k;
  }
}

TEST(ImageIo, Png16RoundTrip) {
  const fs::path dir = ira::test::scratchDir();
  Image img(300, 2, 3);
  for (int x = 0; x < 300; ++x) {
    for (int c = 0; c < 3; ++c) {
      img.at(x, 0, c) = static_cast<float>(x * 218 + c * 7) / 65535.0f;    // exact codes
      img.at(x, 1, c) = static_cast<float>(x) / 299.0f;                    // arbitrary values
    }
  }
  const SaveOptions opts{.format = PixelFormat::kUint16, .colorSpace = ColorSpace::kLinear};
  ASSERT_TRUE(saveImage(dir / "raw16.png", img, opts));
  auto raw = loadImage(dir / "raw16.png", {.colorSpace = ColorSpace::kLinear});
  ASSERT_TRUE(raw);
  auto info = readImageInfo(dir / "raw16.png");
  ASSERT_TRUE(info);
  EXPECT_EQ(info->pixelType, "uint16");
  for (int x = 0; x < 300; ++x) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(raw->at(x, 0, c), img.at(x, 0, c));
      EXPECT_LE(std::fabs(raw->at(x, 1, c) - img.at(x, 1, c)), 0.5f / 65535.0f + 1e-7f);
    }
  }
  ASSERT_TRUE(saveImage(dir / "srgb16.png", img, {.format = PixelFormat::kUint16}));
  auto srgb = loadImage(dir / "srgb16.png");
  ASSERT_TRUE(srgb);
  for (std::size_t i = 0; i < img.valueCount(); ++i) {
    const float codeIn = linearToSrgb(img.values()[i]) * 65535.0f;
    const float codeOut = linearToSrgb(srgb->values()[i]) * 65535.0f;
    EXPECT_LE(std::fabs(codeIn - codeOut), 1.0f) << i;
  }
}

TEST(ImageIo, PngAlphaIsStraightAndNotColourConverted) {
  const fs::path path = ira::test::scratchDir() / "rgba.png";
  Image img(4, 1, 4);
  for (int x = 0; x < 4; ++x) {
    img.at(x, 0, 0) = 0.5f;
    img.at(x, 0, 1) = 0.25f;
    img.at(x, 0, 2) = 1.0f;
    img.at(x, 0, 3) = static_cast<float>(x) / 3.0f;  // alpha 0 .. 1: must not premultiply
  }
  ASSERT_TRUE(saveImage(path, img));
  auto loaded = loadImage(path);
  ASSERT_TRUE(loaded);
  ASSERT_EQ(loaded->channels(), 4);
  for (int x = 0; x < 4; ++x) {
    EXPECT_NEAR(loaded->at(x, 0, 3), img.at(x, 0, 3), 0.5f / 255.0f);   // linear code
    EXPECT_NEAR(loaded->at(x, 0, 0), 0.5f, 0.01f);                       // colour unaffected by alpha
  }
  EXPECT_EQ(loaded->at(0, 0, 3), 0.0f);
  EXPECT_NEAR(loaded->at(0, 0, 0), 0.5f, 0.01f);  // alpha 0 pixel kept its colour
}

TEST(ImageIo, JpegLoadsWithTheRightSizeAndCloseValues) {
  const fs::path dir = ira::test::scratchDir();
  const Image img = testing::functionImage(37, 23, 3, [](double x, double y, int c) {
    return 0.2 + 0.6 * (c == 0 ? x / 37 : c == 1 ? y / 23 : 0.5 + 0.3 * std::sin(x / 6));
  });
  ASSERT_TRUE(saveImage(dir / "pic.jpg", img));
  auto loaded = loadImage(dir / "pic.jpg");
  ASSERT_TRUE(loaded) << loaded.error().message();
  EXPECT_EQ(loaded->width(), 37);
  EXPECT_EQ(loaded->height(), 23);
  EXPECT_EQ(loaded->channels(), 3);
  double err = 0.0;
  for (std::size_t i = 0; i < img.valueCount(); ++i) {
    err += std::fabs(linearToSrgb(img.values()[i]) - linearToSrgb(loaded->values()[i]));
  }
  EXPECT_LT(err / static_cast<double>(img.valueCount()), 0.01);  // quality 95, smooth content
  auto info = readImageInfo(dir / "pic.jpg");
  ASSERT_TRUE(info);
  EXPECT_EQ(info->format, "jpeg");
  EXPECT_TRUE(info->srgb);
}

TEST(ImageIo, JpegDropsATrailingAlphaAndRefusesOtherCounts) {
  const fs::path dir = ira::test::scratchDir();
  ASSERT_TRUE(saveImage(dir / "rgba.jpg", randomImage(8, 8, 4)));
  auto loaded = loadImage(dir / "rgba.jpg");
  ASSERT_TRUE(loaded);
  EXPECT_EQ(loaded->channels(), 3);

  const Status five = saveImage(dir / "five.jpg", randomImage(8, 8, 5));
  ASSERT_FALSE(five);
  EXPECT_NE(five.error().message().find("five.jpg"), std::string::npos);
  EXPECT_NE(five.error().message().find("5 channels"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "five.jpg"));
}

TEST(ImageIo, JpegQualityMatters) {
  const fs::path dir = ira::test::scratchDir();
  const Image img = randomImage(64, 64, 3);
  ASSERT_TRUE(saveImage(dir / "q95.jpg", img));
  ASSERT_TRUE(saveImage(dir / "q10.jpg", img, {.jpegQuality = 10}));
  EXPECT_LT(fs::file_size(dir / "q10.jpg"), fs::file_size(dir / "q95.jpg"));
  EXPECT_FALSE(saveImage(dir / "q0.jpg", img, {.jpegQuality = 0}));
}

TEST(ImageIo, HdrRoundTripWithinRgbePrecision) {
  const fs::path path = ira::test::scratchDir() / "env.hdr";
  Image img = randomImage(20, 10, 3, 0.01f, 100.0f, 5);
  ASSERT_TRUE(saveImage(path, img));
  auto loaded = loadImage(path);
  ASSERT_TRUE(loaded) << loaded.error().message();
  ASSERT_TRUE(loaded->sameShape(img));
  for (std::size_t p = 0; p < img.pixelCount(); ++p) {
    const float* a = img.data() + 3 * p;
    const float* b = loaded->data() + 3 * p;
    const float peak = std::max({a[0], a[1], a[2]});
    for (int c = 0; c < 3; ++c) {
      // RGBE: an 8-bit mantissa per channel under the exponent of the largest channel.
      EXPECT_LE(std::fabs(a[c] - b[c]), peak / 128.0f) << p << " " << c;
    }
  }
  EXPECT_FALSE(saveImage(path.parent_path() / "grey.hdr", randomImage(4, 4, 1)));
  EXPECT_FALSE(saveImage(path.parent_path() / "half.hdr", img, {.format = PixelFormat::kHalf}));
}

TEST(ImageIo, TiffFloatAndUint16) {
  const fs::path dir = ira::test::scratchDir();
  const Image img = awkwardFloats(9, 4, 5, 8);
  ASSERT_TRUE(saveImage(dir / "data.tif", img, {.format = PixelFormat::kFloat}));
  auto loaded = loadImage(dir / "data.tif");
  ASSERT_TRUE(loaded) << loaded.error().message();
  EXPECT_TRUE(bitEqual(img, *loaded));

  const Image pic = testPicture(9, 4);
  ASSERT_TRUE(saveImage(dir / "pic.tiff", pic));
  auto info = readImageInfo(dir / "pic.tiff");
  ASSERT_TRUE(info);
  EXPECT_EQ(info->format, "tiff");
  EXPECT_EQ(info->pixelType, "uint16");
  auto pic16 = loadImage(dir / "pic.tiff");
  ASSERT_TRUE(pic16);
  EXPECT_LT(maxAbsDiff(pic, *pic16), 1e-4f);
}

TEST(ImageIo, ColorSpaceOptionsOverrideTheDefaults) {
  const fs::path dir = ira::test::scratchDir();
  Image img(1, 1, 3, 0.5f);
  // A normal map stored as PNG without the sRGB curve, and read back the same way.
  ASSERT_TRUE(saveImage(dir / "normal.png", img, {.colorSpace = ColorSpace::kLinear}));
  auto raw = loadImage(dir / "normal.png", {.colorSpace = ColorSpace::kLinear});
  ASSERT_TRUE(raw);
  EXPECT_FLOAT_EQ(raw->at(0, 0), 128.0f / 255.0f);
  // An EXR forced to hold sRGB-encoded values, decoded again on load.
  ASSERT_TRUE(saveImage(dir / "encoded.exr", img, {.colorSpace = ColorSpace::kSrgb}));
  auto enc = loadImage(dir / "encoded.exr");
  ASSERT_TRUE(enc);
  EXPECT_FLOAT_EQ(enc->at(0, 0), linearToSrgb(0.5f));
  auto dec = loadImage(dir / "encoded.exr", {.colorSpace = ColorSpace::kSrgb});
  ASSERT_TRUE(dec);
  EXPECT_NEAR(dec->at(0, 0), 0.5f, 1e-6f);
}

TEST(ImageIo, IntegerOutputsClampAndWriteNanAsZero) {
  const fs::path path = ira::test::scratchDir() / "clamp.png";
  Image img(3, 1, 1);
  img.at(0, 0) = -5.0f;
  img.at(1, 0) = 7.0f;
  img.at(2, 0) = std::numeric_limits<float>::quiet_NaN();
  ASSERT_TRUE(saveImage(path, img));
  auto loaded = loadImage(path);
  ASSERT_TRUE(loaded);
  EXPECT_EQ(loaded->at(0, 0), 0.0f);
  EXPECT_EQ(loaded->at(1, 0), 1.0f);
  EXPECT_EQ(loaded->at(2, 0), 0.0f);
}

// ---- failures ---------------------------------------------------------------------------------

void expectErrorNamingFile(const Expected<Image>& result, const fs::path& path, const char* what) {
  ASSERT_FALSE(result) << what << ": " << path << " loaded";
  EXPECT_NE(result.error().message().find(path.string()), std::string::npos)
      << what << ": " << result.error().message();
}

TEST(ImageIo, MissingFileAndFolderAreErrors) {
  const fs::path dir = ira::test::scratchDir();
  auto missing = loadImage(dir / "nope.png");
  expectErrorNamingFile(missing, dir / "nope.png", "missing");
  EXPECT_EQ(missing.error().code(), ErrorCode::kNotFound);
  expectErrorNamingFile(loadImage(dir), dir, "folder");
  EXPECT_FALSE(readImageInfo(dir / "nope.exr"));
}

TEST(ImageIo, CorruptFilesGiveErrorsNamingTheFileNeverACrash) {
  const fs::path dir = ira::test::scratchDir();
  const Image img = testPicture(64, 48);
  std::mt19937 rng(42);
  for (const std::string ext : {".exr", ".png", ".jpg"}) {
    const fs::path valid = dir / ("valid" + ext);
    ASSERT_TRUE(saveImage(valid, img));
    ASSERT_TRUE(loadImage(valid));
    const std::string bytes = readBytes(valid);
    ASSERT_GT(bytes.size(), 200u);

    std::string garbage(4096, '\0');
    for (char& b : garbage) b = static_cast<char>(rng());
    std::string magicFlipped = bytes;
    for (int i = 0; i < 8; ++i) magicFlipped[i] = static_cast<char>(~magicFlipped[i]);
    std::string headerFlipped = bytes;  // magic intact, the header fields after it broken
    for (int i = 8; i < 40; ++i) headerFlipped[i] = static_cast<char>(~headerFlipped[i]);
    struct Case { std::string name, bytes; bool headerBroken; };
    const std::vector<Case> cases = {
        {"empty", "", true},
        {"garbage", garbage, true},
        {"magic-flipped", magicFlipped, true},
        {"header-flipped", headerFlipped, false},
        {"truncated-header", bytes.substr(0, 20), true},
        {"truncated-half", bytes.substr(0, bytes.size() / 2), false},
        {"truncated-end", bytes.substr(0, bytes.size() - 16), false},
    };
    for (const Case& c : cases) {
      const fs::path path = dir / (c.name + ext);
      writeBytes(path, c.bytes);
      auto loaded = loadImage(path);
      expectErrorNamingFile(loaded, path, (c.name + ext).c_str());
      if (!loaded && std::getenv("IRA_SHOW_ERRORS")) std::cout << loaded.error().message() << "\n";
      auto info = readImageInfo(path);  // must not crash; may succeed when the header survived
      if (c.headerBroken) {
        ASSERT_FALSE(info) << c.name << ext;
        EXPECT_NE(info.error().message().find(path.string()), std::string::npos);
      } else if (!info) {
        EXPECT_NE(info.error().message().find(path.string()), std::string::npos);
      }
    }
  }
}

TEST(ImageIo, RandomByteMutationsNeverCrash) {
  // Flipped bytes anywhere (pixel data included) may still decode; the property is: no crash, and
  // every failure names the file.
  const fs::path dir = ira::test::scratchDir();
  std::mt19937 rng(7);
  for (const std::string ext : {".exr", ".png", ".jpg"}) {
    const fs::path valid = dir / ("valid" + ext);
    ASSERT_TRUE(saveImage(valid, testPicture(32, 24)));
    const std::string bytes = readBytes(valid);
    for (int trial = 0; trial < 40; ++trial) {
      std::string mutated = bytes;
      const int flips = 1 + static_cast<int>(rng() % 8);
      for (int i = 0; i < flips; ++i) mutated[rng() % mutated.size()] ^= static_cast<char>(1 + rng() % 255);
      const fs::path path = dir / ("mutated" + std::to_string(trial) + ext);
      writeBytes(path, mutated);
      auto loaded = loadImage(path);
      if (!loaded) {
        EXPECT_NE(loaded.error().message().find(path.string()), std::string::npos) << loaded.error().message();
      } else {
        EXPECT_FALSE(loaded->empty());  // success means pixels
      }
    }
  }
}

TEST(ImageIo, UnknownExtensionIsAnErrorAndWritesNothing) {
  const fs::path dir = ira::test::scratchDir();
  const Status status = saveImage(dir / "out.xyz", randomImage(4, 4, 3));
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message().find("out.xyz"), std::string::npos);
  EXPECT_NE(status.error().message().find(".xyz"), std::string::npos);
  EXPECT_FALSE(saveImage(dir / "noext", randomImage(4, 4, 3)));
  EXPECT_TRUE(listDir(dir).empty());
}

TEST(ImageIo, UncreatableFolderIsAnErrorAndWritesNothing) {
  const fs::path dir = ira::test::scratchDir();
  writeBytes(dir / "blocker", "a file where a folder should be");
  const fs::path path = dir / "blocker" / "sub" / "out.png";
  const Status status = saveImage(path, randomImage(4, 4, 3));
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message().find(path.string()), std::string::npos);
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"blocker"});
}

TEST(ImageIo, FailedSaveLeavesTheOldFileIntact) {
  const fs::path dir = ira::test::scratchDir();
  const fs::path path = dir / "keep.png";
  ASSERT_TRUE(saveImage(path, testPicture(16, 16)));
  const std::string before = readBytes(path);
  EXPECT_FALSE(saveImage(path, randomImage(16, 16, 5)));                                 // 5 channels
  EXPECT_FALSE(saveImage(path, randomImage(16, 16, 3), {.format = PixelFormat::kHalf}));  // no half PNG
  EXPECT_FALSE(saveImage(path, Image()));                                                // empty
  EXPECT_EQ(readBytes(path), before);
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"keep.png"});
}

TEST(ImageIo, FailureWhileWritingLeavesNoTemporaryFile) {
  // The target is an existing, non-empty folder: the pixels are written to the temporary file,
  // then the rename over the folder fails. The folder and its content must survive, no temp left.
  const fs::path dir = ira::test::scratchDir();
  const fs::path target = dir / "taken.exr";
  fs::create_directories(target);
  writeBytes(target / "inside.txt", "x");
  const Status status = saveImage(target, randomImage(4, 4, 3));
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message().find(target.string()), std::string::npos);
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"taken.exr"});
  EXPECT_EQ(listDir(target), std::vector<std::string>{"inside.txt"});
}

TEST(ImageIo, UnstorableFormatsAreRefused) {
  const fs::path dir = ira::test::scratchDir();
  EXPECT_FALSE(saveImage(dir / "a.png", randomImage(4, 4, 5)));
  EXPECT_FALSE(saveImage(dir / "a.exr", randomImage(4, 4, 3), {.format = PixelFormat::kUint8}));
  EXPECT_FALSE(saveImage(dir / "a.jpg", randomImage(4, 4, 3), {.format = PixelFormat::kUint16}));
  EXPECT_FALSE(saveImage(dir / "a.jpg", Image(4, 4, 7)));
  EXPECT_FALSE(saveImage(dir / "a.hdr", Image(4, 4, 2)));
  EXPECT_TRUE(listDir(dir).empty());
}

TEST(ImageIo, SavesLookAtMeImages) {
  const fs::path out = ira::test::outputDir("image");
  const Image pic = testPicture(256, 192);
  ASSERT_TRUE(saveImage(out / "test_picture.png", pic));
  ASSERT_TRUE(saveImage(out / "test_picture.exr", pic));
  auto back = loadImage(out / "test_picture.png");
  ASSERT_TRUE(back);
  EXPECT_LT(maxAbsDiff(pic, *back), 0.01f);
}

}  // namespace
}  // namespace ira::image
