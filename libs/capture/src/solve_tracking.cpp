#include "ira/capture/solve_tracking.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <atomic>
#include <set>

#include "ira/core/atomic_file.h"
#include "ira/core/parallel.h"
#include "ira/core/timer.h"
#include "ira/flow/flow_field.h"
#include "ira/image/sampling.h"

namespace ira::capture {
namespace fs = std::filesystem;

namespace {

std::string poseFile(const SolvePoseId& id) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), id.isStatic ? "static_%02d.pose" : "frame_%05d.pose", id.index);
  return buffer;
}

// Reads all poses of `ids` from dir into states (slots); false when any is missing.
bool readAll(const fs::path& dir, const std::vector<SolvePoseId>& ids, std::size_t nv, std::vector<PoseState>& out) {
  if (dir.empty()) return false;
  std::vector<PoseState> read;
  for (const SolvePoseId& id : ids) {
    auto s = readPoseState(dir / poseFile(id), nv);
    if (!s) return false;
    read.push_back(std::move(*s));
  }
  out = std::move(read);
  return true;
}

Status writeAll(const fs::path& dir, const std::vector<SolvePoseId>& ids, const std::vector<PoseState>& states) {
  if (dir.empty()) return {};
  for (std::size_t k = 0; k < ids.size(); ++k) IRA_TRY(writePoseState(dir / poseFile(ids[k]), states[k]));
  return {};
}

std::shared_ptr<const std::vector<SolveEdgeView>> share(const std::vector<SolveEdgeView>& views) {
  return std::shared_ptr<const std::vector<SolveEdgeView>>(&views, [](const std::vector<SolveEdgeView>*) {});
}

}  // namespace

Status writePoseState(const fs::path& path, const PoseState& state) {
  std::string bytes;
  const std::uint64_t n = state.x.size();
  bytes.append(reinterpret_cast<const char*>(&n), sizeof(n));
  for (const Vec3d& x : state.x) bytes.append(reinterpret_cast<const char*>(x.data()), 3 * sizeof(double));
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) bytes.append(reinterpret_cast<const char*>(&state.R(r, c)), sizeof(double));
  }
  bytes.append(reinterpret_cast<const char*>(state.t.data()), 3 * sizeof(double));
  return writeTextAtomic(path, bytes);
}

Expected<PoseState> readPoseState(const fs::path& path, std::size_t vertexCount) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::notFound("no pose file").inFile(path);
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof(n));
  if (!in || n != vertexCount) return Error::invalidInput("pose file has the wrong vertex count").inFile(path);
  PoseState s;
  s.x.resize(n);
  for (Vec3d& x : s.x) in.read(reinterpret_cast<char*>(x.data()), 3 * sizeof(double));
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) in.read(reinterpret_cast<char*>(&s.R(r, c)), sizeof(double));
  }
  in.read(reinterpret_cast<char*>(s.t.data()), 3 * sizeof(double));
  if (!in) return Error::invalidInput("truncated pose file").inFile(path);
  return s;
}

std::vector<int> selectKeyframes(const SolveInput& input) {
  std::set<int> keys;
  const int frames = input.graph.frameCount;
  if (frames > 0) {
    keys.insert(0);
    keys.insert(frames - 1);
  }
  for (const SolveEdge& e : input.statics) keys.insert(e.q);
  return {keys.begin(), keys.end()};
}

std::vector<SolveEdgeView> concatenateTemporalFlows(const SolveInput& input, int a, int b) {
  std::vector<SolveEdgeView> out(input.cameras.size());
  parallelFor(0, input.cameras.size(), [&](std::size_t c) {
    const image::Image& first = input.temporal[std::size_t(a)].views[c].flow;
    if (first.empty()) return;
    const int w = first.width(), h = first.height();
    SolveEdgeView& ev = out[c];
    ev.flow = flow::makeFlowField(w, h);
    ev.confidence = image::Image(w, h, 1, 0.0f);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        float px = x + 0.5f, py = y + 0.5f, conf = 1.0f;
        bool ok = true;
        for (int f = a; f < b && ok; ++f) {
          const SolveEdgeView& t = input.temporal[std::size_t(f)].views[c];
          Vec2f uv;
          if (!sampleKnownFlow(t.flow, px, py, uv)) {
            ok = false;
            break;
          }
          if (!t.confidence.empty()) conf *= std::clamp(image::sampleChannel(t.confidence, px, py, 0), 0.0f, 1.0f);
          px += uv.x();
          py += uv.y();
        }
        ev.flow.at(x, y, 0) = ok ? px - (x + 0.5f) : flow::kUnknownFlowValue;
        ev.flow.at(x, y, 1) = ok ? py - (y + 0.5f) : flow::kUnknownFlowValue;
        ev.confidence.at(x, y) = ok ? conf : 0.0f;
      }
    }
  });
  return out;
}

PoseState artistPose(const SolveInput& input) {
  PoseState s;
  s.x = input.mesh.artist;
  return s;
}

Expected<TrackingResult> trackPerformance(const SolveInput& input, const TrackingParams& params) {
  TrackingResult result;
  const int frames = input.graph.frameCount;
  const int S = int(input.capture.statics.size());
  const std::size_t nv = input.mesh.size();
  result.frames.assign(std::size_t(frames), artistPose(input));
  result.statics.assign(std::size_t(S), artistPose(input));
  if (!params.stateDir.empty()) fs::create_directories(params.stateDir);

  // Stage 1: keyframes + statics (or everything).
  const Timer keyTimer;
  result.keyframes = params.keyframes ? selectKeyframes(input) : std::vector<int>{};
  if (!params.keyframes) {
    for (int f = 0; f < frames; ++f) result.keyframes.push_back(f);
  }
  SolveGraph key;
  std::vector<int> slotOfFrame(std::size_t(frames), -1);
  for (int s = 0; s < S; ++s) key.poses.push_back({true, s});
  for (int f : result.keyframes) {
    slotOfFrame[std::size_t(f)] = int(key.poses.size());
    key.poses.push_back({false, f});
  }
  key.fixed.assign(key.poses.size(), false);
  key.ground = 0;
  for (const SolveEdge& e : input.statics) {
    key.edges.push_back({e.p, slotOfFrame[std::size_t(e.q)], share(e.views), e.posedSource, e.sourceR, e.sourceT});
  }
  std::vector<std::vector<SolveEdgeView>> concatenated(result.keyframes.size());
  for (std::size_t k = 0; k + 1 < result.keyframes.size(); ++k) {
    const int a = result.keyframes[k], b = result.keyframes[k + 1];
    if (b == a + 1) {
      key.edges.push_back({slotOfFrame[std::size_t(a)], slotOfFrame[std::size_t(b)], share(input.temporal[std::size_t(a)].views)});
    } else {
      concatenated[k] = concatenateTemporalFlows(input, a, b);
      key.edges.push_back({slotOfFrame[std::size_t(a)], slotOfFrame[std::size_t(b)], share(concatenated[k])});
    }
  }
  std::vector<PoseState> keyStates(key.poses.size(), artistPose(input));
  if (!params.initialTransforms.empty()) {
    for (std::size_t k = 0; k < key.poses.size(); ++k) {
      const SolvePoseId id = key.poses[k];
      if (id.isStatic || std::size_t(id.index) >= params.initialTransforms.size()) continue;
      keyStates[k].R = params.initialTransforms[std::size_t(id.index)].first;
      keyStates[k].t = params.initialTransforms[std::size_t(id.index)].second;
    }
  }
  if (params.onProgress) params.onProgress("key", 0, 1);
  if (readAll(params.stateDir, key.poses, nv, keyStates)) {
    result.keyFromCache = true;
  } else {
    result.keyStats = minimizeEnergy(input, key, keyStates, params.solve);
    IRA_TRY(writeAll(params.stateDir, key.poses, keyStates));
  }
  for (std::size_t k = 0; k < key.poses.size(); ++k) {
    const SolvePoseId id = key.poses[k];
    (id.isStatic ? result.statics : result.frames)[std::size_t(id.index)] = keyStates[k];
  }
  result.keySeconds = keyTimer.seconds();
  if (params.onProgress) params.onProgress("key", 1, 1);

  // Stage 2: spans of in-betweens, independently, keyframes fixed.
  const Timer tweenTimer;
  std::vector<std::pair<int, int>> spans;
  for (std::size_t k = 0; params.tweens && k + 1 < result.keyframes.size(); ++k) {
    if (result.keyframes[k + 1] - result.keyframes[k] > 1) spans.push_back({result.keyframes[k], result.keyframes[k + 1]});
  }
  SolveParams tween = params.solve;
  tween.outerIterations = params.tweenOuterIterations;
  tween.zeta = 0.0;
  tween.gamma = 0.0;
  std::vector<Status> status(spans.size());
  std::vector<char> cached(spans.size(), 0);
  std::atomic<std::size_t> done{0};
  parallelFor(0, spans.size(), [&](std::size_t k) {
    const auto [a, b] = spans[k];
    SolveGraph g;
    for (int f = a; f <= b; ++f) {
      g.poses.push_back({false, f});
      g.fixed.push_back(f == a || f == b);
    }
    for (int f = a; f < b; ++f) g.edges.push_back({f - a, f + 1 - a, share(input.temporal[std::size_t(f)].views)});
    std::vector<PoseState> states(g.poses.size());
    const PoseState& A = result.frames[std::size_t(a)];
    const PoseState& B = result.frames[std::size_t(b)];
    for (int f = a; f <= b; ++f) {
      const double s = double(f - a) / double(b - a);
      PoseState& st = states[std::size_t(f - a)];
      st = s < 0.5 ? A : B;
      for (std::size_t i = 0; i < nv; ++i) st.x[i] = (1 - s) * A.x[i] + s * B.x[i];
    }
    std::vector<SolvePoseId> inner(g.poses.begin() + 1, g.poses.end() - 1);
    std::vector<PoseState> innerStates;
    if (readAll(params.stateDir, inner, nv, innerStates)) {
      cached[k] = 1;
      for (std::size_t j = 0; j < innerStates.size(); ++j) states[j + 1] = innerStates[j];
    } else {
      minimizeEnergy(input, g, states, tween, false);
      innerStates.assign(states.begin() + 1, states.end() - 1);
      status[k] = writeAll(params.stateDir, inner, innerStates);
    }
    for (int f = a + 1; f < b; ++f) result.frames[std::size_t(f)] = states[std::size_t(f - a)];
    if (params.onProgress) params.onProgress("tween", ++done, spans.size());
  });
  for (const Status& s : status) IRA_TRY(s);
  for (char c : cached) (c ? result.tweenSpansCached : result.tweenSpansSolved) += 1;
  result.tweenSeconds = tweenTimer.seconds();
  return result;
}

std::vector<PoseState> chainTemporalFlows(const SolveInput& input, const PoseState& start, const SolveParams& params,
                                          const std::function<void(std::size_t, std::size_t)>& onFrame) {
  const int frames = input.graph.frameCount;
  std::vector<PoseState> out(std::size_t(frames), start);
  SolveParams p = params;
  p.zeta = 0.0;
  p.gamma = 0.0;
  for (int f = 1; f < frames; ++f) {
    SolveGraph g;
    g.poses = {{false, f - 1}, {false, f}};
    g.fixed = {true, false};
    g.edges.push_back({0, 1, share(input.temporal[std::size_t(f - 1)].views)});
    std::vector<PoseState> states = {out[std::size_t(f - 1)], out[std::size_t(f - 1)]};
    minimizeEnergy(input, g, states, p, false);
    out[std::size_t(f)] = states[1];
    if (onFrame) onFrame(std::size_t(f), std::size_t(frames - 1));
  }
  return out;
}

}  // namespace ira::capture
