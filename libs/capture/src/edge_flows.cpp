#include "ira/capture/edge_flows.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>

#include "ira/capture/capture_frames.h"
#include "ira/capture/solve_energy.h"
#include "ira/core/cancel.h"
#include "ira/core/check.h"
#include "ira/core/parallel.h"
#include "ira/core/timer.h"
#include "ira/flow/flo_io.h"
#include "ira/flow/flow_field.h"
#include "ira/image/image_io.h"
#include "ira/image/sampling.h"

namespace ira::capture {
namespace fs = std::filesystem;

image::Image synchronizeFlow(const image::Image& flow, const image::Image& temporal, double offsetFrames) {
  IRA_CHECK(flow::isFlowField(flow) && flow::isFlowField(temporal), "synchronizeFlow: flow fields");
  image::Image out = flow;
  if (offsetFrames == 0.0) return out;
  for (int y = 0; y < flow.height(); ++y) {
    for (int x = 0; x < flow.width(); ++x) {
      const float u = flow.at(x, y, 0), v = flow.at(x, y, 1);
      if (flow::isUnknownFlow(u, v)) continue;
      float t[2] = {0, 0};
      image::sample(temporal, x + 0.5f + u, y + 0.5f + v, t, image::Interpolation::kBilinear, image::BorderMode::kClamp);
      out.at(x, y, 0) = float(u - offsetFrames * t[0]);
      out.at(x, y, 1) = float(v - offsetFrames * t[1]);
    }
  }
  return out;
}

image::Image synchronizeReverseFlow(const image::Image& flow, const image::Image& temporal, double offsetFrames) {
  IRA_CHECK(flow::isFlowField(flow) && flow::isFlowField(temporal), "synchronizeReverseFlow: flow fields");
  image::Image out = flow;
  if (offsetFrames == 0.0) return out;
  const int w = flow.width(), h = flow.height();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float t[2] = {0, 0};
      image::sample(temporal, x + 0.5f, y + 0.5f, t, image::Interpolation::kBilinear, image::BorderMode::kClamp);
      const float dx = float(offsetFrames) * t[0], dy = float(offsetFrames) * t[1];
      // B at (x + dx, y + dy), clamped to the image; unknown when any bilinear tap is.
      const float px = std::clamp(float(x) + dx, 0.0f, float(w - 1)) + 0.5f;
      const float py = std::clamp(float(y) + dy, 0.0f, float(h - 1)) + 0.5f;
      Vec2f b;
      const bool known = sampleKnownFlow(flow, px, py, b);
      out.at(x, y, 0) = known ? dx + b.x() : flow::kUnknownFlowValue;
      out.at(x, y, 1) = known ? dy + b.y() : flow::kUnknownFlowValue;
    }
  }
  return out;
}

namespace {

std::string frameName(int frame) {
  char buffer[16];
  std::snprintf(buffer, sizeof(buffer), "%05d", frame);
  return buffer;
}

}  // namespace

Expected<EdgeFlowStats> computeEdgeFlows(const Capture& capture, const FlowGraph& graph, const fs::path& outDir,
                                         const EdgeFlowParams& params) {
  const Timer timer;
  EdgeFlowStats stats;
  const int views = params.maxViews > 0 ? std::min(params.maxViews, capture.viewCount()) : capture.viewCount();
  const int frames = std::min(graph.frameCount, capture.frameCount);
  const std::size_t total = std::size_t(views) * (std::size_t(std::max(0, frames - 1)) + graph.staticEdges.size());
  std::atomic<std::size_t> done{0}, computed{0}, cached{0};
  auto flowFile = [&](const fs::path& file, const image::Image& a, const image::Image& b) -> Expected<image::Image> {
    std::error_code ec;
    if (fs::exists(file, ec)) {
      auto f = flow::readFlo(file);
      if (f && f->width() == a.width() && f->height() == a.height()) {
        ++cached;
        return std::move(*f);
      }
    }
    IRA_TRY_ASSIGN(image::Image f, flow::computeFlow(a, b, params.flow));
    ++computed;
    return f;
  };
  for (int v = 0; v < views; ++v) {
    const CaptureView& view = capture.views[std::size_t(v)];
    const fs::path dir = outDir / view.camera.name;
    const double offset = params.synchronise ? view.timeOffsetSeconds * capture.fps : 0.0;
    // Frames: all of them (temporal edges need every frame); decoded once in order.
    std::vector<image::Image> dynamic(static_cast<std::size_t>(frames));
    {
      IRA_TRY_ASSIGN(CaptureFrames reader, CaptureFrames::open(capture, v));
      for (int f = 0; f < frames; ++f) {
        if (cancelRequested()) return Error::cancelled();
        IRA_TRY_ASSIGN(dynamic[std::size_t(f)], reader.frame(f));
      }
    }
    std::map<int, image::Image> statics;
    for (const StaticEdge& e : graph.staticEdges) {
      if (statics.count(e.pose) != 0) continue;
      IRA_TRY_ASSIGN(statics[e.pose], loadStaticImage(capture, e.pose, v));
    }
    std::vector<Error> errors;
    std::mutex mutex;
    auto fail = [&](const Error& e) {
      std::lock_guard lock(mutex);
      errors.push_back(e);
    };
    // Temporal flows first (the synchronisation of static flows uses them).
    std::vector<image::Image> temporal(std::size_t(std::max(0, frames - 1)));
    parallelFor(0, temporal.size(), [&](std::size_t f) {
      if (cancelRequested()) return;
      const fs::path file = dir / ("temporal_" + frameName(int(f)) + ".flo");
      auto flow = flowFile(file, dynamic[f], dynamic[f + 1]);
      if (!flow) return fail(flow.error());
      if (auto s = flow::writeFlo(file, *flow); !s) return fail(s.error());
      temporal[f] = std::move(*flow);
      if (params.onFlow) params.onFlow(++done, total);
    });
    if (cancelRequested()) return Error::cancelled();
    if (!errors.empty()) return errors.front();
    parallelFor(0, graph.staticEdges.size(), [&](std::size_t i) {
      if (cancelRequested()) return;
      const StaticEdge& e = graph.staticEdges[i];
      if (e.frame >= frames) return;
      const std::string stem = "static_" + graph.poseNames[std::size_t(e.pose)] + "_" + frameName(e.frame);
      const fs::path file = dir / (stem + ".flo");
      const fs::path confFile = dir / (stem + "_conf.exr");
      std::error_code ec;
      const bool had = fs::exists(file, ec);
      const image::Image& a = statics.at(e.pose);
      const image::Image& b = dynamic[std::size_t(e.frame)];
      auto flow = flowFile(file, a, b);
      if (!flow) return fail(flow.error());
      image::Image synced = std::move(*flow);
      if (!had && offset != 0.0 && !temporal.empty()) {
        // The camera's own velocity at its frame f: temporal flow f -> f+1 (the last one at the end).
        const int t = std::min(e.frame, int(temporal.size()) - 1);
        synced = synchronizeFlow(synced, temporal[std::size_t(t)], offset);
      }
      if (!had) {
        if (auto s = flow::writeFlo(file, synced); !s) return fail(s.error());
      }
      if (!fs::exists(confFile, ec)) {
        const image::Image conf = flow::nccConfidence(a, b, synced, params.confidence);
        if (auto s = image::saveImage(confFile, conf); !s) return fail(s.error());
      }
      if (params.onFlow) params.onFlow(++done, total);
    });
    if (cancelRequested()) return Error::cancelled();
    if (!errors.empty()) return errors.front();
  }
  stats.flowsComputed = computed;
  stats.flowsCached = cached;
  stats.seconds = timer.seconds();
  return stats;
}

}  // namespace ira::capture
