#pragma once
// Bit-exact comparison of two meshes, for round-trip checks (OBJ, glTF, fuzzing, the demo).

#include <string>

#include "ira/mesh/mesh.h"

namespace ira::mesh {

// Empty when every array of a and b is identical (floats compared bit for bit, so -0 != +0 and
// a NaN equals the same NaN); otherwise names the first array that differs, e.g. "uvs differ
// (28911 vs 28490 entries)".
std::string meshDifference(const Mesh& a, const Mesh& b);

}  // namespace ira::mesh
