#pragma once
// The shared-data meshes the geometry data tests read (DESIGN.md section 6), loaded once per
// process. A missing or unreadable file records a test failure (data tests never skip) and
// yields an empty mesh, so every test that uses it fails too.

#include <gtest/gtest.h>

#include <string_view>

#include "ira/mesh/obj_io.h"
#include "test_data.h"

namespace ira::mesh::test {

inline Mesh loadDataMesh(std::string_view relative) {
  const Expected<Mesh> mesh = readObj(ira::test::dataPath(relative));
  if (!mesh.ok()) {
    ADD_FAILURE() << mesh.error().message();
    return Mesh{};
  }
  return *mesh;
}

// ICT-FaceKit neutral head: 26,719 positions, 25,836 quads + 548 triangles, 12 materials, cm.
inline const Mesh& ictNeutral() {
  static const Mesh mesh = loadDataMesh("ict-facekit/FaceXModel/generic_neutral_mesh.obj");
  return mesh;
}

// Lee Perry-Smith head scan: 8,844 positions, 17,684 triangles, with uvs and normals.
inline const Mesh& leePerrySmith() {
  static const Mesh mesh = loadDataMesh("lee-perry-smith-head/away3d/head.obj");
  return mesh;
}

// Index of material `name` in mesh.materials; records a failure when absent.
inline std::uint32_t materialIndex(const Mesh& mesh, std::string_view name) {
  for (std::size_t i = 0; i < mesh.materials.size(); ++i) {
    if (mesh.materials[i] == name) return static_cast<std::uint32_t>(i);
  }
  ADD_FAILURE() << "no material " << name;
  return kNoIndex;
}

}  // namespace ira::mesh::test
