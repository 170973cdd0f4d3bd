// The one error type of the GPU twin: a sentence naming what failed and, where it is
// a Vulkan call, the call and its VkResult. The igacast command prints it as
// "error: ..." and exits 2 (DESIGN.md "Errors").
#pragma once

#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace igacast::gpu {

class GpuError : public std::runtime_error {
 public:
  explicit GpuError(const std::string& message) : std::runtime_error(message) {}
};

// The one message for "there is nothing to run on": no ICD, an empty or broken
// VK_DRIVER_FILES, or a loader that finds no physical device.
inline constexpr const char* kNoDeviceMessage =
    "no Vulkan device found (install mesa-vulkan-drivers, or check VK_DRIVER_FILES)";

// "VK_ERROR_OUT_OF_DEVICE_MEMORY" etc.; unknown codes as their number.
std::string resultName(VkResult r);

// Throws GpuError("<call> failed: <result>") unless r is VK_SUCCESS.
void vkCheck(VkResult r, const char* call);

}  // namespace igacast::gpu
