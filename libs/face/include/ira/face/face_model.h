#pragma once
// The ICT-FaceKit face model in memory: a neutral head, sparse expression and identity deltas,
// the named geometry parts of the topology, the 68 Multi-PIE landmarks and the rigid vertices.
// Load one with loadIctFaceKit (ict_facekit.h); evaluate it with BlendshapeRig (blendshape_rig.h).
//
// Units: centimetres. Axes as ICT-FaceKit: +y up, the face looks along +z, the subject's left is
// +x (the left eyeball is centred near x = +3.3 cm).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ira/core/math.h"
#include "ira/mesh/mesh.h"

namespace ira::face {

// A blendshape as the few vertices it moves: shape = neutral + offsets at `vertices`.
// vertices is sorted ascending with no repeats; offsets[i] (cm) belongs to vertices[i].
struct SparseDelta {
  std::vector<std::uint32_t> vertices;
  std::vector<Vec3f> offsets;

  std::size_t size() const { return vertices.size(); }
  bool empty() const { return vertices.empty(); }
};

// Builds the delta shape - neutral, keeping the vertices whose offset has some coordinate with
// |d| > threshold (cm). Contract: shape.size() == neutral.size(), threshold >= 0.
// Dropped offsets are at most `threshold` per coordinate, so shapes are reproduced to that.
SparseDelta makeSparseDelta(const std::vector<Vec3f>& neutral, const std::vector<Vec3f>& shape,
                            float threshold = 1e-6f);

// A contiguous range of the topology: vertices [vertexBegin, vertexEnd), faces [faceBegin,
// faceEnd) (half-open; the README's inclusive [a:b] is [a, b+1) here).
struct GeometryPart {
  std::string name;
  std::uint32_t vertexBegin = 0;
  std::uint32_t vertexEnd = 0;
  std::uint32_t faceBegin = 0;
  std::uint32_t faceEnd = 0;

  std::uint32_t vertexCount() const { return vertexEnd - vertexBegin; }
  std::uint32_t faceCount() const { return faceEnd - faceBegin; }
  bool containsVertex(std::uint32_t v) const { return v >= vertexBegin && v < vertexEnd; }
};

// Part names used by the rig and the loader (ICT-FaceKit README, "Geometry name" columns).
inline constexpr std::string_view kPartEyeballLeft = "Eyeball left";
inline constexpr std::string_view kPartEyeballRight = "Eyeball right";
inline constexpr std::string_view kPartScleraLeft = "Sclera left";
inline constexpr std::string_view kPartScleraRight = "Sclera right";

struct FaceModel {
  // The generic neutral head (#V = 26,719 for ICT-FaceKit), with its faces, UVs and materials.
  mesh::Mesh neutral;

  // Expression blendshapes: names (ICT spelling, e.g. "browInnerUp_L", "jawOpen",
  // "PupilDilate_L") and deltas, same size and order.
  std::vector<std::string> expressionNames;
  std::vector<SparseDelta> expressions;

  // Identity PCA modes ("identity000".."identity009"), deltas against the neutral.
  std::vector<std::string> identityNames;
  std::vector<SparseDelta> identities;

  // The 17 geometry parts of the README table ("Face" ... "Eyelashes right"), then the sub-parts
  // "Narrow face area", "Sclera left", "Iris left", "Sclera right", "Iris right".
  std::vector<GeometryPart> parts;

  // Multi-PIE 68-point landmarks as neutral vertex indices (README order, 0-based).
  std::vector<std::uint32_t> landmarks68;

  // Vertices that move rigidly with the skull (vertex_indices.json "idx_to_rigid_verts"), and the
  // positions within landmarks68 of the landmarks that are rigid ("idx_to_rigid_landmark_idx").
  // Empty when the kit has no vertex_indices.json.
  std::vector<std::uint32_t> rigidVertices;
  std::vector<std::uint32_t> rigidLandmarkIndices;

  std::size_t vertexCount() const { return neutral.vertexCount(); }

  // Index into expressionNames / expressions, or -1 when there is no such expression.
  int expressionIndex(std::string_view name) const;
  // Index into identityNames / identities, or -1.
  int identityIndex(std::string_view name) const;
  // The part with this exact name, or nullptr.
  const GeometryPart* part(std::string_view name) const;
};

// The ICT-FaceKit part table (README "Face Model Topology", "Face Area Details" sub-part
// "Narrow face area" and "Eyeball Details"), half-open ranges, in the order described above.
std::vector<GeometryPart> ictGeometryParts();

// The README's Multi-PIE 68 landmark vertex indices.
std::vector<std::uint32_t> ictLandmarks68();

}  // namespace ira::face
