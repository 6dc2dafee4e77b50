#include "host_buffer.h"

#include <string>
#include <utility>

namespace ira::view {

Status vkStatus(VkResult result, const char* what) {
  if (result == VK_SUCCESS) return {};
  return Error::io(std::string(what) + " failed (VkResult " + std::to_string(int(result)) + ")");
}

Expected<HostBuffer> HostBuffer::create(const PresentContext& pc, VkDeviceSize bytes, VkBufferUsageFlags usage) {
  HostBuffer b;
  b.pc_ = &pc;
  b.size_ = bytes;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = bytes;
  info.usage = usage;
  IRA_VIEW_VK(vkCreateBuffer(pc.device(), &info, nullptr, &b.buffer_));
  VkMemoryRequirements req{};
  vkGetBufferMemoryRequirements(pc.device(), b.buffer_, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex =
      pc.memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  if (alloc.memoryTypeIndex == UINT32_MAX) return Error::unsupported("no host-visible memory");
  IRA_VIEW_VK(vkAllocateMemory(pc.device(), &alloc, nullptr, &b.memory_));
  IRA_VIEW_VK(vkBindBufferMemory(pc.device(), b.buffer_, b.memory_, 0));
  IRA_VIEW_VK(vkMapMemory(pc.device(), b.memory_, 0, VK_WHOLE_SIZE, 0, &b.mapped_));
  return b;
}

HostBuffer& HostBuffer::operator=(HostBuffer&& other) noexcept {
  if (this != &other) {
    destroy();
    pc_ = std::exchange(other.pc_, nullptr);
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
    mapped_ = std::exchange(other.mapped_, nullptr);
    size_ = std::exchange(other.size_, 0);
  }
  return *this;
}

void HostBuffer::destroy() {
  if (pc_) {
    if (buffer_) vkDestroyBuffer(pc_->device(), buffer_, nullptr);
    if (memory_) vkFreeMemory(pc_->device(), memory_, nullptr);  // unmaps
  }
  buffer_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
  size_ = 0;
}

Expected<TransferImage> TransferImage::create(const PresentContext& pc, std::uint32_t width, std::uint32_t height) {
  TransferImage v;
  v.pc_ = &pc;
  v.width_ = width;
  v.height_ = height;
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  // UNORM holding display-encoded bytes; a blit to a UNORM swapchain copies them unchanged.
  info.format = VK_FORMAT_R8G8B8A8_UNORM;
  info.extent = {width, height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  IRA_VIEW_VK(vkCreateImage(pc.device(), &info, nullptr, &v.image_));
  VkMemoryRequirements req{};
  vkGetImageMemoryRequirements(pc.device(), v.image_, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = pc.memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (alloc.memoryTypeIndex == UINT32_MAX) alloc.memoryTypeIndex = pc.memoryType(req.memoryTypeBits, 0);
  IRA_VIEW_VK(vkAllocateMemory(pc.device(), &alloc, nullptr, &v.memory_));
  IRA_VIEW_VK(vkBindImageMemory(pc.device(), v.image_, v.memory_, 0));
  return v;
}

TransferImage& TransferImage::operator=(TransferImage&& other) noexcept {
  if (this != &other) {
    destroy();
    pc_ = std::exchange(other.pc_, nullptr);
    image_ = std::exchange(other.image_, VK_NULL_HANDLE);
    memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
    width_ = std::exchange(other.width_, 0u);
    height_ = std::exchange(other.height_, 0u);
  }
  return *this;
}

void TransferImage::destroy() {
  if (pc_) {
    if (image_) vkDestroyImage(pc_->device(), image_, nullptr);
    if (memory_) vkFreeMemory(pc_->device(), memory_, nullptr);
  }
  image_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  width_ = height_ = 0;
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr, 0,
                       nullptr, 1, &b);
}

}  // namespace ira::view
