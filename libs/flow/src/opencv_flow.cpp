#include "ira/flow/opencv_flow.h"

#include <opencv2/core.hpp>
#include <opencv2/optflow.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ira/core/parallel.h"
#include "ira/flow/flow_field.h"
#include "ira/image/color.h"

namespace ira::flow {
namespace {

std::string sizeText(const image::Image& image) {
  return std::to_string(image.width()) + "x" + std::to_string(image.height()) + "x" +
         std::to_string(image.channels());
}

cv::Mat toMat8(const image::Image& grey) {
  cv::Mat mat(grey.height(), grey.width(), CV_8UC1);
  for (int y = 0; y < grey.height(); ++y) {
    auto* row = mat.ptr<unsigned char>(y);
    for (int x = 0; x < grey.width(); ++x) row[x] = static_cast<unsigned char>(grey.at(x, y));
  }
  return mat;
}

// Joint [min, max] of the finite non-alpha values of a and b.
void valueRange(const image::Image& a, const image::Image& b, float& lo, float& hi) {
  lo = std::numeric_limits<float>::max();
  hi = std::numeric_limits<float>::lowest();
  for (const image::Image* im : {&a, &b}) {
    const int alpha = image::alphaChannel(*im);
    for (std::size_t p = 0; p < im->pixelCount(); ++p) {
      for (int c = 0; c < im->channels(); ++c) {
        if (c == alpha) continue;
        const float v = im->data()[p * im->channels() + c];
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  if (!(hi > lo)) {
    lo = 0.0f;
    hi = 1.0f;
  }
}

cv::Ptr<cv::DenseOpticalFlow> makeFlow(const FlowParams& params) {
  switch (params.method) {
    case FlowMethod::kDisUltrafast:
      return cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_ULTRAFAST);
    case FlowMethod::kDisFast:
      return cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_FAST);
    case FlowMethod::kDisMedium:
      return cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM);
    case FlowMethod::kDisVariational: {
      cv::Ptr<cv::DISOpticalFlow> dis =
          cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM);
      dis->setFinestScale(std::max(0, params.disFinestScale));
      dis->setUseSpatialPropagation(true);
      dis->setVariationalRefinementIterations(params.disVariationalIterations);
      dis->setVariationalRefinementAlpha(params.disVariationalAlpha);
      dis->setVariationalRefinementDelta(params.disVariationalDelta);
      dis->setVariationalRefinementGamma(params.disVariationalGamma);
      if (params.disPatchSize > 0) dis->setPatchSize(params.disPatchSize);
      if (params.disPatchStride > 0) dis->setPatchStride(params.disPatchStride);
      if (params.disGradientIterations > 0) dis->setGradientDescentIterations(params.disGradientIterations);
      return dis;
    }
    case FlowMethod::kDeepFlow:
      return cv::optflow::createOptFlow_DeepFlow();
    case FlowMethod::kTvl1:
      return cv::optflow::DualTVL1OpticalFlow::create();
    case FlowMethod::kIra:
      break;
  }
  return {};
}

}  // namespace

image::Image toGrey8(const image::Image& image, float lo, float hi) {
  image::Image grey(image.width(), image.height(), 1, 0.0f);
  const int alpha = image::alphaChannel(image);
  std::vector<int> channels;
  for (int c = 0; c < image.channels(); ++c) {
    if (c != alpha) channels.push_back(c);
  }
  if (channels.empty()) channels.push_back(0);  // a lone alpha channel: use it
  const float scale = hi > lo ? 1.0f / (hi - lo) : 1.0f;
  const bool luma = channels.size() >= 3;
  parallelForRange(0, image.pixelCount(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      const float* px = image.data() + p * image.channels();
      auto encoded = [&](int c) {
        float v = (px[c] - lo) * scale;
        v = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
        return image::linearToSrgb(v);
      };
      float g = 0.0f;
      if (luma) {
        g = 0.2126f * encoded(channels[0]) + 0.7152f * encoded(channels[1]) +
            0.0722f * encoded(channels[2]);
      } else {
        for (int c : channels) g += encoded(c);
        g /= static_cast<float>(channels.size());
      }
      grey.data()[p] = std::round(std::clamp(g, 0.0f, 1.0f) * 255.0f);
    }
  });
  return grey;
}

Expected<image::Image> computeOpenCvFlow(const image::Image& a, const image::Image& b,
                                         const FlowParams& params) {
  if (params.method == FlowMethod::kIra) {
    return Error::unsupported(
               "computeOpenCvFlow runs the OpenCV methods only; 'ira' is the refinement of "
               "refine_flow.h")
        .atField("method");
  }
  if (a.empty() || b.empty()) {
    return Error::invalidInput("both images must be non-empty, got " + sizeText(a) + " and " +
                               sizeText(b));
  }
  if (a.width() != b.width() || a.height() != b.height()) {
    return Error::invalidInput("images must have the same width and height, got " + sizeText(a) +
                               " and " + sizeText(b));
  }
  float lo = 0.0f, hi = 1.0f;
  if (params.normalizeIntensity) valueRange(a, b, lo, hi);
  const cv::Mat ga = toMat8(toGrey8(a, lo, hi));
  const cv::Mat gb = toMat8(toGrey8(b, lo, hi));
  cv::Mat flowMat;
  try {
    cv::Ptr<cv::DenseOpticalFlow> method = makeFlow(params);
    if (!method) return Error::unsupported(std::string("unknown flow method")).atField("method");
    method->calc(ga, gb, flowMat);
  } catch (const cv::Exception& e) {
    return Error::internal(std::string("OpenCV ") + flowMethodName(params.method) +
                           " failed: " + e.what());
  }
  if (flowMat.type() != CV_32FC2 || flowMat.rows != a.height() || flowMat.cols != a.width()) {
    return Error::internal(std::string("OpenCV ") + flowMethodName(params.method) +
                           " returned a flow of unexpected type or size");
  }
  image::Image flow = makeFlowField(a.width(), a.height());
  for (int y = 0; y < a.height(); ++y) {
    const auto* row = flowMat.ptr<cv::Vec2f>(y);
    float* out = flow.pixel(0, y);
    for (int x = 0; x < a.width(); ++x) {
      out[2 * x] = row[x][0];
      out[2 * x + 1] = row[x][1];
    }
  }
  return flow;
}

}  // namespace ira::flow
