#pragma once
// A small CPU rasteriser for previews in `ira demo` and docs (before and besides the Vulkan
// renderer): orthographic view, z-buffer, Lambert shading from a key and a fill light, optional
// albedo texture looked up through the mesh's UVs. Output is linear RGB.

#include <optional>

#include "ira/image/image.h"
#include "ira/mesh/mesh.h"

namespace ira::cli {

struct PreviewOptions {
  int width = 512;
  int height = 512;
  float yawDegrees = 0.0f;   // rotation about +y before viewing down -z (0 = front, 90 = left side)
  const image::Image* albedo = nullptr;  // linear RGB(A) texture, sampled bilinearly; v up
  const std::vector<Vec3f>* vertexColors = nullptr;  // #V linear RGB, used when there is no albedo
  Vec3f baseColor{0.75f, 0.62f, 0.55f};  // used without a texture
  float background = 0.08f;
};

// Renders the mesh to fit the frame. `vertexNormals` has one unit normal per position (#V).
image::Image renderPreview(const mesh::Mesh& mesh, const std::vector<Vec3f>& vertexNormals,
                           const PreviewOptions& options);

}  // namespace ira::cli
