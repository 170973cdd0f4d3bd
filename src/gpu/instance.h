// The Vulkan instance: 1.3 through the system loader, headless (no surface
// extensions), with the Khronos validation layer and a debug-utils messenger that
// records what the layer says, so tests can assert it said nothing.
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace igacast::gpu {

inline constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

// IGACAST_VK_VALIDATION=1 turns validation on where the caller did not decide.
bool validationFromEnvironment();

// Whether the loader can find VK_LAYER_KHRONOS_validation (package vulkan-validationlayers).
bool validationLayerAvailable();

struct ValidationMessage {
  bool error = false;  // else a warning
  std::string id;      // the layer's VUID or message name
  std::string text;
};

// Filled by the messenger from whatever thread the layer reports on. Shared, so a
// test can keep it past the instance's destruction and see what the teardown said.
class ValidationLog {
 public:
  void add(ValidationMessage m);
  std::size_t errors() const;
  std::size_t warnings() const;
  std::size_t count() const { return errors() + warnings(); }
  std::vector<ValidationMessage> messages() const;
  // Every message, one a line, for a test's failure output; "" when there is none.
  std::string text() const;

  // Echo each message to stderr as it arrives (the igacast command does, tests do not).
  bool echo = false;

 private:
  mutable std::mutex mutex_;
  std::vector<ValidationMessage> messages_;
  std::size_t errors_ = 0, warnings_ = 0;
};

struct InstanceOptions {
  bool validation = validationFromEnvironment();
  // With validation: also the synchronization checks (missing barriers between the
  // passes are the bug class the GPU twin is most likely to have).
  bool synchronizationValidation = true;
  std::shared_ptr<ValidationLog> log;  // made when null and validation is on
};

class Instance {
 public:
  explicit Instance(InstanceOptions options = {});
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  VkInstance handle() const { return instance_; }
  bool validation() const { return validation_; }
  // Null without validation.
  const std::shared_ptr<ValidationLog>& log() const { return log_; }
  // The loader's version (VK_MAKE_API_VERSION).
  uint32_t loaderVersion() const { return loaderVersion_; }
  // Every physical device; GpuError(kNoDeviceMessage) when there is none.
  std::vector<VkPhysicalDevice> physicalDevices() const;

  // Names a Vulkan object in validation messages; does nothing without validation.
  void setName(VkDevice device, VkObjectType type, uint64_t handle, const std::string& name) const;

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  PFN_vkSetDebugUtilsObjectNameEXT setObjectName_ = nullptr;
  bool validation_ = false;
  uint32_t loaderVersion_ = 0;
  std::shared_ptr<ValidationLog> log_;
};

}  // namespace igacast::gpu
