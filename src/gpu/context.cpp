#include "gpu/context.h"

#include <fmt/format.h>

#include "gpu/compute.h"
#include "gpu/error.h"

namespace igacast::gpu {

Context::Context(ContextOptions options) : fenceTimeoutSeconds_(options.fenceTimeoutSeconds) {
  InstanceOptions io;
  io.validation = options.validation;
  io.log = options.log;
  instance_ = std::make_unique<Instance>(io);
  devices_ = queryDevices(*instance_);
  choice_ = chooseDevice(devices_, options.gpuName);
  const DeviceInfo& d = device();
  if (const auto missing = d.missing(); !missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    throw GpuError(fmt::format(
        "Vulkan device '{}' lacks what the GPU twin needs: {} (igacast devices lists what "
        "each device has)",
        d.name, list));
  }
  vkGetPhysicalDeviceMemoryProperties(d.handle, &memory_);

  // Exactly the needed features (devices.h kNeededFeatures), plus two that 1.3 makes
  // mandatory: synchronization2 (the barriers and timestamps here) and maintenance4,
  // because glslc --target-env=vulkan1.3 declares the workgroup size with LocalSizeId,
  // which validation rejects without it (VUID-RuntimeSpirv-LocalSizeId-06434).
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  f13.synchronization2 = VK_TRUE;
  f13.maintenance4 = VK_TRUE;
  // The generate pass renders with no attachments at all (docs/gpu.md).
  f13.dynamicRendering = VK_TRUE;
  VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  f12.pNext = &f13;
  f12.shaderBufferInt64Atomics = VK_TRUE;
  f12.bufferDeviceAddress = VK_TRUE;
  VkPhysicalDeviceFeatures2 f{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  f.pNext = &f12;
  f.features.shaderFloat64 = VK_TRUE;
  f.features.shaderInt64 = VK_TRUE;
  f.features.fragmentStoresAndAtomics = VK_TRUE;
  f.features.vertexPipelineStoresAndAtomics = VK_TRUE;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo q{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  q.queueFamilyIndex = queueFamily();
  q.queueCount = 1;
  q.pQueuePriorities = &priority;
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.pNext = &f;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &q;
  const VkResult r = vkCreateDevice(d.handle, &info, nullptr, &device_);
  if (r == VK_ERROR_FEATURE_NOT_PRESENT)
    throw GpuError(
        fmt::format("Vulkan device '{}' refused a needed feature "
                    "(vkCreateDevice: VK_ERROR_FEATURE_NOT_PRESENT)",
                    d.name));
  vkCheck(r, "vkCreateDevice");
  vkGetDeviceQueue(device_, queueFamily(), 0, &queue_);

  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  pool.queueFamilyIndex = queueFamily();
  const VkResult pr = vkCreateCommandPool(device_, &pool, nullptr, &pool_);
  if (pr != VK_SUCCESS) {
    vkDestroyDevice(device_, nullptr);
    vkCheck(pr, "vkCreateCommandPool");
  }
}

Context::~Context() {
  if (device_ != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device_);
    pipelines_.clear();
    vkDestroyCommandPool(device_, pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
}

ComputePipeline& Context::pipeline(const std::string& shader, uint32_t storageBuffers,
                                   uint32_t pushConstantBytes) {
  const std::string key = fmt::format("{}/{}/{}", shader, storageBuffers, pushConstantBytes);
  auto it = pipelines_.find(key);
  if (it == pipelines_.end())
    it = pipelines_
             .emplace(key, std::make_unique<ComputePipeline>(*this, shader, storageBuffers,
                                                             pushConstantBytes))
             .first;
  return *it->second;
}

uint32_t Context::hostMemoryType(uint32_t typeBits) const {
  const VkMemoryPropertyFlags host =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  int found = -1;
  for (uint32_t t = 0; t < memory_.memoryTypeCount; ++t) {
    const VkMemoryPropertyFlags flags = memory_.memoryTypes[t].propertyFlags;
    if ((typeBits & (1u << t)) == 0 || (flags & host) != host) continue;
    if (flags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) return t;
    if (found < 0) found = static_cast<int>(t);
  }
  if (found < 0)
    throw GpuError(
        fmt::format("Vulkan device '{}' has no HOST_VISIBLE|HOST_COHERENT memory "
                    "type for this resource",
                    device().name));
  return static_cast<uint32_t>(found);
}

void Context::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  vkCheck(vkAllocateCommandBuffers(device_, &ai, &cmd), "vkAllocateCommandBuffers");
  VkFence fence = VK_NULL_HANDLE;
  // Both go back however this ends: a throwing `record` included.
  struct Cleanup {
    VkDevice device;
    VkCommandPool pool;
    VkCommandBuffer& cmd;
    VkFence& fence;
    ~Cleanup() {
      if (fence != VK_NULL_HANDLE) vkDestroyFence(device, fence, nullptr);
      vkFreeCommandBuffers(device, pool, 1, &cmd);
    }
  } cleanup{device_, pool_, cmd, fence};

  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vkCheck(vkBeginCommandBuffer(cmd, &bi), "vkBeginCommandBuffer");
  record(cmd);
  vkCheck(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");

  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  vkCheck(vkCreateFence(device_, &fi, nullptr, &fence), "vkCreateFence");
  VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cbi.commandBuffer = cmd;
  VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  si.commandBufferInfoCount = 1;
  si.pCommandBufferInfos = &cbi;
  vkCheck(vkQueueSubmit2(queue_, 1, &si, fence), "vkQueueSubmit2");
  const auto timeoutNs = static_cast<uint64_t>(fenceTimeoutSeconds_ * 1e9);
  const VkResult r = vkWaitForFences(device_, 1, &fence, VK_TRUE, timeoutNs);
  if (r == VK_TIMEOUT) {
    // The command buffer is still in use: wait for it before Cleanup frees it.
    vkDeviceWaitIdle(device_);
    throw GpuError(fmt::format("GPU work on '{}' did not finish within {} s", device().name,
                               fenceTimeoutSeconds_));
  }
  vkCheck(r, "vkWaitForFences");
}

}  // namespace igacast::gpu
