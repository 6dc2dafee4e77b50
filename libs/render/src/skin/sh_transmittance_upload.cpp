#include "sh_transmittance_upload.h"

#include <cstddef>
#include <string>

#include "ira/core/check.h"
#include "ira/mesh/triangulate.h"
#include "ira/render/vk/transfer.h"

namespace ira::render::detail {

std::vector<std::array<float, 4>> shTransmittancePerRenderVertex(
    const mesh::Mesh& mesh, std::span<const std::array<float, 4>> perSourceVertex, float strength) {
  IRA_CHECK(perSourceVertex.size() == mesh.vertexCount(),
            "shTransmittancePerRenderVertex: one SH4 per mesh vertex expected");
  const mesh::IndexedTriangles tris = mesh::toIndexedTriangles(mesh);
  std::vector<std::array<float, 4>> out(tris.vertexCount());
  for (std::size_t w = 0; w < out.size(); ++w) {
    const std::array<float, 4>& c = perSourceVertex[tris.sourceVertex[w]];
    for (int i = 0; i < 4; ++i) out[w][std::size_t(i)] = c[std::size_t(i)] * strength;
  }
  return out;
}

Expected<Buffer> uploadShTransmittance(VulkanContext& ctx, const mesh::Mesh& mesh,
                                       std::span<const std::array<float, 4>> perSourceVertex,
                                       float strength) {
  if (perSourceVertex.size() != mesh.vertexCount()) {
    return Error::invalidInput("Material::shTransmittance has " +
                               std::to_string(perSourceVertex.size()) +
                               " entries, the mesh has " + std::to_string(mesh.vertexCount()) +
                               " vertices");
  }
  const auto table = shTransmittancePerRenderVertex(mesh, perSourceVertex, strength);
  IRA_TRY_ASSIGN(Buffer buffer,
                 createBuffer(ctx, table.size() * sizeof(table[0]),
                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              MemoryUsage::kGpuOnly));
  Status status = uploadBuffer(ctx, buffer, std::as_bytes(std::span(table)));
  if (!status) {
    destroyBuffer(ctx, buffer);
    return status.error();
  }
  return buffer;
}

}  // namespace ira::render::detail
