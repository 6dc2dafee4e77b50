#pragma once
// Blendshape export from corresponded scans: once every expression scan has been warped into the
// neutral (target) scan's UV layout, the blendshapes of an artist mesh are read off the warped
// point clouds by looking up each vertex's position at its UV; maps are moved on into the artist
// UV layout by one more affine-triangle 2D warp.
//
//   "we remesh the neutral scan, creating an artist mesh with artist UVs. Then we load the artist
//    mesh into Vuvuzela and export the blendshapes for all the scans by looking up vertex
//    positions in the warped point clouds. All the texture maps are also warped into the artist
//    UV space, which is simply an additional affine triangles 2D warp."
//
// Conventions: UVs in [0,1]^2 with v up (OBJ); a UV (u, v) is the image position
// (u * W, (1 - v) * H) in ira::image sampling coordinates (pixel centres at integer + 0.5), so
// texel (x, y) shows uv = ((x + 0.5) / W, 1 - (y + 0.5) / H) as mesh/uv_raster.h. Positions and
// position maps in centimetres.
//
// Accuracy: the lookup is exact where a vertex sits at a texel centre or inside a linear patch of
// the map, and off by up to h/4 * |jump of the UV->position gradient| at a vertex (a kink of the
// piecewise-linear map, h = 1 texel). `delta` subtracts the neutral's lookup so that this bias
// largely cancels. Measured (tests/correspond/blendshape_export_data_test.cpp: ICT-FaceKit "Face",
// 2048^2 synthetic scans sharing one layout, i.e. without correspondence error; jawOpen,
// eyeBlink_L/R, mouthSmile_L, browInnerUp_L at weight 1): raw lookup mean 0.016 mm, p99 0.25 mm,
// max 1.25 mm; artist + delta mean <= 0.002 mm, p99 <= 0.017 mm, max 0.58 mm (jawOpen, lips).
//
// Based on: Vuvuzela (Ichikari, Alexander, Debevec), Digital Ira course notes lines 397-483.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "ira/core/error.h"
#include "ira/core/math.h"
#include "ira/face/face_model.h"
#include "ira/image/image.h"
#include "ira/image/sampling.h"
#include "ira/mesh/mesh.h"

namespace ira::correspond {

struct ExportParams {
  // Artist faces [faceBegin, faceEnd) (clamped to #F) whose vertices are looked up in the maps;
  // a vertex used by no face of the range keeps the artist neutral position and gets no delta.
  std::size_t faceBegin = 0;
  std::size_t faceEnd = static_cast<std::size_t>(-1);
  // How the maps are sampled (border clamped). kBilinear reproduces the piecewise-linear maps of
  // a scan exactly inside each triangle.
  image::Interpolation interpolation = image::Interpolation::kBilinear;
};

struct ExportedShape {
  std::string name;
  // #V, cm. A looked-up vertex takes the shape map's value at its UV; a vertex with several UV
  // corners among the faces in range (a UV seam) takes the AVERAGE of the values at its distinct
  // UVs (each distinct UV index used by its corners in the range counted once). Other vertices:
  // artistMesh.positions, unchanged.
  std::vector<Vec3f> positions;
  // #V: 1 where the vertex was looked up, else 0.
  std::vector<std::uint8_t> lookedUp;
  // delta = shape lookup - neutral lookup (same UVs, same averaging), for the looked-up vertices
  // whose offset exceeds 1e-6 cm in some coordinate (face::makeSparseDelta). Because both lookups
  // share the same sampling error, that bias cancels to first order: artistMesh.positions + delta
  // is the blendshape on the artist neutral, and is what writeBlendshapes puts in the glTF.
  face::SparseDelta delta;
};

// Looks up one blendshape (see ExportedShape for what each field holds).
// artistMesh: the neutral artist mesh whose UVs are in the TARGET (neutral scan) layout.
// neutralPositionMap / shapePositionMap: W x H x (>= 3) position maps in cm (channels 0..2 =
// x, y, z), the neutral scan and a corresponded expression scan, both in the target layout (the
// expression already warped into it). The maps must hold valid positions (a gutter, as synthetic
// and corresponded scans have) wherever a looked-up UV's interpolation footprint falls.
// Errors (kInvalidInput): a looked-up value is not finite (names the vertex and the map).
// Contract (checked): artistMesh passes validate() and has UVs on every corner of the faces in
// range; both maps non-empty, of the same size, with >= 3 channels; faceBegin <= faceEnd.
// Time: O(#corners in range) samples, parallel over vertices.
Expected<ExportedShape> exportBlendshape(const mesh::Mesh& artistMesh,
                                         const image::Image& neutralPositionMap,
                                         const image::Image& shapePositionMap,
                                         const std::string& name, const ExportParams& params = {});

// Writes into `dir` (created when missing):
//   <name>.obj      per shape: artistMesh's topology, UVs and normals with the artist positions
//                   plus shape.delta (the lookup's bias cancels);
//   blendshapes.glb one glTF 2.0 mesh (artistMesh's positions as the base) with one morph target
//                   per shape, named by mesh.extras.targetNames, whose POSITION deltas are
//                   shape.delta; its animation "performance" shows the neutral at t = 0 s and
//                   shape k alone (weight 1) at t = k s (1 frame per second), so a viewer can step
//                   through the set. A shape with an empty delta has no target there
//                   (face::writeMorphAnimationGltf skips all-zero targets).
// Every file is written atomically (core/atomic_file.h). OBJ and glTF hold the same shapes.
// Errors: kInvalidInput naming the shape when a name is empty, repeated, not usable as a file
// name ('/', '\\', control bytes, "." or ".."), or "blendshapes"; when shape.positions.size() != #V
// or a delta vertex >= #V; kIo when the folder or a file cannot be written (names the file).
Status writeBlendshapes(const std::filesystem::path& dir, const mesh::Mesh& artistMesh,
                        const std::vector<ExportedShape>& shapes);

// Moves a map from the target (neutral scan) layout into the artist UV layout by the affine-
// triangle warp: faces [faceBegin, faceEnd) (clamped to #F; default all) of the artist layout
// (artistMeshWithArtistUvs) are rasterised at size x size (mesh::rasterizeUvLayout, padding 2,
// later faces win where UV triangles overlap: pass the scanned faces' range when other parts of
// the artist mesh share their UV space, as ICT-FaceKit's do); every covered
// or gutter texel takes the same barycentric point of the same triangle in the target layout
// (artistMeshWithTargetUvs' UVs) and samples targetLayoutMap there (bilinear, border clamped).
// Texels outside the artist layout and its gutter are 0.
// Returns size x size x targetLayoutMap.channels() with the map's channel names. Exact for a map
// that is linear in target UV wherever the bilinear footprint stays inside the image.
// Contract (checked): both meshes have the same faces and corners (faceStart and cornerPosition
// equal) and UVs on every corner; targetLayoutMap non-empty; size in [1, 16384].
image::Image warpMapToArtistLayout(const image::Image& targetLayoutMap,
                                   const mesh::Mesh& artistMeshWithTargetUvs,
                                   const mesh::Mesh& artistMeshWithArtistUvs, int size,
                                   std::size_t faceBegin = 0,
                                   std::size_t faceEnd = static_cast<std::size_t>(-1));

}  // namespace ira::correspond
