// What each physical device offers the GPU twin, and which one it runs on
// (DESIGN.md "The GPU twin": --gpu NAME, else discrete, integrated, CPU).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

namespace igacast::gpu {

class Instance;

// The features the port needs, in the order `igacast devices` lists them. Each is
// enabled explicitly when the logical device is made (Context), except
// timestampComputeAndGraphics, which is a limit the device either has or not.
inline constexpr const char* kNeededFeatures[] = {
    "shaderFloat64",                   // the double path of every kernel twin
    "shaderInt64",                     // 64-bit fragment-list entries (depth bits, face id)
    "fragmentStoresAndAtomics",        // pass 1 appends to fragment lists from fragment shaders
    "vertexPipelineStoresAndAtomics",  // counters written from the hull vertex stage
    "shaderBufferInt64Atomics",        // atomicCompSwap on 64-bit list heads
    "bufferDeviceAddress",             // the fragment pool past one binding's range
    "timestampComputeAndGraphics",     // per-pass times from timestamp queries
};

struct DeviceInfo {
  VkPhysicalDevice handle = VK_NULL_HANDLE;  // not owned; null in synthetic lists (tests)
  uint32_t index = 0;                        // in the loader's enumeration order
  std::string name, driverName, driverInfo;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  uint32_t apiVersion = 0;

  // kNeededFeatures, same order.
  bool has[std::size(kNeededFeatures)] = {};

  // The limits the port works within.
  uint64_t maxStorageBufferRange = 0;  // bytes one storage-buffer binding may span
  uint64_t maxMemoryAllocationSize = 0;
  uint32_t maxPushConstantsSize = 0;
  uint32_t maxComputeWorkGroupInvocations = 0;
  uint32_t maxComputeSharedMemorySize = 0;
  uint32_t subgroupSize = 0;
  float timestampPeriod = 0;  // nanoseconds per timestamp tick
  uint32_t timestampValidBits = 0;
  uint64_t hostVisibleHeapBytes = 0;  // the largest heap with a HOST_VISIBLE|COHERENT type
  bool hostVisibleIsDeviceLocal = false;

  // The first queue family with graphics and compute (lavapipe: one family for all); -1: none.
  int queueFamily = -1;

  // What stops the port from running here: missing features, a Vulkan version
  // below 1.3, no graphics+compute queue, no host-visible coherent memory. Empty: usable.
  std::vector<std::string> missing() const;
  bool usable() const { return missing().empty(); }
};

// Every device the instance sees; GpuError(kNoDeviceMessage) when there is none.
std::vector<DeviceInfo> queryDevices(const Instance& instance);

// "discrete", "integrated", "virtual", "cpu", "other".
const char* typeName(VkPhysicalDeviceType type);
std::string versionText(uint32_t apiVersion);

struct DeviceChoice {
  std::size_t index = 0;  // into the list given
  std::string reason;     // why this one: "name contains 'X'", "first discrete GPU", ...
};

// gpuName non-empty: the first device whose name contains it (GpuError listing the
// names when none does). Otherwise the first discrete GPU, else the first integrated,
// else the first virtual, else the first CPU device, else the first at all; devices
// that have everything the port needs come before those that do not, so a machine
// with an integrated GPU lacking shaderFloat64 still runs on lavapipe. Context then
// refuses a chosen device that is not usable, naming what it lacks.
DeviceChoice chooseDevice(const std::vector<DeviceInfo>& devices, std::string_view gpuName);

}  // namespace igacast::gpu
