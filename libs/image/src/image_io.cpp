#include "ira/image/image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <exception>
#include <new>
#include <optional>

#include "ira/core/atomic_file.h"
#include "ira/core/parallel.h"
#include "ira/image/color.h"
#include "png_check.h"

namespace ira::image {
namespace fs = std::filesystem;

namespace {

// OpenImageIO error text without trailing newlines; "" when there is none.
std::string tidy(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  std::replace(text.begin(), text.end(), '\n', ';');
  return text;
}

std::string oiioError(const OIIO::ImageInput* in = nullptr) {
  std::string text = in ? tidy(in->geterror()) : std::string();
  const std::string global = tidy(OIIO::geterror());
  if (!global.empty()) text += (text.empty() ? "" : "; ") + global;
  return text;
}

std::string withDetail(const std::string& what, const std::string& detail) {
  return detail.empty() ? what : what + " (" + detail + ")";
}

// Checks that path names a non-empty regular file.
Status checkReadable(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return Error::notFound("no such file").inFile(path);
  if (fs::is_directory(path, ec)) return Error::invalidInput("is a folder, expected an image file").inFile(path);
  const auto size = fs::file_size(path, ec);
  if (ec) return Error::io("cannot read file size: " + ec.message()).inFile(path);
  if (size == 0) return Error::invalidInput("empty file (0 bytes), not an image").inFile(path);
  return {};
}

struct OpenedInput {
  std::unique_ptr<OIIO::ImageInput> input;
  OIIO::ImageSpec spec;
};

Expected<OpenedInput> openInput(const fs::path& path) {
  IRA_TRY(checkReadable(path));
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // never premultiply on read
  if (detail::hasPngSignature(path)) IRA_TRY(detail::checkPngStructure(path));
  auto input = OIIO::ImageInput::open(path.string(), &config);
  if (!input) {
    return Error::invalidInput(withDetail("not an image, truncated, or unsupported format", oiioError()))
        .inFile(path);
  }
  OIIO::ImageSpec spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    oiioError(input.get());
    return Error::invalidInput("image has no pixels (" + std::to_string(spec.width) + "×" +
                               std::to_string(spec.height) + "×" + std::to_string(spec.nchannels) + ")")
        .inFile(path);
  }
  if (spec.depth > 1) {
    oiioError(input.get());
    return Error::unsupported("volume images (depth > 1) are not supported").inFile(path);
  }
  return OpenedInput{std::move(input), std::move(spec)};
}

bool isIntegerFile(const OIIO::ImageSpec& spec) { return !spec.format.is_floating_point(); }

std::vector<std::string> channelNamesOf(const OIIO::ImageSpec& spec) {
  std::vector<std::string> names = spec.channelnames;
  if (static_cast<int>(names.size()) != spec.nchannels) return defaultChannelNames(spec.nchannels);
  for (int c = 0; c < spec.nchannels; ++c) {
    if (names[c].empty()) names[c] = defaultChannelNames(spec.nchannels)[c];
  }
  return names;
}

// EXR stores channels sorted by name and OpenImageIO only restores R,G,B,A order, so saveImage
// records the original order in this attribute and loadImage puts the channels back.
constexpr const char* kChannelOrderAttribute = "ira:channelOrder";
constexpr char kOrderSeparator = '\n';

std::string joinNames(const std::vector<std::string>& names) {
  std::string joined;
  for (const auto& name : names) joined += (joined.empty() ? "" : std::string(1, kOrderSeparator)) + name;
  return joined;
}

// from[i] = file channel that goes to position i, when the recorded order is a permutation of
// the file's channel names; empty when there is no usable record.
std::vector<int> recordedOrder(const OIIO::ImageSpec& spec, const std::vector<std::string>& have) {
  const std::string recorded = spec.get_string_attribute(kChannelOrderAttribute);
  if (recorded.empty()) return {};
  std::vector<std::string> wanted;
  for (std::size_t start = 0;;) {
    const std::size_t end = recorded.find(kOrderSeparator, start);
    wanted.push_back(recorded.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  if (wanted.size() != have.size()) return {};
  std::vector<int> from(wanted.size());
  std::vector<bool> used(have.size(), false);
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    const auto it = std::find(have.begin(), have.end(), wanted[i]);
    if (it == have.end() || used[it - have.begin()]) return {};  // not a permutation: ignore
    from[i] = static_cast<int>(it - have.begin());
    used[from[i]] = true;
  }
  return from;
}

std::vector<std::string> orderedChannelNames(const OIIO::ImageSpec& spec) {
  const std::vector<std::string> names = channelNamesOf(spec);
  const std::vector<int> from = recordedOrder(spec, names);
  if (from.empty()) return names;
  std::vector<std::string> ordered;
  for (int f : from) ordered.push_back(names[f]);
  return ordered;
}

// Puts image's channels (named in file order) into the recorded order, if any.
void restoreChannelOrder(const OIIO::ImageSpec& spec, Image& image) {
  const std::vector<int> from = recordedOrder(spec, image.channelNames());
  bool identity = true;
  for (std::size_t i = 0; i < from.size(); ++i) identity = identity && from[i] == static_cast<int>(i);
  if (from.empty() || identity) return;
  Image reordered(image.width(), image.height(), image.channels());
  reordered.setChannelNames(orderedChannelNames(spec));
  const int channels = image.channels();
  const float* in = image.data();
  float* out = reordered.data();
  for (std::size_t p = 0; p < image.pixelCount(); ++p) {
    for (int c = 0; c < channels; ++c) out[p * channels + c] = in[p * channels + from[c]];
  }
  image = std::move(reordered);
}

// Decodes integer codes into image values: code / maxCode, then the sRGB curve when srgb (never
// on the alpha channel). A table per code keeps this exact and fast.
template <class T>
void decodeIntegers(const std::vector<T>& codes, int maxCode, bool srgb, Image& image) {
  std::vector<float> plain(maxCode + 1), curve(maxCode + 1);
  for (int code = 0; code <= maxCode; ++code) {
    plain[code] = static_cast<float>(code) / static_cast<float>(maxCode);
    curve[code] = srgb ? srgbToLinear(plain[code]) : plain[code];
  }
  const int channels = image.channels();
  const int alpha = alphaChannel(image);
  float* out = image.data();
  parallelForRange(0, image.pixelCount(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin * channels; i < end * channels; ++i) {
      const bool isAlpha = static_cast<int>(i % channels) == alpha;
      out[i] = isAlpha ? plain[codes[i]] : curve[codes[i]];
    }
  });
}

Expected<Image> readPixels(const fs::path& path, OpenedInput& opened, const LoadOptions& options) {
  const OIIO::ImageSpec& spec = opened.spec;
  const std::size_t values =
      static_cast<std::size_t>(spec.width) * spec.height * static_cast<std::size_t>(spec.nchannels);
  if (values > kMaxLoadValues) {
    return Error::invalidInput("image too large (" + std::to_string(spec.width) + "×" +
                               std::to_string(spec.height) + "×" + std::to_string(spec.nchannels) +
                               " values exceeds the loader's limit)")
        .inFile(path);
  }
  Image image(spec.width, spec.height, spec.nchannels);
  image.setChannelNames(channelNamesOf(spec));
  const bool integer = isIntegerFile(spec);
  const bool srgb = options.colorSpace == ColorSpace::kSrgb ||
                    (options.colorSpace == ColorSpace::kAuto && integer);
  OIIO::ImageInput& in = *opened.input;
  auto readAs = [&](OIIO::TypeDesc type, void* data) -> Status {
    const bool ok = in.read_image(0, 0, 0, spec.nchannels, type, data);
    const std::string detail = oiioError(&in);
    if (!ok || !detail.empty()) {
      return Error::invalidInput(withDetail("cannot read pixels: truncated or corrupt file", detail))
          .inFile(path);
    }
    return {};
  };
  if (spec.format == OIIO::TypeDesc::UINT8) {
    std::vector<std::uint8_t> codes(values);
    IRA_TRY(readAs(OIIO::TypeDesc::UINT8, codes.data()));
    decodeIntegers(codes, 255, srgb, image);
  } else if (spec.format == OIIO::TypeDesc::UINT16) {
    std::vector<std::uint16_t> codes(values);
    IRA_TRY(readAs(OIIO::TypeDesc::UINT16, codes.data()));
    decodeIntegers(codes, 65535, srgb, image);
  } else {
    IRA_TRY(readAs(OIIO::TypeDesc::FLOAT, image.data()));
    if (srgb) srgbToLinearInPlace(image);
  }
  restoreChannelOrder(spec, image);
  return image;
}

// ---- saving ----------------------------------------------------------------------------------

struct FormatRule {
  const char* oiioName;
  std::vector<PixelFormat> formats;  // allowed; the first is the kAuto choice
  int minChannels, maxChannels;      // storable counts (after dropping alpha, see dropsAlpha)
  bool dropsAlpha;                   // a trailing alpha channel beyond maxChannels is dropped
};

std::optional<FormatRule> ruleForExtension(std::string ext) {
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  using P = PixelFormat;
  if (ext == ".exr") return FormatRule{"openexr", {P::kFloat, P::kHalf}, 1, 1 << 16, false};
  if (ext == ".png") return FormatRule{"png", {P::kUint8, P::kUint16}, 1, 4, false};
  if (ext == ".jpg" || ext == ".jpeg") return FormatRule{"jpeg", {P::kUint8}, 1, 3, true};
  if (ext == ".hdr") return FormatRule{"hdr", {P::kFloat}, 3, 3, true};
  if (ext == ".tif" || ext == ".tiff") {
    return FormatRule{"tiff", {P::kUint16, P::kUint8, P::kHalf, P::kFloat}, 1, 1 << 16, false};
  }
  return std::nullopt;
}

const char* formatName(PixelFormat format) {
  switch (format) {
    case PixelFormat::kAuto: return "auto";
    case PixelFormat::kUint8: return "uint8";
    case PixelFormat::kUint16: return "uint16";
    case PixelFormat::kHalf: return "half";
    case PixelFormat::kFloat: return "float";
  }
  return "?";
}

OIIO::TypeDesc typeOf(PixelFormat format) {
  switch (format) {
    case PixelFormat::kUint8: return OIIO::TypeDesc::UINT8;
    case PixelFormat::kUint16: return OIIO::TypeDesc::UINT16;
    case PixelFormat::kHalf: return OIIO::TypeDesc::HALF;
    default: return OIIO::TypeDesc::FLOAT;
  }
}

// Values to write, pixel-interleaved, for the first `channels` channels of image.
std::vector<float> encodedValues(const Image& image, int channels, bool srgb) {
  const int alpha = alphaChannel(image);
  const int stride = image.channels();
  std::vector<float> out(image.pixelCount() * channels);
  const float* in = image.data();
  parallelForRange(0, image.pixelCount(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      for (int c = 0; c < channels; ++c) {
        const float v = in[p * stride + c];
        out[p * channels + c] = (srgb && c != alpha) ? linearToSrgb(v) : v;
      }
    }
  });
  return out;
}

template <class T>
std::vector<T> quantise(const std::vector<float>& values, float maxCode) {
  std::vector<T> codes(values.size());
  parallelForRange(0, values.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const float v = values[i];
      const float clamped = v > 0.0f ? std::min(v, 1.0f) : 0.0f;  // NaN -> 0
      codes[i] = static_cast<T>(std::lround(clamped * maxCode));
    }
  });
  return codes;
}

Status writeWithOiio(const fs::path& finalPath, const fs::path& tmp, const char* oiioName,
                     const OIIO::ImageSpec& spec, OIIO::TypeDesc type, const void* data) {
  auto out = OIIO::ImageOutput::create(oiioName);
  if (!out) {
    return Error::internal(withDetail(std::string("no OpenImageIO writer for ") + oiioName, oiioError()))
        .inFile(finalPath);
  }
  auto fail = [&](const char* what) {
    std::string detail = tidy(out->geterror());
    const std::string global = tidy(OIIO::geterror());
    if (!global.empty()) detail += (detail.empty() ? "" : "; ") + global;
    return Error::io(withDetail(what, detail)).inFile(finalPath);
  };
  if (!out->open(tmp.string(), spec)) return fail("cannot open for writing");
  if (!out->write_image(type, data)) {
    out->close();
    return fail("cannot write pixels");
  }
  if (!out->close()) return fail("cannot finish writing (disk full?)");
  return {};
}

}  // namespace

Expected<Image> loadImage(const fs::path& path, const LoadOptions& options) {
  try {
    IRA_TRY_ASSIGN(OpenedInput opened, openInput(path));
    auto image = readPixels(path, opened, options);
    opened.input->close();
    oiioError(opened.input.get());
    return image;
  } catch (const std::bad_alloc&) {
    return Error::invalidInput("out of memory while loading (image too large?)").inFile(path);
  } catch (const std::exception& e) {
    return Error::internal(std::string("image reader failed: ") + e.what()).inFile(path);
  }
}

Expected<ImageFileInfo> readImageInfo(const fs::path& path) {
  try {
    IRA_TRY_ASSIGN(OpenedInput opened, openInput(path));
    const OIIO::ImageSpec& spec = opened.spec;
    ImageFileInfo info;
    info.width = spec.width;
    info.height = spec.height;
    info.channels = spec.nchannels;
    info.format = opened.input->format_name();
    info.pixelType = spec.format.c_str();
    info.channelNames = orderedChannelNames(spec);
    info.srgb = isIntegerFile(spec);
    opened.input->close();
    oiioError(opened.input.get());
    return info;
  } catch (const std::exception& e) {
    return Error::internal(std::string("image reader failed: ") + e.what()).inFile(path);
  }
}

Status saveImage(const fs::path& path, const Image& image, const SaveOptions& options) {
  const auto rule = ruleForExtension(path.extension().string());
  if (!rule) {
    return Error::unsupported("unknown image extension '" + path.extension().string() +
                              "' (expected .exr .png .jpg .jpeg .hdr .tif .tiff)")
        .inFile(path);
  }
  if (image.width() <= 0 || image.height() <= 0 || image.channels() <= 0) {
    return Error::invalidInput("cannot save an empty image (" + std::to_string(image.width()) + "×" +
                               std::to_string(image.height()) + "×" +
                               std::to_string(image.channels()) + ")")
        .inFile(path);
  }
  int channels = image.channels();
  if (rule->dropsAlpha && channels == rule->maxChannels + 1 && alphaChannel(image) == channels - 1) {
    --channels;
  }
  if (channels < rule->minChannels || channels > rule->maxChannels) {
    return Error::unsupported(std::to_string(image.channels()) + " channels cannot be stored as " +
                              rule->oiioName + " (it stores " + std::to_string(rule->minChannels) +
                              (rule->minChannels == rule->maxChannels
                                   ? ""
                                   : " to " + std::to_string(rule->maxChannels)) +
                              (rule->dropsAlpha ? ", plus an alpha channel that is dropped)" : ")"))
        .inFile(path);
  }
  const PixelFormat format = options.format == PixelFormat::kAuto ? rule->formats.front() : options.format;
  if (std::find(rule->formats.begin(), rule->formats.end(), format) == rule->formats.end()) {
    return Error::unsupported(std::string("pixel format ") + formatName(format) +
                              " cannot be stored as " + rule->oiioName)
        .inFile(path)
        .atField("format");
  }
  const bool jpeg = std::string(rule->oiioName) == "jpeg";
  if (jpeg && (options.jpegQuality < 1 || options.jpegQuality > 100)) {
    return Error::invalidInput("jpegQuality must be in 1..100, got " + std::to_string(options.jpegQuality))
        .inFile(path)
        .atField("jpegQuality");
  }
  const bool integer = format == PixelFormat::kUint8 || format == PixelFormat::kUint16;
  const bool srgb = options.colorSpace == ColorSpace::kSrgb ||
                    (options.colorSpace == ColorSpace::kAuto && integer);

  OIIO::ImageSpec spec(image.width(), image.height(), channels, typeOf(format));
  spec.channelnames.assign(image.channelNames().begin(), image.channelNames().begin() + channels);
  const int alpha = alphaChannel(image);
  spec.alpha_channel = alpha < channels ? alpha : -1;
  spec.attribute("oiio:UnassociatedAlpha", 1);  // write alpha as given, never un-premultiply
  if (srgb) spec.attribute("oiio:ColorSpace", "sRGB");
  if (std::string(rule->oiioName) == "openexr") {
    spec.attribute("compression", "zip");
    spec.attribute(kChannelOrderAttribute, joinNames(spec.channelnames));
  }
  if (jpeg) {
    spec.attribute("Compression", "jpeg:" + std::to_string(options.jpegQuality));
    spec.attribute("CompressionQuality", options.jpegQuality);
  }

  try {
    const std::vector<float> values = encodedValues(image, channels, srgb);
    return writeFileAtomic(path, [&](const fs::path& tmp) -> Status {
      if (format == PixelFormat::kUint8) {
        const auto codes = quantise<std::uint8_t>(values, 255.0f);
        return writeWithOiio(path, tmp, rule->oiioName, spec, OIIO::TypeDesc::UINT8, codes.data());
      }
      if (format == PixelFormat::kUint16) {
        const auto codes = quantise<std::uint16_t>(values, 65535.0f);
        return writeWithOiio(path, tmp, rule->oiioName, spec, OIIO::TypeDesc::UINT16, codes.data());
      }
      return writeWithOiio(path, tmp, rule->oiioName, spec, OIIO::TypeDesc::FLOAT, values.data());
    });
  } catch (const std::exception& e) {
    return Error::internal(std::string("image writer failed: ") + e.what()).inFile(path);
  }
}

}  // namespace ira::image
