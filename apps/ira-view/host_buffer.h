#pragma once
// Presentation-device memory the ira-view windows copy through: a mapped host-visible buffer and a
// device-local RGBA8 image, with Vulkan results turned into ira::Status.

#include <cstdint>
#include <utility>

#include <vulkan/vulkan.h>

#include "ira/core/error.h"
#include "present_context.h"

namespace ira::view {

// VK_SUCCESS -> ok; anything else -> Error::io("<what> failed (VkResult N)").
Status vkStatus(VkResult result, const char* what);
#define IRA_VIEW_VK(call) IRA_TRY(::ira::view::vkStatus((call), #call))

// A host-visible, host-coherent buffer on the presentation device, mapped for its whole size.
// Owns its handles: destroy() (also run by the destructor) frees them; moves transfer them.
class HostBuffer {
 public:
  // Errors: no host-visible memory type, allocation failure.
  static Expected<HostBuffer> create(const PresentContext& pc, VkDeviceSize bytes, VkBufferUsageFlags usage);
  HostBuffer() = default;
  HostBuffer(HostBuffer&& other) noexcept { *this = std::move(other); }
  HostBuffer& operator=(HostBuffer&& other) noexcept;
  HostBuffer(const HostBuffer&) = delete;
  HostBuffer& operator=(const HostBuffer&) = delete;
  ~HostBuffer() { destroy(); }
  void destroy();

  VkBuffer buffer() const { return buffer_; }
  void* mapped() const { return mapped_; }
  VkDeviceSize size() const { return size_; }

 private:
  const PresentContext* pc_ = nullptr;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  void* mapped_ = nullptr;
  VkDeviceSize size_ = 0;
};

// A device-local VK_FORMAT_R8G8B8A8_UNORM image usable as transfer source and destination (the
// viewer's copy of the renderer's display-encoded output, blitted to the swapchain).
class TransferImage {
 public:
  static Expected<TransferImage> create(const PresentContext& pc, std::uint32_t width, std::uint32_t height);
  TransferImage() = default;
  TransferImage(TransferImage&& other) noexcept { *this = std::move(other); }
  TransferImage& operator=(TransferImage&& other) noexcept;
  TransferImage(const TransferImage&) = delete;
  TransferImage& operator=(const TransferImage&) = delete;
  ~TransferImage() { destroy(); }
  void destroy();

  VkImage image() const { return image_; }
  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }

 private:
  const PresentContext* pc_ = nullptr;
  VkImage image_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  std::uint32_t width_ = 0, height_ = 0;
};

// A full-image colour layout transition with conservative (all-commands, memory) masks.
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to);

}  // namespace ira::view
