#include "gpu/descriptors.h"

#include <vector>

#include <fmt/format.h>

#include "gpu/buffer.h"
#include "gpu/error.h"
#include "gpu/shader_registry.h"

namespace igacast::gpu {

StorageBufferSet::StorageBufferSet(VkDevice device, std::string owner, uint32_t bindings,
                                   VkShaderStageFlags stages, uint32_t pushBytes)
    : device_(device),
      owner_(std::move(owner)),
      bindings_(bindings),
      pushBytes_(pushBytes),
      stages_(stages) {
  // The destructor does not run for a half-built object: release() by hand if a step throws.
  try {
    std::vector<VkDescriptorSetLayoutBinding> b(bindings_);
    for (uint32_t i = 0; i < bindings_; ++i) {
      b[i].binding = i;
      b[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      b[i].descriptorCount = 1;
      b[i].stageFlags = stages_;
    }
    VkDescriptorSetLayoutCreateInfo sl{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    sl.bindingCount = bindings_;
    sl.pBindings = b.data();
    vkCheck(vkCreateDescriptorSetLayout(device_, &sl, nullptr, &setLayout_),
            "vkCreateDescriptorSetLayout");

    VkPushConstantRange range{stages_, 0, pushBytes_};
    VkPipelineLayoutCreateInfo pl{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pl.setLayoutCount = 1;
    pl.pSetLayouts = &setLayout_;
    pl.pushConstantRangeCount = pushBytes_ > 0 ? 1 : 0;
    pl.pPushConstantRanges = &range;
    vkCheck(vkCreatePipelineLayout(device_, &pl, nullptr, &layout_), "vkCreatePipelineLayout");

    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, bindings_ > 0 ? bindings_ : 1};
    VkDescriptorPoolCreateInfo dp{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    dp.maxSets = 1;
    dp.poolSizeCount = 1;
    dp.pPoolSizes = &size;
    vkCheck(vkCreateDescriptorPool(device_, &dp, nullptr, &pool_), "vkCreateDescriptorPool");
    VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    ai.descriptorPool = pool_;
    ai.descriptorSetCount = 1;
    ai.pSetLayouts = &setLayout_;
    vkCheck(vkAllocateDescriptorSets(device_, &ai, &set_), "vkAllocateDescriptorSets");
  } catch (...) {
    release();
    throw;
  }
}

StorageBufferSet::~StorageBufferSet() {
  release();
}

void StorageBufferSet::release() noexcept {
  // The set goes with its pool.
  if (pool_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(device_, pool_, nullptr);
  if (layout_ != VK_NULL_HANDLE) vkDestroyPipelineLayout(device_, layout_, nullptr);
  if (setLayout_ != VK_NULL_HANDLE) vkDestroyDescriptorSetLayout(device_, setLayout_, nullptr);
  pool_ = VK_NULL_HANDLE;
  layout_ = VK_NULL_HANDLE;
  setLayout_ = VK_NULL_HANDLE;
}

void StorageBufferSet::bind(std::span<Buffer* const> buffers) {
  if (buffers.size() != bindings_)
    throw GpuError(fmt::format("shader '{}' has {} storage-buffer bindings; {} buffers given",
                               owner_, bindings_, buffers.size()));
  std::vector<VkDescriptorBufferInfo> infos(bindings_);
  std::vector<VkWriteDescriptorSet> writes(bindings_);
  for (uint32_t i = 0; i < bindings_; ++i) {
    if (!buffers[i]->bindable())
      throw GpuError(fmt::format(
          "shader '{}': buffer '{}' ({} bytes) is past one storage-buffer binding's range "
          "(maxStorageBufferRange); reach it by its device address",
          owner_, buffers[i]->label(), buffers[i]->size()));
    infos[i] = {buffers[i]->handle(), 0, VK_WHOLE_SIZE};
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set_;
    writes[i].dstBinding = i;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(device_, bindings_, writes.data(), 0, nullptr);
}

void StorageBufferSet::record(VkCommandBuffer cmd, VkPipelineBindPoint point, const void* push,
                              std::size_t pushBytes) const {
  if (pushBytes > pushBytes_)
    throw GpuError(fmt::format("shader '{}': {} bytes of push constants given, its layout has {}",
                               owner_, pushBytes, pushBytes_));
  vkCmdBindDescriptorSets(cmd, point, layout_, 0, 1, &set_, 0, nullptr);
  if (pushBytes > 0)
    vkCmdPushConstants(cmd, layout_, stages_, 0, static_cast<uint32_t>(pushBytes), push);
}

VkShaderModule createShaderModule(VkDevice device, const char* shader) {
  const EmbeddedShader& spv = embeddedShader(shader);
  VkShaderModuleCreateInfo mi{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  mi.codeSize = spv.wordCount * sizeof(uint32_t);
  mi.pCode = spv.words;
  VkShaderModule module = VK_NULL_HANDLE;
  vkCheck(vkCreateShaderModule(device, &mi, nullptr, &module), "vkCreateShaderModule");
  return module;
}

}  // namespace igacast::gpu
