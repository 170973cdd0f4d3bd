#include "gpu/buffer.h"

#include <utility>

#include <fmt/format.h>

#include "gpu/context.h"
#include "gpu/error.h"

namespace igacast::gpu {

namespace {

std::string mib(std::uint64_t bytes) {
  return fmt::format("{:.1f} MiB", bytes / 1048576.0);
}

}  // namespace

Buffer::Buffer(Context& context, std::size_t bytes, std::string label, BufferAccess access)
    : device_(context.handle()), size_(bytes), label_(std::move(label)) {
  const DeviceInfo& d = context.device();
  const std::size_t rounded = bytes < 4 ? 4 : (bytes + 3) / 4 * 4;
  const bool byAddress = access == BufferAccess::DeviceAddress;
  bindable_ = rounded <= d.maxStorageBufferRange;
  if (!byAddress && !bindable_)
    throw GpuError(
        fmt::format("buffer '{}' needs {} but one storage-buffer binding on '{}' is limited to {} "
                    "(maxStorageBufferRange)",
                    label_, mib(bytes), d.name, mib(d.maxStorageBufferRange)));
  if (byAddress && d.maxMemoryAllocationSize > 0 && rounded > d.maxMemoryAllocationSize)
    throw GpuError(fmt::format(
        "buffer '{}' needs {} but one allocation on '{}' is limited to {} (maxMemoryAllocationSize)",
        label_, mib(bytes), d.name, mib(d.maxMemoryAllocationSize)));

  VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bi.size = rounded;
  bi.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
             VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  if (byAddress) bi.usage |= VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
  bi.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  vkCheck(vkCreateBuffer(device_, &bi, nullptr, &buffer_), "vkCreateBuffer");
  try {
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device_, buffer_, &req);
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = context.hostMemoryType(req.memoryTypeBits);
    VkMemoryAllocateFlagsInfo flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
    flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
    if (byAddress) ai.pNext = &flags;
    const VkResult r = vkAllocateMemory(device_, &ai, nullptr, &memory_);
    if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY)
      throw GpuError(fmt::format("buffer '{}': out of memory allocating {} on '{}' ({})", label_,
                                 mib(req.size), d.name, resultName(r)));
    vkCheck(r, "vkAllocateMemory");
    vkCheck(vkBindBufferMemory(device_, buffer_, memory_, 0), "vkBindBufferMemory");
    vkCheck(vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_), "vkMapMemory");
    if (byAddress) {
      VkBufferDeviceAddressInfo info{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
      info.buffer = buffer_;
      address_ = vkGetBufferDeviceAddress(device_, &info);
    }
  } catch (...) {
    release();
    throw;
  }
  // Zeroed, so a shader that skips an element leaves a recognisable value.
  std::memset(mapped_, 0, rounded);
  context.setName(VK_OBJECT_TYPE_BUFFER, reinterpret_cast<uint64_t>(buffer_), label_);
}

VkDeviceAddress Buffer::address() const {
  if (address_ == 0)
    throw GpuError(fmt::format("buffer '{}' was not made with BufferAccess::DeviceAddress", label_));
  return address_;
}

Buffer::~Buffer() {
  release();
}

Buffer::Buffer(Buffer&& o) noexcept
    : device_(o.device_),
      buffer_(std::exchange(o.buffer_, VK_NULL_HANDLE)),
      memory_(std::exchange(o.memory_, VK_NULL_HANDLE)),
      mapped_(std::exchange(o.mapped_, nullptr)),
      size_(std::exchange(o.size_, 0)),
      label_(std::move(o.label_)),
      address_(std::exchange(o.address_, 0)),
      bindable_(o.bindable_) {}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
  if (this != &o) {
    release();
    device_ = o.device_;
    buffer_ = std::exchange(o.buffer_, VK_NULL_HANDLE);
    memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
    mapped_ = std::exchange(o.mapped_, nullptr);
    size_ = std::exchange(o.size_, 0);
    label_ = std::move(o.label_);
    address_ = std::exchange(o.address_, 0);
    bindable_ = o.bindable_;
  }
  return *this;
}

void Buffer::release() noexcept {
  if (mapped_ != nullptr) vkUnmapMemory(device_, memory_);
  if (buffer_ != VK_NULL_HANDLE) vkDestroyBuffer(device_, buffer_, nullptr);
  if (memory_ != VK_NULL_HANDLE) vkFreeMemory(device_, memory_, nullptr);
  memory_ = VK_NULL_HANDLE;
  buffer_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
}

}  // namespace igacast::gpu
