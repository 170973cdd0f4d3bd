// What every igacast pipeline, compute or graphics, has besides its shaders: N storage
// buffers at bindings 0..N-1 of set 0, push constants, the pipeline layout of both, and
// the one descriptor set its dispatches and draws bind; and shader modules made from the
// embedded SPIR-V.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include <vulkan/vulkan.h>

namespace igacast::gpu {

class Buffer;

class StorageBufferSet {
 public:
  // `owner` names the pipeline in messages; `stages` see the buffers and the push
  // constants (pushBytes of them; 0 for none).
  StorageBufferSet(VkDevice device, std::string owner, uint32_t bindings, VkShaderStageFlags stages,
                   uint32_t pushBytes);
  ~StorageBufferSet();
  StorageBufferSet(const StorageBufferSet&) = delete;
  StorageBufferSet& operator=(const StorageBufferSet&) = delete;

  // Points binding i at buffers[i] (whole buffer). Only between submits: the set is
  // shared by every command recorded with it. GpuError for the wrong count or a buffer
  // past one binding's range.
  void bind(std::span<Buffer* const> buffers);
  // Binds the set at `point` and pushes `pushBytes` of `push` (at most the layout's).
  void record(VkCommandBuffer cmd, VkPipelineBindPoint point, const void* push,
              std::size_t pushBytes) const;

  VkPipelineLayout layout() const { return layout_; }
  const std::string& owner() const { return owner_; }

 private:
  void release() noexcept;

  VkDevice device_;
  std::string owner_;
  uint32_t bindings_, pushBytes_;
  VkShaderStageFlags stages_;
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

// A shader module of the embedded SPIR-V `shader` (an embeddedShader() name); the
// caller destroys it once its pipeline is made.
VkShaderModule createShaderModule(VkDevice device, const char* shader);

}  // namespace igacast::gpu
