#include "ira/capture/graph_evaluation.h"

#include <algorithm>
#include <cmath>

#include "ira/core/check.h"
#include "ira/face/face_regions.h"

namespace ira::capture {

std::vector<float> poseActivation(const StaticPose& pose, const GroundTruth& truth) {
  std::vector<float> out(std::size_t(truth.frameCount), 0.0f);
  double norm = 0.0;
  for (const auto& [name, w] : pose.weights) norm += double(w) * w;
  if (norm <= 0) return out;
  for (int f = 0; f < truth.frameCount; ++f) {
    double dot = 0.0;
    for (const auto& [name, w] : pose.weights) {
      const int k = truth.shapeIndex(name);
      if (k >= 0) dot += double(w) * truth.weights(f, k);
    }
    out[std::size_t(f)] = float(dot / norm);
  }
  return out;
}

std::vector<PoseEdgeScore> scoreGraphEdges(const FlowGraph& graph, const Capture& capture, const GroundTruth& truth,
                                           const EdgeScoreParams& params) {
  IRA_CHECK(graph.frameCount <= truth.frameCount && capture.statics.size() == graph.poseNames.size(),
            "scoreGraphEdges: graph, capture and truth must match");
  std::vector<PoseEdgeScore> scores;
  const int frames = graph.frameCount;
  for (std::size_t s = 0; s < capture.statics.size(); ++s) {
    const StaticPose& pose = capture.statics[s];
    PoseEdgeScore score;
    score.pose = pose.name;
    const std::vector<float> a = poseActivation(pose, truth);
    for (int f = 0; f < frames; ++f) score.peakActivation = std::max(score.peakActivation, a[std::size_t(f)]);
    std::vector<bool> high(static_cast<std::size_t>(frames), false);
    for (int f = 0; f < frames; ++f) {
      high[std::size_t(f)] = score.peakActivation > 0 && a[std::size_t(f)] >= params.highFraction * score.peakActivation &&
                             a[std::size_t(f)] >= params.minActivation;
    }
    std::vector<bool> isKey(face::kFaceRegionCount, false);
    for (const std::string& r : pose.keyRegions) {
      for (int k = 0; k < face::kFaceRegionCount; ++k) isKey[std::size_t(k)] = isKey[std::size_t(k)] || r == face::faceRegionNames()[std::size_t(k)];
    }
    std::vector<int> keyFrames, allFrames;
    for (const StaticEdge& e : graph.staticEdges) {
      if (e.pose != int(s)) continue;
      ++score.edges;
      allFrames.push_back(e.frame);
      bool near = false;
      for (int f = std::max(0, e.frame - params.tolerance); f <= std::min(frames - 1, e.frame + params.tolerance); ++f) {
        near = near || high[std::size_t(f)];
      }
      score.edgesHigh += near;
      if (!isKey[std::size_t(e.region)]) continue;
      ++score.keyEdges;
      keyFrames.push_back(e.frame);
      score.keyEdgesHigh += near;
    }
    for (int f = 0; f < frames;) {
      if (!high[std::size_t(f)]) {
        ++f;
        continue;
      }
      int end = f;
      while (end + 1 < frames && high[std::size_t(end + 1)]) ++end;
      ++score.events;
      bool found = false, foundAny = false;
      for (int k : keyFrames) found = found || (k >= f - params.tolerance && k <= end + params.tolerance);
      for (int k : allFrames) foundAny = foundAny || (k >= f - params.tolerance && k <= end + params.tolerance);
      score.eventsFound += found;
      score.eventsFoundAny += foundAny;
      const int span = std::min(frames - 1, end + params.tolerance) - std::max(0, f - params.tolerance) + 1;
      score.recallChance += 1.0 - std::pow(1.0 - double(span) / frames, score.keyEdges);
      f = end + 1;
    }
    int nearEvent = 0;
    for (int f = 0; f < frames; ++f) {
      bool near = false;
      for (int g = std::max(0, f - params.tolerance); g <= std::min(frames - 1, f + params.tolerance); ++g) {
        near = near || high[std::size_t(g)];
      }
      nearEvent += near;
    }
    const double q = frames > 0 ? double(nearEvent) / frames : 0.0;
    score.chance = score.events > 0 ? 1.0 - std::pow(1.0 - q, score.edges) : 0.0;
    score.precisionChance = q;
    score.recallChance = score.events > 0 ? score.recallChance / score.events : 0.0;
    scores.push_back(score);
  }
  return scores;
}

}  // namespace ira::capture
