#include "ira/face/face_regions.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "ira/core/check.h"
#include "ira/core/parallel.h"
#include "ira/mesh/adjacency.h"

namespace ira::face {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kSnapTolerance = 0.5f;  // cm: vertices this close to the projection line compete

// The direction the face looks along: unit(left x up), left = from the subject's right jaw end
// (landmark 0) to the left one (16), up = from the lower lip to the brows (right-handed axes;
// +z on ICT).
Vec3f faceForward(const mesh::Mesh& neutral, std::span<const std::uint32_t> landmarks) {
  auto lm = [&](int i) -> Vec3f { return neutral.positions[landmarks[static_cast<std::size_t>(i)]]; };
  Vec3f brows = Vec3f::Zero();
  for (int i = 17; i <= 26; ++i) brows += lm(i) / 10.0f;
  Vec3f lip = Vec3f::Zero();
  for (int i = 55; i <= 59; ++i) lip += lm(i) / 5.0f;
  const Vec3f left = lm(16) - lm(0);
  const Vec3f forward = left.cross(brows - lip);
  IRA_CHECK(forward.norm() > 0.0f, "landmarks68: degenerate layout (jaw ends and brow/lip axis are parallel)");
  return forward.normalized();
}

// A seed point in cm: a landmark (vertex = its index) or a constructed point (vertex = kNoIndex).
struct Seed {
  Vec3f point;
  std::uint32_t vertex = mesh::kNoIndex;
};
using SeedSet = std::vector<Seed>;

std::array<SeedSet, kFaceRegionCount> regionSeeds(const mesh::Mesh& neutral,
                                                  std::span<const std::uint32_t> landmarks) {
  auto lm = [&](int i) -> Vec3f { return neutral.positions[landmarks[static_cast<std::size_t>(i)]]; };
  auto mid = [&](int a, int b) -> Vec3f { return 0.5f * (lm(a) + lm(b)); };
  auto range = [&](SeedSet& set, int first, int last) {
    for (int i = first; i <= last; ++i) set.push_back({lm(i), landmarks[static_cast<std::size_t>(i)]});
  };
  auto mean = [&](int first, int last) {
    Vec3f sum = Vec3f::Zero();
    for (int i = first; i <= last; ++i) sum += lm(i);
    return Vec3f(sum / static_cast<float>(last - first + 1));
  };

  std::array<SeedSet, kFaceRegionCount> seeds;
  // Brows and eyes. Multi-PIE: 17-21 and 36-41 are the subject's right.
  range(seeds[kRegionBrowR], 17, 21);
  range(seeds[kRegionBrowL], 22, 26);
  range(seeds[kRegionEyeR], 36, 41);
  seeds[kRegionEyeR].push_back({mean(36, 41)});
  range(seeds[kRegionEyeL], 42, 47);
  seeds[kRegionEyeL].push_back({mean(42, 47)});

  // Forehead: the brows moved up by the brow-to-eye distance.
  const Vec3f browMean = mean(17, 26);
  const Vec3f eyeMean = mean(36, 47);
  const Vec3f lipMean = mean(55, 59);
  Vec3f up = browMean - lipMean;
  IRA_CHECK(up.norm() > 0.0f, "landmarks68: brows and lower lip coincide");
  up.normalize();
  const float browToEye = std::max((browMean - eyeMean).dot(up), 0.1f * (browMean - lipMean).norm());
  for (int i = 17; i <= 26; ++i) seeds[kRegionForehead].push_back({lm(i) + browToEye * up});
  seeds[kRegionForehead].push_back({mid(21, 22) + 2.0f * browToEye * up});

  range(seeds[kRegionNose], 27, 35);
  range(seeds[kRegionMouth], 48, 67);

  range(seeds[kRegionChin], 6, 10);
  seeds[kRegionChin].push_back({mid(57, 8)});
  seeds[kRegionChin].push_back({mid(58, 7)});
  seeds[kRegionChin].push_back({mid(56, 9)});

  // Cheeks: between eye, nose, mouth corner and jaw line.
  for (const Vec3f& p : {mid(41, 2), mid(40, 3), mid(31, 3), mid(48, 4)}) seeds[kRegionCheekR].push_back({p});
  for (const Vec3f& p : {mid(47, 14), mid(46, 13), mid(35, 13), mid(54, 12)}) seeds[kRegionCheekL].push_back({p});

  range(seeds[kRegionJawR], 0, 5);
  range(seeds[kRegionJawL], 11, 16);
  return seeds;
}

// Multi-source Dijkstra from (vertex, initial distance) pairs over the face-part graph.
// dist must be pre-filled with kInf; `graph` is a CSR over local indices.
void dijkstra(const std::vector<std::uint32_t>& start, const std::vector<std::uint32_t>& target,
              const std::vector<float>& length, const std::vector<std::pair<std::uint32_t, float>>& sources,
              std::vector<float>& dist) {
  using Item = std::pair<float, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (const auto& [v, d] : sources) {
    if (d < dist[v]) {
      dist[v] = d;
      queue.emplace(d, v);
    }
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    for (std::uint32_t k = start[v]; k < start[v + 1]; ++k) {
      const float nd = d + length[k];
      const std::uint32_t w = target[k];
      if (nd < dist[w]) {
        dist[w] = nd;
        queue.emplace(nd, w);
      }
    }
  }
}

}  // namespace

const std::array<const char*, kFaceRegionCount>& faceRegionNames() {
  static const std::array<const char*, kFaceRegionCount> names = {
      "forehead", "brow_L", "brow_R", "eye_L", "eye_R", "nose",
      "cheek_L",  "cheek_R", "mouth", "chin",  "jaw_L", "jaw_R"};
  return names;
}

int mirroredFaceRegion(int region) {
  IRA_CHECK(region >= 0 && region < kFaceRegionCount, "region index out of range");
  switch (region) {
    case kRegionBrowL: return kRegionBrowR;
    case kRegionBrowR: return kRegionBrowL;
    case kRegionEyeL: return kRegionEyeR;
    case kRegionEyeR: return kRegionEyeL;
    case kRegionCheekL: return kRegionCheekR;
    case kRegionCheekR: return kRegionCheekL;
    case kRegionJawL: return kRegionJawR;
    case kRegionJawR: return kRegionJawL;
    default: return region;
  }
}

std::size_t FaceRegions::dominantCount(int region) const {
  return static_cast<std::size_t>(std::count(dominant.begin(), dominant.end(), region));
}

FaceRegions computeFaceRegions(const mesh::Mesh& neutral, std::span<const std::uint32_t> landmarks68,
                               const GeometryPart& facePart, const RegionParams& params) {
  IRA_CHECK(neutral.validate().ok(), "computeFaceRegions: neutral mesh is invalid");
  IRA_CHECK(landmarks68.size() == 68, "computeFaceRegions: expected 68 landmarks");
  const std::size_t vertexCount = neutral.vertexCount();
  for (std::uint32_t l : landmarks68) IRA_CHECK(l < vertexCount, "computeFaceRegions: landmark index out of range");
  IRA_CHECK(facePart.vertexBegin < facePart.vertexEnd && facePart.vertexEnd <= vertexCount,
            "computeFaceRegions: face part must be a non-empty vertex range within the mesh");
  IRA_CHECK(params.softness > 0.0f, "computeFaceRegions: softness must be > 0");
  IRA_CHECK(params.smoothingIterations >= 0, "computeFaceRegions: smoothingIterations must be >= 0");
  IRA_CHECK(params.smoothingStep >= 0.0f && params.smoothingStep <= 1.0f,
            "computeFaceRegions: smoothingStep must be in [0, 1]");

  const std::uint32_t base = facePart.vertexBegin;
  const std::uint32_t n = facePart.vertexCount();
  auto position = [&](std::uint32_t local) -> const Vec3f& { return neutral.positions[base + local]; };

  // Edge graph of the face part (local indices, CSR, lengths in cm).
  const mesh::Adjacency adjacency = mesh::computeAdjacency(neutral);
  std::vector<std::uint32_t> start(n + 1, 0);
  std::vector<std::uint32_t> target;
  std::vector<float> length;
  for (std::uint32_t v = 0; v < n; ++v) {
    for (std::uint32_t w : adjacency.neighboursOf(base + v)) {
      if (!facePart.containsVertex(w)) continue;
      target.push_back(w - base);
      length.push_back((neutral.positions[w] - position(v)).norm());
    }
    start[v + 1] = static_cast<std::uint32_t>(target.size());
  }

  // Seeds snapped onto the face part. A seed that is a vertex of the part is used as is; a
  // constructed point (a midpoint, a shifted brow) is projected along the face's forward axis
  // onto the front-most vertex near that line, so that points inside the head land on the skin.
  const std::array<SeedSet, kFaceRegionCount> seeds = regionSeeds(neutral, landmarks68);
  const Vec3f forward = faceForward(neutral, landmarks68);
  std::array<std::vector<std::pair<std::uint32_t, float>>, kFaceRegionCount> sources;
  std::vector<float> perpendicular(n);
  for (int r = 0; r < kFaceRegionCount; ++r) {
    for (const Seed& seed : seeds[static_cast<std::size_t>(r)]) {
      if (facePart.containsVertex(seed.vertex)) {
        sources[static_cast<std::size_t>(r)].emplace_back(seed.vertex - base, 0.0f);
        continue;
      }
      const Vec3f& p = seed.point;
      float bestPerp = kInf;
      for (std::uint32_t v = 0; v < n; ++v) {
        const Vec3f d = position(v) - p;
        perpendicular[v] = (d - d.dot(forward) * forward).norm();
        bestPerp = std::min(bestPerp, perpendicular[v]);
      }
      std::uint32_t best = 0;
      float bestAlong = -kInf;
      const float tolerance = bestPerp + kSnapTolerance;
      for (std::uint32_t v = 0; v < n; ++v) {
        if (perpendicular[v] > tolerance) continue;
        const float along = (position(v) - p).dot(forward);
        if (along > bestAlong) {
          bestAlong = along;
          best = v;
        }
      }
      sources[static_cast<std::size_t>(r)].emplace_back(best, bestPerp);
    }
  }

  // Distances per region: 12 arrays of n, one Dijkstra run each.
  std::vector<std::vector<float>> dist(kFaceRegionCount, std::vector<float>(n, kInf));
  parallelFor(0, kFaceRegionCount, [&](std::size_t r) { dijkstra(start, target, length, sources[r], dist[r]); });
  // Vertices some region's seeds do not reach (islands of the face part): compare like with like
  // by using the Euclidean distance to every region's seed points there.
  for (std::uint32_t v = 0; v < n; ++v) {
    bool unreached = false;
    for (int r = 0; r < kFaceRegionCount; ++r) unreached = unreached || !std::isfinite(dist[static_cast<std::size_t>(r)][v]);
    if (!unreached) continue;
    for (std::size_t r = 0; r < kFaceRegionCount; ++r) {
      float best = kInf;
      for (const Seed& seed : seeds[r]) best = std::min(best, (position(v) - seed.point).norm());
      dist[r][v] = best;
    }
  }

  // Softmin weights.
  Eigen::MatrixXf local(n, kFaceRegionCount);
  const float inverseSoftness = 1.0f / params.softness;
  for (std::uint32_t v = 0; v < n; ++v) {
    float dMin = kInf;
    for (int r = 0; r < kFaceRegionCount; ++r) dMin = std::min(dMin, dist[static_cast<std::size_t>(r)][v]);
    float sum = 0.0f;
    for (int r = 0; r < kFaceRegionCount; ++r) {
      const float w = std::exp(-(dist[static_cast<std::size_t>(r)][v] - dMin) * inverseSoftness);
      local(v, r) = w;
      sum += w;
    }
    local.row(v) /= sum;
  }

  // Laplacian smoothing (Jacobi), convex per vertex so rows keep summing to 1.
  Eigen::MatrixXf next(n, kFaceRegionCount);
  for (int it = 0; it < params.smoothingIterations; ++it) {
    for (std::uint32_t v = 0; v < n; ++v) {
      const std::uint32_t degree = start[v + 1] - start[v];
      if (degree == 0) {
        next.row(v) = local.row(v);
        continue;
      }
      Eigen::RowVectorXf mean = Eigen::RowVectorXf::Zero(kFaceRegionCount);
      for (std::uint32_t k = start[v]; k < start[v + 1]; ++k) mean += local.row(target[k]);
      mean /= static_cast<float>(degree);
      next.row(v) = (1.0f - params.smoothingStep) * local.row(v) + params.smoothingStep * mean;
    }
    local.swap(next);
  }

  FaceRegions out;
  out.weights = Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(vertexCount), kFaceRegionCount);
  out.dominant.assign(vertexCount, -1);
  for (std::uint32_t v = 0; v < n; ++v) {
    local.row(v) /= local.row(v).sum();  // remove float drift
    out.weights.row(base + v) = local.row(v);
    Eigen::Index best = 0;
    local.row(v).maxCoeff(&best);
    out.dominant[base + v] = static_cast<int>(best);
  }
  return out;
}

const std::array<Vec3f, kFaceRegionCount>& faceRegionPalette() {
  static const std::array<Vec3f, kFaceRegionCount> palette = {
      Vec3f(0.90f, 0.80f, 0.20f),  // forehead: yellow
      Vec3f(0.55f, 0.25f, 0.10f),  // brow_L: brown
      Vec3f(0.85f, 0.45f, 0.15f),  // brow_R: orange
      Vec3f(0.10f, 0.35f, 0.90f),  // eye_L: blue
      Vec3f(0.35f, 0.75f, 1.00f),  // eye_R: sky
      Vec3f(0.90f, 0.15f, 0.15f),  // nose: red
      Vec3f(0.15f, 0.65f, 0.20f),  // cheek_L: green
      Vec3f(0.60f, 0.90f, 0.40f),  // cheek_R: light green
      Vec3f(0.85f, 0.20f, 0.70f),  // mouth: magenta
      Vec3f(0.50f, 0.30f, 0.80f),  // chin: purple
      Vec3f(0.10f, 0.55f, 0.55f),  // jaw_L: teal
      Vec3f(0.55f, 0.95f, 0.90f),  // jaw_R: aqua
  };
  return palette;
}

std::vector<Vec3f> regionColors(const FaceRegions& regions) {
  IRA_CHECK(regions.weights.cols() == kFaceRegionCount, "regionColors: weights must have 12 columns");
  const auto& palette = faceRegionPalette();
  std::vector<Vec3f> colors(static_cast<std::size_t>(regions.weights.rows()), Vec3f::Constant(0.5f));
  for (Eigen::Index v = 0; v < regions.weights.rows(); ++v) {
    const float sum = regions.weights.row(v).sum();
    if (!(sum > 0.0f)) continue;
    Vec3f c = Vec3f::Zero();
    for (int r = 0; r < kFaceRegionCount; ++r) c += regions.weights(v, r) * palette[static_cast<std::size_t>(r)];
    colors[static_cast<std::size_t>(v)] = c / sum;
  }
  return colors;
}

}  // namespace ira::face
