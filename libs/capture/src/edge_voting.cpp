#include "ira/capture/edge_voting.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ira/core/check.h"

namespace ira::capture {

ConfidenceCurves::ConfidenceCurves(int poseCount, int frameCount)
    : poses(poseCount), frames(frameCount),
      values(std::size_t(poseCount) * face::kFaceRegionCount * std::size_t(frameCount),
             std::numeric_limits<float>::quiet_NaN()) {
  IRA_CHECK(poseCount >= 0 && frameCount >= 0, "ConfidenceCurves: sizes >= 0");
}

bool ConfidenceCurves::computed(int pose, int frame) const {
  for (int r = 0; r < face::kFaceRegionCount; ++r) {
    if (!std::isnan(at(pose, r, frame))) return true;
  }
  return false;
}

const char* voteFloorName(VoteFloor floor) { return floor == VoteFloor::kMedian ? "median" : "none"; }

bool parseVoteFloor(const std::string& name, VoteFloor& out) {
  if (name == "none") {
    out = VoteFloor::kNone;
  } else if (name == "median") {
    out = VoteFloor::kMedian;
  } else {
    return false;
  }
  return true;
}

ConfidenceCurves votingValues(const ConfidenceCurves& curves, VoteFloor floor) {
  constexpr int kR = face::kFaceRegionCount;
  ConfidenceCurves out = curves;
  if (floor == VoteFloor::kNone || curves.poses < 2) return out;
  std::vector<int> full;  // frames flowed for every pose
  for (int f = 0; f < curves.frames; ++f) {
    bool all = true;
    for (int s = 0; s < curves.poses && all; ++s) all = curves.computed(s, f);
    if (all) full.push_back(f);
  }
  if (full.empty()) return out;
  std::vector<float> median(full.size()), values;
  for (int r = 0; r < kR; ++r) {
    for (std::size_t i = 0; i < full.size(); ++i) {
      values.clear();
      for (int s = 0; s < curves.poses; ++s) {
        const float c = curves.at(s, r, full[i]);
        if (!std::isnan(c)) values.push_back(c);
      }
      std::sort(values.begin(), values.end());
      const std::size_t n = values.size();
      median[i] = n == 0 ? 0.0f : n % 2 == 1 ? values[n / 2] : 0.5f * (values[n / 2 - 1] + values[n / 2]);
    }
    std::size_t next = 0;  // first full frame >= f
    for (int f = 0; f < curves.frames; ++f) {
      while (next < full.size() && full[next] < f) ++next;
      float m = 0.0f;
      if (next < full.size() && full[next] == f) {
        m = median[next];
      } else if (next == 0) {
        m = median.front();
      } else if (next == full.size()) {
        m = median.back();
      } else {
        m = std::max(median[next - 1], median[next]);
      }
      for (int s = 0; s < curves.poses; ++s) {
        float& v = out.at(s, r, f);
        if (!std::isnan(v)) v = std::max(0.0f, v - m);
      }
    }
  }
  return out;
}

VotingResult voteStaticEdges(const ConfidenceCurves& curves, const VotingParams& params) {
  IRA_CHECK(params.hatSlope > 0 && params.stopFraction > 0 && params.stopFraction <= 1 && params.maxEdges >= 0,
            "voteStaticEdges: hatSlope > 0, stopFraction in (0, 1], maxEdges >= 0");
  constexpr int kR = face::kFaceRegionCount;
  const ConfidenceCurves values = votingValues(curves, params.floor);
  ConfidenceCurves work = values;
  VotingResult result;
  auto findMax = [&](int& pose, int& region, int& frame) {
    float best = -std::numeric_limits<float>::infinity();
    for (int s = 0; s < work.poses; ++s) {
      for (int r = 0; r < kR; ++r) {
        for (int f = 0; f < work.frames; ++f) {
          const float v = work.at(s, r, f);
          if (!std::isnan(v) && v > best) {
            best = v;
            pose = s;
            region = r;
            frame = f;
          }
        }
      }
    }
    return best;
  };
  int pose = -1, region = -1, frame = -1;
  result.initialMaximum = findMax(pose, region, frame);
  if (pose < 0 || !(result.initialMaximum > 0)) {
    result.initialMaximum = std::max(0.0f, result.initialMaximum);
    return result;
  }
  result.threshold = params.stopFraction * result.initialMaximum;
  const int reach = int(std::ceil(1.0f / params.hatSlope));
  for (int it = 0; it < params.maxEdges; ++it) {
    const float best = findMax(pose, region, frame);
    if (pose < 0 || !(best >= result.threshold)) break;
    result.edges.push_back({pose, frame, region, best, it});
    for (int r = 0; r < kR; ++r) {
      const float scale = r == region ? best : values.at(pose, r, frame);
      if (std::isnan(scale)) continue;
      for (int f = std::max(0, frame - reach); f <= std::min(work.frames - 1, frame + reach); ++f) {
        float& v = work.at(pose, r, f);
        if (std::isnan(v)) continue;
        const float hat = std::max(0.0f, 1.0f - params.hatSlope * float(std::abs(f - frame)));
        v -= scale * hat;
      }
    }
    // The selected flow is accounted for: never select (pose, frame) again.
    for (int r = 0; r < kR; ++r) {
      float& v = work.at(pose, r, frame);
      if (!std::isnan(v)) v = -std::numeric_limits<float>::infinity();
    }
  }
  return result;
}

}  // namespace ira::capture
