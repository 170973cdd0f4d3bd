// A storage buffer in host-visible, host-coherent memory, mapped for its whole life.
// lavapipe has one 2 GiB heap that is device-local and host-visible, so the host
// writes inputs and reads results in place: no staging copies (docs/gpu.md).
#pragma once

#include <cstddef>
#include <cstring>
#include <span>
#include <string>

#include <vulkan/vulkan.h>

namespace igacast::gpu {

class Context;

// How shaders reach a buffer: bound to a descriptor (at most maxStorageBufferRange),
// or by its device address (GL_EXT_buffer_reference; up to maxMemoryAllocationSize).
enum class BufferAccess { Binding, DeviceAddress };

class Buffer {
 public:
  // `bytes` is rounded up to a multiple of 4 (at least 4: Vulkan has no empty buffers).
  // Binding: GpuError past the device's maxStorageBufferRange (one binding; lavapipe
  // 128 MiB), naming `label` and both sizes. DeviceAddress: a buffer with a device
  // address, GpuError past maxMemoryAllocationSize; it can be bound only while it is
  // within maxStorageBufferRange (ComputePipeline::bind refuses it otherwise).
  Buffer(Context& context, std::size_t bytes, std::string label,
         BufferAccess access = BufferAccess::Binding);
  ~Buffer();
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  // A buffer holding a copy of `values`.
  template <class T>
  static Buffer of(Context& context, std::span<const T> values, std::string label) {
    Buffer b(context, values.size_bytes(), std::move(label));
    if (!values.empty()) std::memcpy(b.data(), values.data(), values.size_bytes());
    return b;
  }

  VkBuffer handle() const { return buffer_; }
  // The device address (BufferAccess::DeviceAddress only; GpuError otherwise).
  VkDeviceAddress address() const;
  // Whether one storage-buffer binding may span it (size within maxStorageBufferRange).
  bool bindable() const { return bindable_; }
  std::size_t size() const { return size_; }  // as asked for, before rounding
  const std::string& label() const { return label_; }
  void* data() { return mapped_; }
  const void* data() const { return mapped_; }
  // The contents as an array of T (size() / sizeof(T) of them).
  template <class T>
  std::span<T> as() {
    return {static_cast<T*>(mapped_), size_ / sizeof(T)};
  }
  template <class T>
  std::span<const T> as() const {
    return {static_cast<const T*>(mapped_), size_ / sizeof(T)};
  }

 private:
  void release() noexcept;

  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  void* mapped_ = nullptr;
  std::size_t size_ = 0;
  std::string label_;
  VkDeviceAddress address_ = 0;
  bool bindable_ = true;
};

}  // namespace igacast::gpu
