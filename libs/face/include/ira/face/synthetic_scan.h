#pragma once
// Synthetic light-stage scans whose correspondence to the canonical (artist) UV layout is known
// exactly: the test input of scan correspondence (Vuvuzela-style landmarks + Delaunay pre-warp +
// optical flow) and of blendshape extraction from scans.
//
// A light stage stores each expression scan as UV-space images in a cylindrical unwrap that
// "differs slightly for each expression" (Vuvuzela, course notes lines 397-483). A synthetic scan
// reproduces that: the posed mesh is rasterised in its own scan layout, the canonical UV layout
// moved by a random bijective ScanDistortion (scan_distortion.h), and every texel records the
// canonical UV it shows (canonicalUv, the ground truth a correspondence method must recover).
//
// Conventions: UVs in [0,1]^2 with v up (OBJ); texel (x, y), row 0 at the top, shows the scan UV
// s = ((x + 0.5) / W, 1 - (y + 0.5) / H) (mesh/uv_raster.h); a scan UV s is the image position
// (s_u * W, (1 - s_v) * H) in ira::image sampling coordinates (pixel centres at integer + 0.5).
// Positions in centimetres.
//
// ON-DISK FORMAT (saveSyntheticScan; one folder per scan, DESIGN.md section 3):
//   albedo.exr        W x H x 3 float, linear RGB diffuse albedo ("R","G","B")
//   specular.exr      W x H x 1 float, specular intensity ("Y"); absent for distortRealScan
//   normal.exr        W x H x 3 float, unit world-space normal of the posed surface (x, y, z as
//                     "R","G","B"); zero outside the scanned region
//   position.exr      W x H x 3 float, posed position in cm ("R","G","B" = x, y, z): the point
//                     cloud as an image; absent for distortRealScan
//   canonical_uv.exr  W x H x 2 float ("u","v"): the canonical UV shown by each texel (ground
//                     truth; a real scan has no such file)
//   mask.png          W x H 8-bit grey, linear: 255 inside the scanned region (texels covered by
//                     a scanned triangle), 0 outside. The maps above also hold values in a gutter
//                     of 2 texels around the region (extrapolated from the nearest triangle) so
//                     that bilinear sampling at the region's border stays accurate.
//   landmarks.json    {"version": 1, "image_size": [W, H],
//                      "landmarks": [{"index": i, "pixel": [x, y], "true_pixel": [x, y]}, ...],
//                      "distortion": {"seed": s, "amplitude": a, "max_frequency": f,
//                                     "lipschitz_bound": L, "components": [{"axis": 0|1,
//                                     "amplitude": A, "along": m, "across": n, "phase": p}, ...]}}
//                     index: position in the landmark list (0..67 for Multi-PIE 68); pixel: noisy
//                     landmark in image coordinates (pixel centres at integer + 0.5, y down);
//                     true_pixel: its exact position. The distortion's formula is in
//                     scan_distortion.h (scan UV = canonical UV + d(canonical UV)).
//   albedo.png        8-bit sRGB preview of albedo
//   normal.png        8-bit preview of normal * 0.5 + 0.5 (linear, no sRGB curve)
//
// Accuracy of reading the maps back: every map is piecewise linear in scan UV (linear inside each
// scanned triangle). Sampled at a texel centre it is exact; bilinear sampling with the 2x2
// footprint inside one triangle is exact to float rounding; at a vertex (a kink) bilinear sampling
// is off by up to h/4 * |jump of the UV->position gradient| (h = 1 texel), and where two parts of
// the mesh that are far apart in 3D lie within a texel in UV (the lips once the jaw opens) by up
// to their 3D distance. Raw rasterisation measured on ICT "Face", 1024^2, jawOpen 0.6 +
// mouthSmile_L 0.5: mean 0.040 mm, median 0.010 mm, p90 0.055 mm, max 1.5 mm (at the mouth slit).
// With pinVertexPositions (default) the position map is then adjusted by image::pinBilinearSamples
// so that the bilinear lookup at every scanned corner's scan UV returns its vertex's posed
// position: exact wherever no two vertices share a 2x2 footprint; texels under a footprint move off
// the surface by at most ~4x the kink error they remove (they are no longer exact at texel
// centres). Blendshape export and the ground-truth checks read positions at vertices, which is why
// the default pins them.
//
// Based on: Vuvuzela (Ichikari, Alexander, Debevec), course notes lines 397-483; DESIGN.md 3.

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "ira/core/error.h"
#include "ira/core/math.h"
#include "ira/face/scan_distortion.h"
#include "ira/image/image.h"
#include "ira/mesh/mesh.h"

namespace ira::face {

struct SyntheticScanParams {
  int size = 1024;                   // scan images are size x size texels
  float distortionAmplitude = 0.02f; // UV units; see ScanDistortion::random
  int maxFrequency = 3;              // full cycles across the unit square; ScanDistortion::random
  float landmarkNoisePixels = 1.0f;  // sigma of the isotropic Gaussian landmark noise, pixels
  std::uint32_t seed = 1;            // distortion = ScanDistortion::random(seed, ...); noise too
  bool pinVertexPositions = true;    // make bilinear lookups of position at vertices exact (below)
};

struct ScanLandmark {
  int index = 0;                      // position in the landmark list (0..67 for Multi-PIE 68)
  Vec2f pixel = Vec2f::Zero();        // noisy position in this scan's image (pixel-centre convention)
  Vec2f truePixel = Vec2f::Zero();    // exact position of the landmark vertex in this scan's image
};

struct SyntheticScan {
  image::Image albedo;       // W x H x 3, linear RGB
  image::Image specular;     // W x H x 1 (0 x 0 from distortRealScan)
  image::Image normal;       // W x H x 3, unit world-space normal of the posed surface
  image::Image position;     // W x H x 3, posed position, cm (0 x 0 from distortRealScan)
  image::Image mask;         // W x H x 1: 1 inside the scanned region, else 0
  image::Image canonicalUv;  // W x H x 2: canonical UV shown by each texel (ground truth)
  std::vector<ScanLandmark> landmarks;
  ScanDistortion distortion;  // scan UV = distortion.apply(canonical UV)
};

// Makes a synthetic scan of faces [faceBegin, faceEnd) of `canonical` posed at `posedPositions`.
//
//  - distortion = ScanDistortion::random(params.seed, params.distortionAmplitude,
//    params.maxFrequency); the scan layout is the canonical mesh with every UV replaced by
//    distortion.apply(uv), rasterised at size x size (mesh::rasterizeUvLayout, padding 2).
//  - Per texel, with the covering triangle's corners and barycentrics in the SCAN layout:
//    position = interpolated posed positions; normal = interpolated posed vertex normals
//    (mesh::vertexNormals of the posed mesh) renormalised; canonicalUv = interpolated canonical
//    UVs of the same corners (exact at vertices, piecewise linear in between: it differs from
//    distortion.invert(s) by the linearisation error of the distortion over one triangle, about
//    |d''| T^2 / 8 for triangle size T: ~1e-3 UV for T = 1/24, ~4e-5 UV for ICT-sized triangles); albedo = canonicalAlbedo sampled
//    bilinearly (border clamped) at canonicalUv; specular likewise from canonicalSpecular's
//    channel 0, or 1 when it is null.
//  - Gutter texels (2 rings outside the region) get the same quantities extrapolated from their
//    nearest triangle; other texels are 0. mask = 1 exactly on covered texels.
//  - landmarks: for each entry i of `landmarks` (vertex indices; any list, usually the Multi-PIE
//    68) whose vertex is a corner of a scanned face, truePixel = image position of
//    distortion.apply(uv of its first such corner) and pixel = truePixel + N(0, sigma^2 I) with
//    sigma = params.landmarkNoisePixels (deterministic from params.seed). Landmarks whose vertex
//    is not in the scanned faces are left out.
//
// Contract (checked): canonical has UVs and passes validate(); posedPositions.size() == #V;
// canonicalAlbedo non-empty with 1 (grey), 3 or 4 (alpha ignored) channels; canonicalSpecular
// null or non-empty; landmark indices < #V; faceBegin <= faceEnd <= #F; params.size in
// [1, 16384]; landmarkNoisePixels >= 0; distortion parameters as ScanDistortion::random.
// Time: ~0.2 s for a 1024 scan of the ICT "Face" part on 2 cores.
SyntheticScan makeSyntheticScan(const mesh::Mesh& canonical, const std::vector<Vec3f>& posedPositions,
                                const image::Image& canonicalAlbedo, const image::Image* canonicalSpecular,
                                std::span<const std::uint32_t> landmarks, std::size_t faceBegin,
                                std::size_t faceEnd, const SyntheticScanParams& params);

// A real scan's maps resampled into a distorted layout (e.g. the Lee Perry-Smith head's 2048^2
// diffuse and normal maps, in their own UV layout): for every texel centre s of a size x size
// image, c = distortion.invert(s) and
//   albedo(s) = albedoSource(c), normal(s) = normalize(2 * normalSource(c) - 1)   (bilinear,
//   border clamped), canonicalUv(s) = c, mask = 1 everywhere.
// normalSource holds ENCODED normals in [0,1] (load 8-bit maps with ColorSpace::kLinear); the
// decoded normals stay in the source's frame (tangent or object space, as the map was made) and
// are not rotated by the distortion. position and specular are empty (0 x 0), landmarks none.
// Only size, distortionAmplitude, maxFrequency and seed of params are used.
// Contract: both sources non-empty; albedoSource with 1, 3 or 4 channels; normalSource with >= 3.
SyntheticScan distortRealScan(const image::Image& albedoSource, const image::Image& normalSource,
                              const SyntheticScanParams& params);

// Writes the scan folder described at the top of this header (creating `dir`); empty images are
// not written. Every file is written atomically. Errors name the file that failed.
Status saveSyntheticScan(const std::filesystem::path& dir, const SyntheticScan& scan);

}  // namespace ira::face
