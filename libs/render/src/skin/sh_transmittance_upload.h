#pragma once
// GPU upload of a mesh's baked SH4 transmittance (internal; the forward pass's binding 20,
// shaders/shared/skin_data.h kBindingShTransmittance). docs/skin.md "Ambient SSS from SH".

#include <array>
#include <span>
#include <vector>

#include "ira/core/error.h"
#include "ira/mesh/mesh.h"
#include "ira/render/vk/buffer.h"

namespace ira::render::detail {

// The per-RENDER-vertex table of `perSourceVertex` (#V of mesh, SH4 per source vertex, e.g.
// bake::vertexShTransmittance or `ira bake sh4`): render vertex w of mesh::toIndexedTriangles
// (the GpuMesh vertex order) gets the coefficients of its source vertex, times `strength`.
// Contract: perSourceVertex.size() == mesh.vertexCount().
std::vector<std::array<float, 4>> shTransmittancePerRenderVertex(
    const mesh::Mesh& mesh, std::span<const std::array<float, 4>> perSourceVertex, float strength);

// Uploads shTransmittancePerRenderVertex as a storage buffer (vec4 per render vertex).
// Errors: the table size does not match the mesh (Error::invalidInput), out of memory.
Expected<Buffer> uploadShTransmittance(VulkanContext& ctx, const mesh::Mesh& mesh,
                                       std::span<const std::array<float, 4>> perSourceVertex,
                                       float strength);

}  // namespace ira::render::detail
