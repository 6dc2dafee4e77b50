#include "stress_upload.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <string>
#include <vector>

#include "ira/render/shading/stress_blend.h"
#include "ira/render/vk/barriers.h"
#include "ira/render/vk/transfer.h"
#include "ira/render/vk/vk_check.h"
#include "ira/render/vk/vulkan_context.h"

namespace ira::render::detail {
namespace {

VkFormat formatOf(StressMapKind kind) {
  switch (kind) {
    case StressMapKind::kNormal:
      return VK_FORMAT_R8G8B8A8_UNORM;
    case StressMapKind::kAlbedo:
      return VK_FORMAT_R8G8B8A8_SRGB;
    case StressMapKind::kDisplacement:
      return VK_FORMAT_R16G16_SFLOAT;
  }
  return VK_FORMAT_UNDEFINED;
}

// A 2D-array image (2D_ARRAY view over all mips and layers), SAMPLED | TRANSFER_SRC | DST.
Expected<GpuImage> createArrayImage(VulkanContext& ctx, std::uint32_t width, std::uint32_t height, VkFormat format,
                                    std::uint32_t layers, bool mips) {
  GpuImage image;
  image.format = format;
  image.extent = {width, height};
  image.mipLevels = mips ? static_cast<std::uint32_t>(std::bit_width(std::max(width, height))) : 1u;
  image.layers = layers;
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = image.mipLevels;
  info.arrayLayers = layers;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  IRA_VK_TRY(vkCreateImage(ctx.device(), &info, nullptr, &image.image));
  VkMemoryRequirements requirements;
  vkGetImageMemoryRequirements(ctx.device(), image.image, &requirements);
  auto allocation = ctx.allocator().allocate(requirements, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!allocation) {
    vkDestroyImage(ctx.device(), image.image, nullptr);
    return allocation.error();
  }
  image.memory = *allocation;
  const VkResult bind = vkBindImageMemory(ctx.device(), image.image, image.memory.memory, image.memory.offset);
  if (bind != VK_SUCCESS) {
    destroyImage(ctx, image);
    return vulkanFailure("vkBindImageMemory", bind);
  }
  VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  viewInfo.image = image.image;
  viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
  viewInfo.format = format;
  viewInfo.subresourceRange = {image.aspect, 0, image.mipLevels, 0, layers};
  const VkResult view = vkCreateImageView(ctx.device(), &viewInfo, nullptr, &image.view);
  if (view != VK_SUCCESS) {
    destroyImage(ctx, image);
    return vulkanFailure("vkCreateImageView", view);
  }
  return image;
}

void mipBarrier(VkCommandBuffer cmd, const GpuImage& image, std::uint32_t mip) {
  VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  barrier.srcStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
  barrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  barrier.dstStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
  barrier.dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
  barrier.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  barrier.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image.image;
  barrier.subresourceRange = {image.aspect, mip, 1, 0, image.layers};
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = 1;
  dependency.pImageMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cmd, &dependency);
}

// Uploads `pixels` (layers x width x height texels, tightly packed, layer-major) into mip 0 of
// every layer, builds the mips by blits and leaves the image in SHADER_READ_ONLY.
Status uploadLayers(VulkanContext& ctx, GpuImage& image, const std::vector<std::byte>& pixels) {
  IRA_TRY_ASSIGN(Buffer staging, createBuffer(ctx, pixels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::kUpload));
  std::memcpy(staging.mapped, pixels.data(), pixels.size());
  const VkDeviceSize layerBytes = pixels.size() / image.layers;
  ctx.submitAndWait([&](VkCommandBuffer cmd) {
    transitionImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    std::vector<VkBufferImageCopy> copies(image.layers);
    for (std::uint32_t l = 0; l < image.layers; ++l) {
      copies[l] = {};
      copies[l].bufferOffset = l * layerBytes;
      copies[l].imageSubresource = {image.aspect, 0, l, 1};
      copies[l].imageExtent = {image.extent.width, image.extent.height, 1};
    }
    vkCmdCopyBufferToImage(cmd, staging.buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           static_cast<std::uint32_t>(copies.size()), copies.data());
    std::int32_t w = static_cast<std::int32_t>(image.extent.width), h = static_cast<std::int32_t>(image.extent.height);
    for (std::uint32_t mip = 1; mip < image.mipLevels; ++mip) {
      mipBarrier(cmd, image, mip - 1);
      const std::int32_t nw = std::max(w / 2, 1), nh = std::max(h / 2, 1);
      VkImageBlit blit{};
      blit.srcSubresource = {image.aspect, mip - 1, 0, image.layers};
      blit.srcOffsets[1] = {w, h, 1};
      blit.dstSubresource = {image.aspect, mip, 0, image.layers};
      blit.dstOffsets[1] = {nw, nh, 1};
      vkCmdBlitImage(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image.image,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
      w = nw;
      h = nh;
    }
    if (image.mipLevels > 1) {
      mipBarrier(cmd, image, image.mipLevels - 1);  // the whole image is TRANSFER_SRC now
      image.layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    }
    transitionImage(cmd, image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  });
  destroyBuffer(ctx, staging);
  return {};
}

void appendTexels(const image::Image& map, StressMapKind kind, float scale, std::vector<std::byte>& out) {
  if (kind == StressMapKind::kDisplacement) {
    const std::size_t n = static_cast<std::size_t>(map.width()) * map.height();
    const std::size_t at = out.size();
    out.resize(at + 4 * n);
    for (int y = 0; y < map.height(); ++y) {
      for (int x = 0; x < map.width(); ++x) {
        const std::uint16_t half[2] = {floatToHalf(map.at(x, y, 0) * scale), 0};
        std::memcpy(out.data() + at + 4 * (static_cast<std::size_t>(y) * map.width() + x), half, 4);
      }
    }
    return;
  }
  const std::vector<std::byte> rgba = packRgba8(map, kind == StressMapKind::kAlbedo);
  out.insert(out.end(), rgba.begin(), rgba.end());
}

}  // namespace

Expected<GpuImage> uploadStressArray(VulkanContext& ctx, const std::array<const image::Image*, 3>& maps,
                                     StressMapKind kind, float scale) {
  for (std::size_t l = 0; l < maps.size(); ++l) {
    if (!maps[l] || maps[l]->empty()) return Error::invalidInput("stress map set " + std::to_string(l) + " is missing");
    if (maps[l]->width() != maps[0]->width() || maps[l]->height() != maps[0]->height()) {
      return Error::invalidInput("stress maps of one kind must share a size");
    }
  }
  std::vector<std::byte> pixels;
  for (const image::Image* map : maps) appendTexels(*map, kind, scale, pixels);
  IRA_TRY_ASSIGN(GpuImage image, createArrayImage(ctx, static_cast<std::uint32_t>(maps[0]->width()),
                                                  static_cast<std::uint32_t>(maps[0]->height()), formatOf(kind),
                                                  gpu::kStressLayers, true));
  Status status = uploadLayers(ctx, image, pixels);
  if (!status) {
    destroyImage(ctx, image);
    return status.error();
  }
  return image;
}

Expected<GpuImage> makeStressArrayFallback(VulkanContext& ctx, StressMapKind kind) {
  image::Image texel(1, 1, 3, 1.0f);
  if (kind == StressMapKind::kNormal) texel.at(0, 0, 0) = texel.at(0, 0, 1) = 0.5f;
  if (kind == StressMapKind::kDisplacement) texel = image::Image(1, 1, 1, 0.0f);
  std::vector<std::byte> pixels;
  appendTexels(texel, kind, 1.0f, pixels);
  IRA_TRY_ASSIGN(GpuImage image, createArrayImage(ctx, 1, 1, formatOf(kind), 1, false));
  Status status = uploadLayers(ctx, image, pixels);
  if (!status) {
    destroyImage(ctx, image);
    return status.error();
  }
  return image;
}

static_assert(sizeof(gpu::StressHeader) == gpu::kStressHeaderFloats * sizeof(float),
              "stress_data.h: kStressHeaderFloats must match StressHeader");

Expected<Buffer> createStressVertexBuffer(VulkanContext& ctx, std::uint32_t renderVertices,
                                          const gpu::StressHeader& header) {
  const std::size_t floats = gpu::kStressHeaderFloats + std::max<std::size_t>(renderVertices, 4);
  std::vector<float> contents(floats, 0.0f);
  std::memcpy(contents.data(), &header, sizeof(header));
  IRA_TRY_ASSIGN(Buffer buffer, createBuffer(ctx, floats * sizeof(float),
                                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                                 VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                             MemoryUsage::kGpuOnly));
  Status status = uploadBuffer(ctx, buffer, std::as_bytes(std::span(contents)));
  if (!status) {
    destroyBuffer(ctx, buffer);
    return status.error();
  }
  return buffer;
}

Status writeStressHeader(VulkanContext& ctx, Buffer& buffer, const gpu::StressHeader& header) {
  return uploadBuffer(ctx, buffer, std::as_bytes(std::span(&header, 1)));
}

Expected<GpuStressInstance> uploadStressMaterial(VulkanContext& ctx, const StressMaterial& material,
                                                 std::uint32_t renderVertices) {
  if (!(material.compressionRange > 0.0f) || !(material.stretchRange > 0.0f)) {
    return Error::invalidInput("stress ranges must be > 0").atField("stress");
  }
  if (!(material.deadZone >= 0.0f) || material.deadZone >= material.compressionRange ||
      material.deadZone >= material.stretchRange) {
    return Error::invalidInput("the stress dead zone must be in [0, range)").atField("stress");
  }
  GpuStressInstance out;
  if (!material.hasMaps()) return out;
  auto count = [](const std::array<const image::Image*, 3>& maps) {
    return static_cast<int>(maps[0] != nullptr) + static_cast<int>(maps[1] != nullptr) + static_cast<int>(maps[2] != nullptr);
  };
  if (count(material.albedo) % 3 != 0 || count(material.displacement) % 3 != 0) {
    return Error::invalidInput("stress albedo and displacement sets need all three maps or none").atField("stress");
  }
  auto fail = [&](const Error& error) -> Expected<GpuStressInstance> {
    destroyStressInstance(ctx, out);
    return error;
  };
  auto normal = uploadStressArray(ctx, material.normal, StressMapKind::kNormal);
  if (!normal) return fail(normal.error());
  out.normal = *normal;
  if (material.albedo[0]) {
    auto albedo = uploadStressArray(ctx, material.albedo, StressMapKind::kAlbedo);
    if (!albedo) return fail(albedo.error());
    out.albedo = *albedo;
  }
  if (material.displacement[0]) {
    auto displacement = uploadStressArray(ctx, material.displacement, StressMapKind::kDisplacement, material.parallaxScale);
    if (!displacement) return fail(displacement.error());
    out.displacement = *displacement;
  }
  StressMaterial on = material;
  on.enabled = true;
  out.onHeader = shading::stressHeader(on);
  out.header = shading::stressHeader(material);
  auto vertices = createStressVertexBuffer(ctx, renderVertices, out.header);
  if (!vertices) return fail(vertices.error());
  out.vertices = *vertices;
  return out;
}

Expected<GpuStressInstance> makeStressFallback(VulkanContext& ctx) {
  GpuStressInstance out;
  auto fail = [&](const Error& error) -> Expected<GpuStressInstance> {
    destroyStressInstance(ctx, out);
    return error;
  };
  auto normal = makeStressArrayFallback(ctx, StressMapKind::kNormal);
  if (!normal) return fail(normal.error());
  out.normal = *normal;
  auto albedo = makeStressArrayFallback(ctx, StressMapKind::kAlbedo);
  if (!albedo) return fail(albedo.error());
  out.albedo = *albedo;
  auto displacement = makeStressArrayFallback(ctx, StressMapKind::kDisplacement);
  if (!displacement) return fail(displacement.error());
  out.displacement = *displacement;
  auto vertices = createStressVertexBuffer(ctx, 0, out.header);  // header z = 0: never indexed
  if (!vertices) return fail(vertices.error());
  out.vertices = *vertices;
  return out;
}

void destroyStressInstance(VulkanContext& ctx, GpuStressInstance& stress) {
  destroyImage(ctx, stress.normal);
  destroyImage(ctx, stress.albedo);
  destroyImage(ctx, stress.displacement);
  destroyBuffer(ctx, stress.vertices);
}

void bindStress(const GpuStressInstance& own, const GpuStressInstance& fallback, GpuMaterial& material) {
  material.stressVertices = own.vertices.valid() ? &own.vertices : &fallback.vertices;
  material.stressNormal = own.normal.valid() ? &own.normal : &fallback.normal;
  material.stressAlbedo = own.albedo.valid() ? &own.albedo : &fallback.albedo;
  material.stressDisplacement = own.displacement.valid() ? &own.displacement : &fallback.displacement;
}

}  // namespace ira::render::detail
