#pragma once
// glTF 2.0 static meshes in and out (through tinygltf). Rigs (skins, morph targets, animation)
// are written by libs/rig on top of this.
//
// Conventions: glTF's UV origin is top-left, so TEXCOORD_0 = (u, 1 - v) of the Mesh's OBJ UVs
// on write and v is flipped back on read. Positions keep their units (centimetres in Ira; glTF
// nominally uses metres — no scaling is applied, the generator is "Ira").

#include <cstdint>
#include <filesystem>
#include <string>

#include "ira/core/error.h"
#include "ira/mesh/mesh.h"

namespace ira::mesh {

struct GltfWriteOptions {
  // For ".gltf": true = buffer embedded as a base64 data URI; false = "<stem>.bin" beside it.
  // Ignored for ".glb" (buffer in the binary chunk).
  bool embedBuffers = false;
  bool writeTangents = false;  // TANGENT from cornerTangents() (needs UVs; else not written)
  bool writeVertexIds = true;  // "_IRA_VERTEX": each glTF vertex's source position index as a
                               // float, so readGltf() can weld exactly even where the source has
                               // coincident but distinct positions. Meshes with more than 2^24
                               // positions skip it.
  bool prettyPrint = true;     // indented JSON for ".gltf"
  std::string meshName = "mesh";
};

// Writes mesh as one glTF mesh on one node: POSITION (with min/max), NORMAL (the mesh's, or
// assignVertexNormals() when it has none), TEXCOORD_0 when it has UVs, TANGENT when asked; all
// primitives share one vertex set split along UV seams and hard edges (toIndexedTriangles) and
// each material group becomes one triangle primitive (faces without material: one primitive
// without material), with a glTF material named after the Mesh material. Indices are uint32.
// Format by extension: ".gltf" (JSON + external or embedded buffer) or ".glb". The file (and the
// .bin) are written atomically. Errors: unsupported extension, empty mesh or invalid mesh
// (validate()), I/O failure — each naming the file.
Status writeGltf(const std::filesystem::path& path, const Mesh& mesh, const GltfWriteOptions& options = {});

// Reads every triangle primitive (modes TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN) of every mesh
// instanced by the nodes of the default scene (all root nodes when there is no scene), with node
// transforms applied (normals by the inverse transpose), merged into one Mesh of triangles.
// Positions are welded where they are bitwise equal after the transform and, when "_IRA_VERTEX"
// is present, carry the same id, so glTF's seam-split vertices become one position again (an
// OBJ -> glTF -> OBJ trip keeps the vertex count). UVs (v flipped back) and normals are
// deduplicated by value and stored per corner; Mesh material i is glTF material i, named by its
// name (or "material<i>" when unnamed). Points and lines are skipped.
// Errors (naming the file and the mesh / accessor): unreadable or malformed file, sparse
// accessors, unsupported component types, indices out of range, no triangles at all.
Expected<Mesh> readGltf(const std::filesystem::path& path);

}  // namespace ira::mesh
