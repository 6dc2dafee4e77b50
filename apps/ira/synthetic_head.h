#pragma once
// The built-in subject `ira demo` uses when no shared data is found: a head-sized ellipsoid
// (centimetres, like ICT-FaceKit) with a nose, a UV seam at the back and a procedural skin albedo.
// The full synthetic subject with expressions and scans comes with ira::face.

#include "ira/image/image.h"
#include "ira/mesh/mesh.h"

namespace ira::cli {

// rings × segments quads (plus triangle caps); UVs wrap once around with a duplicated seam column.
mesh::Mesh makeSyntheticHead(int rings = 48, int segments = 64);

// Linear RGB albedo, size × size, in the head's UV layout.
image::Image makeSyntheticAlbedo(int size = 512);

}  // namespace ira::cli
