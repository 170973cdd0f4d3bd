// The GPU twin's Vulkan context: instance, the chosen physical device, a logical
// device with exactly the features the port needs, its one queue, and one-shot
// command submission. Everything the passes allocate goes through it.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/devices.h"
#include "gpu/instance.h"

namespace igacast::gpu {

class ComputePipeline;

struct ContextOptions {
  bool validation = validationFromEnvironment();
  std::shared_ptr<ValidationLog> log;  // validation's record; made when null
  std::string gpuName;                 // --gpu NAME; empty: chooseDevice's order
  // A submit that has not finished by then is reported, not waited for forever
  // (a shader stuck in a loop on lavapipe would otherwise hang the process).
  double fenceTimeoutSeconds = 600;
};

class Context {
 public:
  explicit Context(ContextOptions options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const Instance& instance() const { return *instance_; }
  const std::vector<DeviceInfo>& devices() const { return devices_; }
  const DeviceInfo& device() const { return devices_[choice_.index]; }
  const DeviceChoice& choice() const { return choice_; }
  // Null without validation.
  const std::shared_ptr<ValidationLog>& validationLog() const { return instance_->log(); }

  VkDevice handle() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queueFamily() const { return static_cast<uint32_t>(device().queueFamily); }

  // A HOST_VISIBLE|HOST_COHERENT memory type among `typeBits` (a resource's
  // VkMemoryRequirements), DEVICE_LOCAL too where there is one (lavapipe: its one heap).
  uint32_t hostMemoryType(uint32_t typeBits) const;

  // Records a command buffer with `record`, submits it and waits for its fence.
  void submitAndWait(const std::function<void(VkCommandBuffer)>& record);

  // The compute pipeline of `shader` (ComputePipeline's arguments), made on first use
  // and kept for the context's life: a driver may compile a large shader for a long
  // time (lavapipe takes about a minute for the cast pass, docs/gpu.md), so a context
  // that renders several frames compiles each once. Its descriptor set is shared: bind
  // before each dispatch, one submit at a time.
  ComputePipeline& pipeline(const std::string& shader, uint32_t storageBuffers,
                            uint32_t pushConstantBytes);

  // Names an object in validation messages (no-op without validation).
  void setName(VkObjectType type, uint64_t handle, const std::string& name) const {
    instance_->setName(device_, type, handle, name);
  }

 private:
  std::unique_ptr<Instance> instance_;
  std::vector<DeviceInfo> devices_;
  DeviceChoice choice_;
  VkPhysicalDeviceMemoryProperties memory_{};
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  double fenceTimeoutSeconds_;
  std::map<std::string, std::unique_ptr<ComputePipeline>> pipelines_;
};

}  // namespace igacast::gpu
