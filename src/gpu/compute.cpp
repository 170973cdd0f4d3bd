#include "gpu/compute.h"

#include <fmt/format.h>

#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/error.h"
#include "gpu/shader_registry.h"

namespace igacast::gpu {

ComputePipeline::ComputePipeline(Context& context, std::string shader, uint32_t storageBuffers,
                                 uint32_t pushConstantBytes)
    : device_(context.handle()),
      shader_(std::move(shader)),
      bindings_(storageBuffers),
      pushBytes_(pushConstantBytes) {
  const DeviceInfo& d = context.device();
  if (pushBytes_ % 4 != 0 || pushBytes_ > d.maxPushConstantsSize)
    throw GpuError(
        fmt::format("shader '{}': {} bytes of push constants; '{}' allows a multiple "
                    "of 4 up to {}",
                    shader_, pushBytes_, d.name, d.maxPushConstantsSize));
  const EmbeddedShader& spv = embeddedShader(shader_);

  // The destructor does not run for a half-built object: release() by hand if a step throws.
  try {
    std::vector<VkDescriptorSetLayoutBinding> b(bindings_);
    for (uint32_t i = 0; i < bindings_; ++i) {
      b[i].binding = i;
      b[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      b[i].descriptorCount = 1;
      b[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    }
    VkDescriptorSetLayoutCreateInfo sl{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    sl.bindingCount = bindings_;
    sl.pBindings = b.data();
    vkCheck(vkCreateDescriptorSetLayout(device_, &sl, nullptr, &setLayout_),
            "vkCreateDescriptorSetLayout");

    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushBytes_};
    VkPipelineLayoutCreateInfo pl{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pl.setLayoutCount = 1;
    pl.pSetLayouts = &setLayout_;
    pl.pushConstantRangeCount = pushBytes_ > 0 ? 1 : 0;
    pl.pPushConstantRanges = &range;
    vkCheck(vkCreatePipelineLayout(device_, &pl, nullptr, &layout_), "vkCreatePipelineLayout");

    VkShaderModuleCreateInfo mi{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    mi.codeSize = spv.wordCount * sizeof(uint32_t);
    mi.pCode = spv.words;
    VkShaderModule module = VK_NULL_HANDLE;
    vkCheck(vkCreateShaderModule(device_, &mi, nullptr, &module), "vkCreateShaderModule");
    VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    ci.stage.module = module;
    ci.stage.pName = "main";
    ci.layout = layout_;
    const VkResult r =
        vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &ci, nullptr, &pipeline_);
    // The pipeline keeps what it needs of the module.
    vkDestroyShaderModule(device_, module, nullptr);
    if (r != VK_SUCCESS)
      throw GpuError(
          fmt::format("shader '{}': vkCreateComputePipelines failed: {}", shader_, resultName(r)));
    context.setName(VK_OBJECT_TYPE_PIPELINE, reinterpret_cast<uint64_t>(pipeline_), shader_);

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

ComputePipeline::~ComputePipeline() {
  release();
}

void ComputePipeline::release() noexcept {
  // The set goes with its pool.
  if (pool_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(device_, pool_, nullptr);
  if (pipeline_ != VK_NULL_HANDLE) vkDestroyPipeline(device_, pipeline_, nullptr);
  if (layout_ != VK_NULL_HANDLE) vkDestroyPipelineLayout(device_, layout_, nullptr);
  if (setLayout_ != VK_NULL_HANDLE) vkDestroyDescriptorSetLayout(device_, setLayout_, nullptr);
  pool_ = VK_NULL_HANDLE;
  pipeline_ = VK_NULL_HANDLE;
  layout_ = VK_NULL_HANDLE;
  setLayout_ = VK_NULL_HANDLE;
}

void ComputePipeline::bind(std::span<Buffer* const> buffers) {
  if (buffers.size() != bindings_)
    throw GpuError(fmt::format("shader '{}' has {} storage-buffer bindings; {} buffers given",
                               shader_, bindings_, buffers.size()));
  std::vector<VkDescriptorBufferInfo> infos(bindings_);
  std::vector<VkWriteDescriptorSet> writes(bindings_);
  for (uint32_t i = 0; i < bindings_; ++i) {
    if (!buffers[i]->bindable())
      throw GpuError(fmt::format(
          "shader '{}': buffer '{}' ({} bytes) is past one storage-buffer binding's range "
          "(maxStorageBufferRange); reach it by its device address",
          shader_, buffers[i]->label(), buffers[i]->size()));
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

void ComputePipeline::record(VkCommandBuffer cmd, const void* push, std::size_t pushBytes,
                             uint32_t groupsX, uint32_t groupsY, uint32_t groupsZ) const {
  if (pushBytes > pushBytes_)
    throw GpuError(fmt::format("shader '{}': {} bytes of push constants given, its layout has {}",
                               shader_, pushBytes, pushBytes_));
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_, 0, nullptr);
  if (pushBytes > 0)
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0,
                       static_cast<uint32_t>(pushBytes), push);
  vkCmdDispatch(cmd, groupsX, groupsY, groupsZ);
}

namespace {

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkMemoryBarrier2 m{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  m.srcStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  m.srcAccessMask = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
  m.dstStageMask = dstStage;
  m.dstAccessMask = dstAccess;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &m;
  vkCmdPipelineBarrier2(cmd, &dep);
}

}  // namespace

void computeToComputeBarrier(VkCommandBuffer cmd) {
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

void computeToHostBarrier(VkCommandBuffer cmd) {
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

TimestampQueries::TimestampQueries(Context& context, uint32_t count)
    : device_(context.handle()), count_(count) {
  const DeviceInfo& d = context.device();
  periodNs_ = d.timestampPeriod;
  mask_ = d.timestampValidBits >= 64 ? ~uint64_t{0} : (uint64_t{1} << d.timestampValidBits) - 1;
  VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
  qi.queryCount = count_;
  vkCheck(vkCreateQueryPool(device_, &qi, nullptr, &pool_), "vkCreateQueryPool");
}

TimestampQueries::~TimestampQueries() {
  vkDestroyQueryPool(device_, pool_, nullptr);
}

void TimestampQueries::reset(VkCommandBuffer cmd) const {
  vkCmdResetQueryPool(cmd, pool_, 0, count_);
}

void TimestampQueries::write(VkCommandBuffer cmd, uint32_t index) const {
  // ALL_COMMANDS: the time at which everything recorded before has completed.
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, index);
}

std::vector<uint64_t> TimestampQueries::ticks() const {
  std::vector<uint64_t> t(count_);
  vkCheck(
      vkGetQueryPoolResults(device_, pool_, 0, count_, t.size() * sizeof(uint64_t), t.data(),
                            sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
      "vkGetQueryPoolResults");
  for (auto& v : t) v &= mask_;
  return t;
}

double TimestampQueries::millis(const std::vector<uint64_t>& t, uint32_t from, uint32_t to) const {
  return static_cast<double>(t.at(to) - t.at(from)) * periodNs_ * 1e-6;
}

}  // namespace igacast::gpu
