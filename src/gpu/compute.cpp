#include "gpu/compute.h"

#include <fmt/format.h>

#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/error.h"

namespace igacast::gpu {

namespace {

// pushBytes, checked against the device's limit first (the set is made with it).
uint32_t checkedPushBytes(const Context& context, const std::string& shader, uint32_t pushBytes) {
  const DeviceInfo& d = context.device();
  if (pushBytes % 4 != 0 || pushBytes > d.maxPushConstantsSize)
    throw GpuError(
        fmt::format("shader '{}': {} bytes of push constants; '{}' allows a multiple "
                    "of 4 up to {}",
                    shader, pushBytes, d.name, d.maxPushConstantsSize));
  return pushBytes;
}

}  // namespace

ComputePipeline::ComputePipeline(Context& context, std::string shader, uint32_t storageBuffers,
                                 uint32_t pushConstantBytes)
    : device_(context.handle()),
      set_(context.handle(), shader, storageBuffers, VK_SHADER_STAGE_COMPUTE_BIT,
           checkedPushBytes(context, shader, pushConstantBytes)) {
  VkShaderModule module = createShaderModule(device_, set_.owner().c_str());
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  ci.stage.module = module;
  ci.stage.pName = "main";
  ci.layout = set_.layout();
  const VkResult r = vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &ci, nullptr, &pipeline_);
  // The pipeline keeps what it needs of the module.
  vkDestroyShaderModule(device_, module, nullptr);
  if (r != VK_SUCCESS)
    throw GpuError(fmt::format("shader '{}': vkCreateComputePipelines failed: {}", set_.owner(),
                               resultName(r)));
  context.setName(VK_OBJECT_TYPE_PIPELINE, reinterpret_cast<uint64_t>(pipeline_), set_.owner());
}

ComputePipeline::~ComputePipeline() {
  if (pipeline_ != VK_NULL_HANDLE) vkDestroyPipeline(device_, pipeline_, nullptr);
}

void ComputePipeline::record(VkCommandBuffer cmd, const void* push, std::size_t pushBytes,
                             uint32_t groupsX, uint32_t groupsY, uint32_t groupsZ) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  set_.record(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, push, pushBytes);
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
