#include "ira/capture/detail_transfer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "ira/capture/capture_frames.h"
#include "ira/capture/surface_raster.h"
#include "ira/core/check.h"
#include "ira/core/parallel.h"
#include "ira/face/blendshape_rig.h"
#include "ira/face/face_regions.h"
#include "ira/face/skin_maps.h"
#include "ira/flow/flo_io.h"
#include "ira/image/resize.h"

namespace ira::capture {
namespace fs = std::filesystem;

namespace {

float sampleBilinear(const image::Image& img, double u, double v) {
  const double x = std::clamp(u, 0.0, double(img.width() - 1)), y = std::clamp(v, 0.0, double(img.height() - 1));
  const int x0 = std::min(int(x), img.width() - 1), y0 = std::min(int(y), img.height() - 1);
  const int x1 = std::min(x0 + 1, img.width() - 1), y1 = std::min(y0 + 1, img.height() - 1);
  const float a = float(x - x0), b = float(y - y0);
  return (1 - a) * (1 - b) * img.at(x0, y0) + a * (1 - b) * img.at(x1, y0) + (1 - a) * b * img.at(x0, y1) +
         a * b * img.at(x1, y1);
}

}  // namespace

struct DetailTransfer::Impl {
  Capture capture;
  DetailTransferParams params;
  std::vector<int> views;
  std::vector<CaptureCamera> cameras;              // per chosen view, at flow resolution
  std::vector<std::vector<image::Image>> statics;  // [view][pose]
  std::vector<CaptureFrames> frames;               // per chosen view
};

DetailTransfer::DetailTransfer() : impl_(std::make_unique<Impl>()) {}
DetailTransfer::DetailTransfer(DetailTransfer&&) noexcept = default;
DetailTransfer& DetailTransfer::operator=(DetailTransfer&&) noexcept = default;
DetailTransfer::~DetailTransfer() = default;

int DetailTransfer::poseCount() const { return int(impl_->capture.statics.size()); }

Expected<DetailTransfer> DetailTransfer::open(const Capture& capture, const DetailTransferParams& params) {
  if (!(params.scale > 0 && params.scale <= 1)) return Error::invalidInput("expected in (0, 1]").atField("scale");
  if (!(params.confidencePower > 0)) return Error::invalidInput("expected > 0").atField("confidence_power");
  if (capture.statics.empty()) return Error::invalidInput("the capture has no static poses");
  DetailTransfer out;
  Impl& m = *out.impl_;
  m.capture = capture;
  m.params = params;
  m.views = params.views.empty() ? std::vector<int>{capture.primaryCamera} : params.views;
  for (int v : m.views) {
    if (v < 0 || v >= capture.viewCount()) return Error::invalidInput("no camera " + std::to_string(v)).atField("views");
    const CaptureCamera& cam = capture.views[std::size_t(v)].camera;
    const int w = std::max(8, int(std::lround(cam.width * params.scale)));
    const int h = std::max(8, int(std::lround(cam.height * params.scale)));
    m.cameras.push_back(scaleCamera(cam, w, h));
    std::vector<image::Image> poses;
    for (int s = 0; s < int(capture.statics.size()); ++s) {
      IRA_TRY_ASSIGN(const image::Image full, loadStaticImage(capture, s, v));
      poses.push_back(image::resize(full, w, h));
    }
    m.statics.push_back(std::move(poses));
    IRA_TRY_ASSIGN(CaptureFrames reader, CaptureFrames::open(capture, v));
    m.frames.push_back(std::move(reader));
  }
  return out;
}

Expected<FrameDetailWeights> DetailTransfer::frameWeights(int frame, std::span<const Vec3f> positions,
                                                          const PartMesh& occluder) {
  Impl& m = *impl_;
  if (frame < 0 || frame >= m.capture.frameCount) return Error::invalidInput("frame out of range").atField("frame");
  for (std::uint32_t v : occluder.vertices) {
    if (v >= positions.size()) return Error::invalidInput("positions do not cover the occluder mesh's vertices");
  }
  const int poses = poseCount();
  const int vertexCount = int(positions.size());
  const std::vector<Vec3f> all(positions.begin(), positions.end());
  const std::vector<Vec3f> occluderPositions = occluder.gather(all);
  std::vector<double> sum(std::size_t(poses) * vertexCount, 0.0);
  std::vector<int> seen(static_cast<std::size_t>(vertexCount), 0);
  for (std::size_t vi = 0; vi < m.views.size(); ++vi) {
    const CaptureCamera& cam = m.cameras[vi];
    IRA_TRY_ASSIGN(const image::Image full, m.frames[vi].frame(frame));
    const image::Image dynamic = image::resize(full, cam.width, cam.height);
    const SurfaceRaster raster = rasterizeSurface(occluder.mesh, occluderPositions, cam);
    // Visible vertices and their pixel positions.
    std::vector<Vec2d> pixel(static_cast<std::size_t>(vertexCount));
    std::vector<bool> visible(static_cast<std::size_t>(vertexCount), false);
    for (int i = 0; i < vertexCount; ++i) {
      const Vec3d p = all[std::size_t(i)].cast<double>();
      const Vec2d uv = cam.project(p);
      if (!uv.allFinite()) continue;
      const int x = int(std::lround(uv.x())), y = int(std::lround(uv.y()));
      if (x < 0 || y < 0 || x >= cam.width || y >= cam.height || !raster.covered(x, y)) continue;
      const double depth = cam.toCamera(p).z();
      if (depth > raster.depth[std::size_t(y) * cam.width + x] + m.params.occlusionToleranceCm) continue;
      visible[std::size_t(i)] = true;
      pixel[std::size_t(i)] = uv;
      ++seen[std::size_t(i)];
    }
    std::vector<image::Image> confidence(static_cast<std::size_t>(poses));
    std::vector<Error> errors(static_cast<std::size_t>(poses), Error::invalidInput(""));
    std::vector<bool> failed(static_cast<std::size_t>(poses), false);
    // Per pose: the flow static -> dynamic and its NCC in the static's domain (the graph's and
    // the tracking's confidence), and the flow dynamic -> static that says where a vertex seen
    // at x_p in the frame lies in the static image.
    std::vector<image::Image> back(static_cast<std::size_t>(poses));
    std::vector<image::Image> dynamicConfidence(static_cast<std::size_t>(poses));
    auto flowOf = [&](const image::Image& a, const image::Image& b, const std::string& name) -> Expected<image::Image> {
      fs::path file;
      if (!m.params.cacheDir.empty()) {
        char suffix[32];
        std::snprintf(suffix, sizeof(suffix), "_%05d.flo", frame);
        file = m.params.cacheDir / cam.name / (name + suffix);
      }
      std::error_code ec;
      if (!file.empty() && fs::exists(file, ec)) {
        auto f = flow::readFlo(file);
        if (f && f->width() == a.width() && f->height() == a.height()) return std::move(*f);
      }
      IRA_TRY_ASSIGN(image::Image f, flow::computeFlow(a, b, m.params.flow));
      if (!file.empty()) IRA_TRY(flow::writeFlo(file, f));
      return f;
    };
    parallelFor(0, std::size_t(poses), [&](std::size_t s) {
      const image::Image& target = m.statics[vi][s];
      const std::string& name = m.capture.statics[s].name;
      auto forward = flowOf(target, dynamic, name + "_to_frame");
      auto backward = forward ? flowOf(dynamic, target, "frame_to_" + name) : forward;
      if (!backward) {
        errors[s] = backward.error();
        failed[s] = true;
        return;
      }
      confidence[s] = flow::nccConfidence(target, dynamic, *forward, m.params.confidence);
      if (m.params.symmetric) dynamicConfidence[s] = flow::nccConfidence(dynamic, target, *backward, m.params.confidence);
      back[s] = std::move(*backward);
    });
    for (int s = 0; s < poses; ++s) {
      if (failed[std::size_t(s)]) return errors[std::size_t(s)];
    }
    for (int s = 0; s < poses; ++s) {
      for (int i = 0; i < vertexCount; ++i) {
        if (!visible[std::size_t(i)]) continue;
        const Vec2d& xp = pixel[std::size_t(i)];
        const image::Image& b = back[std::size_t(s)];
        const int bx = std::clamp(int(std::lround(xp.x())), 0, b.width() - 1);
        const int by = std::clamp(int(std::lround(xp.y())), 0, b.height() - 1);
        const double xq = xp.x() + b.at(bx, by, 0), yq = xp.y() + b.at(bx, by, 1);
        double c = sampleBilinear(confidence[std::size_t(s)], xq, yq);
        if (m.params.symmetric) {
          c = std::sqrt(std::max(0.0, c) * std::max(0.0f, sampleBilinear(dynamicConfidence[std::size_t(s)], xp.x(), xp.y())));
        }
        sum[std::size_t(s) * vertexCount + i] += c;
      }
    }
  }
  FrameDetailWeights out;
  out.frame = frame;
  out.poseCount = poses;
  out.vertexCount = vertexCount;
  out.weights.assign(sum.size(), 0.0f);
  out.seenViews.resize(std::size_t(vertexCount));
  for (int i = 0; i < vertexCount; ++i) out.seenViews[std::size_t(i)] = std::uint8_t(std::min(seen[std::size_t(i)], 255));
  for (int i = 0; i < vertexCount; ++i) {
    double total = 0.0;
    for (int s = 0; s < poses; ++s) {
      const std::size_t k = std::size_t(s) * vertexCount + i;
      const double mean = seen[std::size_t(i)] > 0 ? sum[k] / seen[std::size_t(i)] : 0.0;
      const double w = std::pow(std::max(mean, 0.0), double(m.params.confidencePower));
      out.weights[k] = float(w);
      total += w;
    }
    if (total < m.params.minTotal) {
      for (int s = 0; s < poses; ++s) out.weights[std::size_t(s) * vertexCount + i] = s == 0 ? 1.0f : 0.0f;
      continue;
    }
    for (int s = 0; s < poses; ++s) out.weights[std::size_t(s) * vertexCount + i] /= float(total);
  }
  return out;
}

Expected<std::vector<DetailMaps>> syntheticStaticDetailMaps(const face::FaceModel& model, const Capture& capture,
                                                            int size, std::uint32_t seed) {
  const face::GeometryPart* facePart = model.part("Face");
  if (facePart == nullptr || model.landmarks68.size() != 68) {
    return Error::invalidInput("the face model needs a \"Face\" part and 68 landmarks");
  }
  if (size < 8) return Error::invalidInput("expected >= 8").atField("size");
  const face::FaceRegions regions = face::computeFaceRegions(model.neutral, model.landmarks68, *facePart);
  face::SkinMapParams skinParams;
  skinParams.size = size;
  skinParams.seed = seed + 6;  // as the capture's scene (capture_scene.cpp)
  const face::SkinMaps neutral = face::makeSkinMaps(model.neutral, &regions.weights, skinParams);
  const face::BlendshapeRig rig(model);
  std::vector<DetailMaps> out;
  std::vector<Vec3f> positions;
  for (const StaticPose& pose : capture.statics) {
    face::RigPose rigPose;
    rigPose.expressionWeights.assign(model.expressions.size(), 0.0f);
    for (const auto& [name, weight] : pose.weights) {
      const int k = model.expressionIndex(name);
      if (k < 0) return Error::invalidInput("static pose '" + pose.name + "': the model has no expression '" + name + "'");
      rigPose.expressionWeights[std::size_t(k)] = weight;
    }
    const bool isNeutral = pose.weights.empty();
    if (!isNeutral) rig.evaluate(rigPose, positions);
    const face::SkinMaps maps =
        isNeutral ? neutral : face::makeExpressionSkinMaps(neutral, model.neutral, positions, skinParams);
    out.push_back({maps.albedo, maps.height});
  }
  return out;
}

DetailMaps blendDetailMaps(const mesh::Mesh& mesh, const mesh::UvRaster& raster, const FrameDetailWeights& weights,
                           const std::vector<DetailMaps>& statics) {
  IRA_CHECK(int(statics.size()) == weights.poseCount && !statics.empty(), "blendDetailMaps: one map set per pose");
  IRA_CHECK(int(mesh.positions.size()) == weights.vertexCount, "blendDetailMaps: weights are per mesh vertex");
  const int w = raster.width, h = raster.height;
  for (const DetailMaps& s : statics) {
    IRA_CHECK(s.albedo.width() == w && s.albedo.height() == h && s.displacement.width() == w &&
                  s.displacement.height() == h && s.albedo.channels() == 3 && s.displacement.channels() == 1,
              "blendDetailMaps: maps must match the raster");
  }
  DetailMaps out{statics[0].albedo, statics[0].displacement};
  const int poses = weights.poseCount;
  parallelFor(0, std::size_t(h), [&](std::size_t row) {
    const int y = int(row);
    std::vector<float> wq(static_cast<std::size_t>(poses));
    for (int x = 0; x < w; ++x) {
      const std::size_t t = raster.index(x, y);
      if (raster.face[t] < 0) continue;
      const auto& c = raster.corners[t];
      const Vec3f& b = raster.barycentric[t];
      float total = 0.0f;
      for (int q = 0; q < poses; ++q) {
        float v = 0.0f;
        for (int k = 0; k < 3; ++k) v += b[k] * weights.at(q, int(mesh.cornerPosition[c[std::size_t(k)]]));
        wq[std::size_t(q)] = std::max(v, 0.0f);
        total += wq[std::size_t(q)];
      }
      if (!(total > 0)) continue;
      Vec3f albedo = Vec3f::Zero();
      float displacement = 0.0f;
      for (int q = 0; q < poses; ++q) {
        const float a = wq[std::size_t(q)] / total;
        if (a == 0.0f) continue;
        const DetailMaps& s = statics[std::size_t(q)];
        for (int ch = 0; ch < 3; ++ch) albedo[ch] += a * s.albedo.at(x, y, ch);
        displacement += a * s.displacement.at(x, y);
      }
      for (int ch = 0; ch < 3; ++ch) out.albedo.at(x, y, ch) = albedo[ch];
      out.displacement.at(x, y) = displacement;
    }
  });
  return out;
}

}  // namespace ira::capture
