// The export's own error floor on real topology: ICT-FaceKit expressions scanned synthetically in
// the neutral scan's layout (the SAME distortion for neutral and expression, i.e. a perfect
// correspondence), exported onto the neutral artist mesh and compared with the true posed ICT
// vertices of the "Face" part.
#include "ira/correspond/blendshape_export.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "ira/face/blendshape_rig.h"
#include "ira/face/ict_facekit.h"
#include "ira/face/synthetic_scan.h"
#include "ira/mesh/uv_raster.h"
#include "test_data.h"

namespace ira::correspond {
namespace {

constexpr int kScanSize = 2048;

const face::FaceModel& ictKit() {
  static const face::FaceModel model = [] {
    auto loaded = face::loadIctFaceKit(test::dataPath("ict-facekit"));
    if (!loaded) throw std::runtime_error(loaded.error().message());
    return std::move(*loaded);
  }();
  return model;
}

// Errors in cm, reported in mm.
struct Stats {
  std::vector<double> errors;
  void add(double e) { errors.push_back(e); }
  double mean() const {
    double s = 0.0;
    for (double e : errors) s += e;
    return errors.empty() ? 0.0 : s / static_cast<double>(errors.size());
  }
  double percentile(double q) const {
    if (errors.empty()) return 0.0;
    std::vector<double> sorted = errors;
    std::sort(sorted.begin(), sorted.end());
    return sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1))];
  }
  double max() const { return errors.empty() ? 0.0 : *std::max_element(errors.begin(), errors.end()); }
};

face::SyntheticScan scanOf(const face::FaceModel& m, const face::GeometryPart& part,
                           const std::vector<Vec3f>& posed) {
  face::SyntheticScanParams params;
  params.size = kScanSize;
  params.seed = 11;  // the same seed = the same distortion for every scan: one shared layout
  const image::Image albedo(4, 4, 3, 0.5f);
  return face::makeSyntheticScan(m.neutral, posed, albedo, nullptr, {}, part.faceBegin, part.faceEnd, params);
}

TEST(BlendshapeExportData, IctExpressionsWithoutCorrespondenceError) {
  const face::FaceModel& m = ictKit();
  const face::GeometryPart* part = m.part("Face");
  ASSERT_NE(part, nullptr);
  const face::BlendshapeRig rig(m);
  const auto t0 = std::chrono::steady_clock::now();

  std::vector<Vec3f> neutralPositions;
  rig.evaluate({}, neutralPositions);
  const face::SyntheticScan neutralScan = scanOf(m, *part, neutralPositions);

  // The artist mesh: the ICT neutral with its UVs moved into the neutral scan's (target) layout.
  mesh::Mesh artist = m.neutral;
  for (Vec2f& uv : artist.uvs) uv = neutralScan.distortion.apply(uv);
  ExportParams params;
  params.faceBegin = part->faceBegin;
  params.faceEnd = part->faceEnd;

  std::printf("[ info ] ICT \"Face\" (faces [%u, %u)), scans %d^2, same layout for all: error vs true "
              "posed vertices, mm\n", part->faceBegin, part->faceEnd, kScanSize);
  std::printf("[ info ]   %-14s %6s | %-28s | %-28s\n", "expression", "#v", "raw lookup: mean / p99 / max",
              "artist + delta: mean / p99 / max");

  const std::vector<std::string> names = {"neutral", "jawOpen", "eyeBlink_L", "eyeBlink_R", "mouthSmile_L",
                                          "browInnerUp_L"};
  std::vector<ExportedShape> shapes;
  for (const std::string& name : names) {
    face::RigPose pose;
    if (name != "neutral") {
      const int k = m.expressionIndex(name);
      ASSERT_GE(k, 0) << name;
      pose.expressionWeights.assign(m.expressions.size(), 0.0f);
      pose.expressionWeights[static_cast<std::size_t>(k)] = 1.0f;
    }
    std::vector<Vec3f> posed;
    rig.evaluate(pose, posed);
    const face::SyntheticScan scan = name == "neutral" ? neutralScan : scanOf(m, *part, posed);
    auto shape = exportBlendshape(artist, neutralScan.position, scan.position, name, params);
    ASSERT_TRUE(shape.ok()) << shape.error().message();

    std::vector<Vec3f> onArtist = artist.positions;
    for (std::size_t i = 0; i < shape->delta.size(); ++i) {
      onArtist[shape->delta.vertices[i]] += shape->delta.offsets[i];
    }
    Stats raw, viaDelta;
    std::size_t lookedUp = 0;
    for (std::size_t v = 0; v < artist.vertexCount(); ++v) {
      if (!shape->lookedUp[v]) {
        EXPECT_EQ(shape->positions[v], artist.positions[v]);
        continue;
      }
      ++lookedUp;
      raw.add((shape->positions[v] - posed[v]).norm());
      viaDelta.add((onArtist[v] - posed[v]).norm());
    }
    std::printf("[ info ]   %-14s %6zu | %8.4f / %7.4f / %7.4f  | %8.4f / %7.4f / %7.4f\n", name.c_str(), lookedUp,
                10 * raw.mean(), 10 * raw.percentile(0.99), 10 * raw.max(), 10 * viaDelta.mean(),
                10 * viaDelta.percentile(0.99), 10 * viaDelta.max());
    EXPECT_GE(lookedUp, part->vertexCount() * 9 / 10) << name;
    // The goal: mean under 0.1 mm on the face region.
    EXPECT_LT(10 * raw.mean(), 0.1) << name;
    EXPECT_LT(10 * viaDelta.mean(), 0.1) << name;
    EXPECT_LT(10 * viaDelta.percentile(0.99), 0.05) << name;  // measured <= 0.017 mm at 2048^2
    if (name != "neutral") shapes.push_back(std::move(*shape));
  }
  std::printf("[ info ]   %.1f s for 6 scans and exports\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());

  const auto dir = test::outputDir("correspond") / "blendshape_export";
  const Status st = writeBlendshapes(dir, artist, shapes);
  ASSERT_TRUE(st.ok()) << st.error().message();
  EXPECT_TRUE(std::filesystem::exists(dir / "jawOpen.obj"));
  EXPECT_GT(std::filesystem::file_size(dir / "blendshapes.glb"), 1000u);
}

TEST(BlendshapeExportData, IctPositionMapWarpedIntoTheArtistLayout) {
  // The jawOpen scan's position map (in the scan layout) warped into the ICT artist layout equals
  // the map rasterised directly in that layout, except where the mouth slit's two lips share texels.
  const face::FaceModel& m = ictKit();
  const face::GeometryPart* part = m.part("Face");
  ASSERT_NE(part, nullptr);
  const face::BlendshapeRig rig(m);
  face::RigPose pose;
  pose.expressionWeights.assign(m.expressions.size(), 0.0f);
  pose.expressionWeights[static_cast<std::size_t>(m.expressionIndex("jawOpen"))] = 1.0f;
  std::vector<Vec3f> posed;
  rig.evaluate(pose, posed);
  const face::SyntheticScan scan = scanOf(m, *part, posed);
  mesh::Mesh targetUvs = m.neutral;
  for (Vec2f& uv : targetUvs.uvs) uv = scan.distortion.apply(uv);

  constexpr int kOut = 1024;
  const image::Image warped = warpMapToArtistLayout(scan.position, targetUvs, m.neutral, kOut,
                                                    part->faceBegin, part->faceEnd);
  mesh::UvRasterParams rp;
  rp.faceBegin = part->faceBegin;
  rp.faceEnd = part->faceEnd;
  const mesh::UvRaster r = mesh::rasterizeUvLayout(m.neutral, kOut, kOut, rp);
  Stats stats;
  for (int y = 0; y < kOut; ++y) {
    for (int x = 0; x < kOut; ++x) {
      if (!r.covered(x, y)) continue;
      const Vec3f truth = r.interpolateVertexAttribute(m.neutral, posed, x, y);
      const Vec3f got(warped.at(x, y, 0), warped.at(x, y, 1), warped.at(x, y, 2));
      stats.add((got - truth).norm());
    }
  }
  std::printf("[ info ] jawOpen position map warped into the ICT layout (%d^2, %zu texels): mean %.4f mm, "
              "median %.4f, p99 %.4f, max %.4f mm\n", kOut, stats.errors.size(), 10 * stats.mean(),
              10 * stats.percentile(0.5), 10 * stats.percentile(0.99), 10 * stats.max());
  EXPECT_GT(stats.errors.size(), 10000u);
  EXPECT_LT(10 * stats.mean(), 0.1);
  EXPECT_LT(10 * stats.percentile(0.5), 0.02);
}

}  // namespace
}  // namespace ira::correspond
