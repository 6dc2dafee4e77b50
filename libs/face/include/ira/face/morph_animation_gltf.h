#pragma once
// A blendshape performance as a glTF 2.0 morph-target animation, for three.js, Blender and
// other viewers: one mesh whose morph targets are the blendshape deltas, one node, and one
// animation that keys the node's morph "weights" (and optionally its rotation / translation).
//
// Based on: the glTF 2.0 specification (Khronos), sections 3.7.2.2 "Morph Targets" and 3.11
// "Animations"; mesh.extras.targetNames is the de-facto convention for target names read by
// three.js (GLTFLoader) and Blender's importer. The blendshape model itself follows the
// Digital Ira course notes' rig (blendshape_rig.h).
//
// Conventions: positions and deltas keep Ira's centimetres (no scaling, as mesh/gltf_io.h);
// TEXCOORD_0 = (u, 1 - v) of the Mesh's OBJ UVs. Vertices are split along UV seams and hard
// edges (mesh::toIndexedTriangles); every split copy carries its source vertex's deltas.

#include <filesystem>
#include <string>
#include <vector>

#include "ira/core/error.h"
#include "ira/core/math.h"
#include "ira/face/face_model.h"
#include "ira/mesh/mesh.h"

namespace ira::face {

struct MorphAnimation {
  const mesh::Mesh* base = nullptr;             // the neutral (#V positions, cm); not owned
  std::vector<std::string> targetNames;         // #targets
  std::vector<std::vector<Vec3f>> targetDeltas; // #targets, each #V dense offsets (cm)
  Eigen::MatrixXf weights;                      // #frames x #targets, frame k at time k / fps
  double fps = 30.0;                            // frames per second (> 0)
  // Optional, empty or #frames: the head's rigid motion per frame, exported as the node's
  // rotation (unit quaternion of the linear part's rotation; scale and shear are dropped) and
  // translation (cm) channels.
  std::vector<Affine3f> nodeTransforms;

  // Appends a target from a sparse delta (vertices not listed get zero offsets).
  // Contract: base set, every delta.vertices[i] < base->vertexCount().
  void addTarget(std::string name, const SparseDelta& delta);
};

struct MorphGltfOptions {
  bool dropUnusedTargets = true;  // also leave out targets whose weight is 0 in every frame
  std::string meshName = "face";
  bool prettyPrint = true;        // indented JSON for ".gltf"
};

// Writes the animation to path (".glb", or ".gltf" with the buffer embedded as a base64 data
// URI), atomically (core/atomic_file.h): on any error no file is created or replaced.
// Content: one mesh with one triangle primitive (POSITION with min/max, NORMAL from the base or
// computed, TEXCOORD_0 when it has UVs, uint32 indices) and one morph target per kept target
// (POSITION deltas with min/max); targets whose deltas are all zero are skipped, and so are
// unused ones when options ask. mesh.weights = 0 for each kept target and
// mesh.extras.targetNames lists their names. One node (the mesh) in one scene, and
// one animation "performance": sampler LINEAR, input = times k / fps (s, with min/max),
// output = #frames x #kept weights for path "weights" (omitted when no target is kept), and
// LINEAR "rotation" (x, y, z, w; hemisphere-continuous) and "translation" channels when
// nodeTransforms is given.
// Errors (invalidInput / unsupported / io, naming the file and the field): extension other than
// .gltf / .glb; base missing, invalid or without faces; #targetNames != #targetDeltas; a delta
// whose size != #V; weights.cols() != #targets; no frames; non-finite weights; fps <= 0;
// nodeTransforms neither empty nor #frames; I/O failure.
Status writeMorphAnimationGltf(const std::filesystem::path& path, const MorphAnimation& animation,
                               const MorphGltfOptions& options = {});

}  // namespace ira::face
