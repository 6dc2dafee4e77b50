#include "ira/flow/fast_blur.h"

#include <cmath>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "ira/image/filter.h"

namespace ira::flow {
namespace {

// Applies `filter` (cv::Mat in -> cv::Mat out, same type) to the image, in planes of <= 4 channels.
template <class Filter>
image::Image filterPlanes(const image::Image& image, Filter&& filter) {
  image::Image out(image.width(), image.height(), image.channels());
  out.setChannelNames(image.channelNames());
  const int c = image.channels();
  // const_cast: cv::Mat has no const view; the input is only read.
  cv::Mat in(image.height(), image.width(), CV_32FC(c), const_cast<float*>(image.data()));
  cv::Mat dst(out.height(), out.width(), CV_32FC(c), out.data());
  if (c <= 4) {
    filter(in, dst);
    return out;
  }
  std::vector<cv::Mat> planes;
  cv::split(in, planes);
  for (cv::Mat& p : planes) {
    cv::Mat q;
    filter(p, q);
    p = q;
  }
  cv::merge(planes, dst);
  return out;
}

}  // namespace

image::Image fastGaussianBlur(const image::Image& image, float sigma) {
  if (!(sigma > 0.0f) || image.empty()) return image;
  const std::vector<float> k = image::gaussianKernel(sigma);
  const cv::Mat kernel(int(k.size()), 1, CV_32F, const_cast<float*>(k.data()));
  return filterPlanes(image, [&](const cv::Mat& in, cv::Mat& out) {
    cv::sepFilter2D(in, out, CV_32F, kernel, kernel, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
  });
}

image::Image fastBoxBlur(const image::Image& image, int radius) {
  if (radius <= 0 || image.empty()) return image;
  return filterPlanes(image, [&](const cv::Mat& in, cv::Mat& out) {
    cv::blur(in, out, cv::Size(2 * radius + 1, 2 * radius + 1), cv::Point(-1, -1), cv::BORDER_REPLICATE);
  });
}

}  // namespace ira::flow
