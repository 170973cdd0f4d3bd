#include "gpu/devices.h"

#include <fmt/format.h>

#include "gpu/error.h"
#include "gpu/instance.h"

namespace igacast::gpu {

std::vector<std::string> DeviceInfo::missing() const {
  std::vector<std::string> m;
  if (apiVersion < VK_API_VERSION_1_3)
    m.push_back("Vulkan 1.3 (it has " + versionText(apiVersion) + ")");
  for (std::size_t f = 0; f < std::size(kNeededFeatures); ++f)
    if (!has[f]) m.push_back(kNeededFeatures[f]);
  if (queueFamily < 0) m.push_back("a graphics+compute queue with timestamps");
  if (hostVisibleHeapBytes == 0) m.push_back("HOST_VISIBLE|HOST_COHERENT memory");
  return m;
}

const char* typeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return "cpu";
    default:
      return "other";
  }
}

std::string versionText(uint32_t v) {
  return fmt::format("{}.{}.{}", VK_API_VERSION_MAJOR(v), VK_API_VERSION_MINOR(v),
                     VK_API_VERSION_PATCH(v));
}

namespace {

DeviceInfo describe(VkPhysicalDevice pd, uint32_t index) {
  DeviceInfo d;
  d.handle = pd;
  d.index = index;

  VkPhysicalDeviceVulkan11Properties p11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_PROPERTIES};
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  // The 1.1/1.2 property structs may only be chained on a device that reports 1.2+.
  VkPhysicalDeviceProperties base;
  vkGetPhysicalDeviceProperties(pd, &base);
  const bool modern = base.apiVersion >= VK_API_VERSION_1_2;
  if (modern) {
    p11.pNext = &driver;
    props.pNext = &p11;
    vkGetPhysicalDeviceProperties2(pd, &props);
  } else {
    props.properties = base;
  }
  const VkPhysicalDeviceLimits& lim = props.properties.limits;
  d.name = props.properties.deviceName;
  d.type = props.properties.deviceType;
  d.apiVersion = props.properties.apiVersion;
  if (modern) {
    d.driverName = driver.driverName;
    d.driverInfo = driver.driverInfo;
    d.maxMemoryAllocationSize = p11.maxMemoryAllocationSize;
    d.subgroupSize = p11.subgroupSize;
  }
  d.maxStorageBufferRange = lim.maxStorageBufferRange;
  d.maxPushConstantsSize = lim.maxPushConstantsSize;
  d.maxComputeWorkGroupInvocations = lim.maxComputeWorkGroupInvocations;
  d.maxComputeSharedMemorySize = lim.maxComputeSharedMemorySize;
  d.timestampPeriod = lim.timestampPeriod;

  VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceFeatures2 f{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  if (modern) {
    f.pNext = &f12;
    vkGetPhysicalDeviceFeatures2(pd, &f);
  } else {
    vkGetPhysicalDeviceFeatures(pd, &f.features);
  }
  const bool present[] = {f.features.shaderFloat64 == VK_TRUE,
                          f.features.shaderInt64 == VK_TRUE,
                          f.features.fragmentStoresAndAtomics == VK_TRUE,
                          f.features.vertexPipelineStoresAndAtomics == VK_TRUE,
                          f12.shaderBufferInt64Atomics == VK_TRUE,
                          f12.bufferDeviceAddress == VK_TRUE,
                          lim.timestampComputeAndGraphics == VK_TRUE};
  static_assert(std::size(present) == std::size(kNeededFeatures));
  for (std::size_t i = 0; i < std::size(present); ++i) d.has[i] = present[i];

  uint32_t nq = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &nq, nullptr);
  std::vector<VkQueueFamilyProperties> families(nq);
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &nq, families.data());
  const VkQueueFlags want = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (uint32_t q = 0; q < nq; ++q)
    if ((families[q].queueFlags & want) == want && families[q].timestampValidBits > 0) {
      d.queueFamily = static_cast<int>(q);
      d.timestampValidBits = families[q].timestampValidBits;
      break;
    }

  VkPhysicalDeviceMemoryProperties mem;
  vkGetPhysicalDeviceMemoryProperties(pd, &mem);
  const VkMemoryPropertyFlags host =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  for (uint32_t t = 0; t < mem.memoryTypeCount; ++t) {
    const VkMemoryType& mt = mem.memoryTypes[t];
    if ((mt.propertyFlags & host) != host) continue;
    const VkDeviceSize heap = mem.memoryHeaps[mt.heapIndex].size;
    if (heap > d.hostVisibleHeapBytes) {
      d.hostVisibleHeapBytes = heap;
      d.hostVisibleIsDeviceLocal = (mt.propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) != 0;
    }
  }
  return d;
}

int typeRank(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return 3;
    default:
      return 4;
  }
}

}  // namespace

std::vector<DeviceInfo> queryDevices(const Instance& instance) {
  std::vector<DeviceInfo> out;
  const std::vector<VkPhysicalDevice> pds = instance.physicalDevices();
  for (uint32_t i = 0; i < pds.size(); ++i) out.push_back(describe(pds[i], i));
  return out;
}

DeviceChoice chooseDevice(const std::vector<DeviceInfo>& devices, std::string_view gpuName) {
  if (devices.empty()) throw GpuError(kNoDeviceMessage);
  if (!gpuName.empty()) {
    for (std::size_t i = 0; i < devices.size(); ++i)
      if (devices[i].name.find(gpuName) != std::string::npos)
        return {i, fmt::format("its name contains '{}' (--gpu)", gpuName)};
    std::string names;
    for (const auto& d : devices) names += (names.empty() ? "'" : ", '") + d.name + "'";
    throw GpuError(fmt::format("--gpu {}: no Vulkan device's name contains '{}' (devices: {})",
                               gpuName, gpuName, names));
  }
  std::size_t best = 0;
  auto key = [&](std::size_t i) {
    return std::pair{devices[i].usable() ? 0 : 1, typeRank(devices[i].type)};
  };
  for (std::size_t i = 1; i < devices.size(); ++i)
    if (key(i) < key(best)) best = i;
  const DeviceInfo& d = devices[best];
  std::string reason = d.type == VK_PHYSICAL_DEVICE_TYPE_OTHER
                           ? "the first device"
                           : fmt::format("the first {} device", typeName(d.type));
  if (d.usable())
    reason += " with every needed feature";
  else
    reason += " (no device has every needed feature)";
  return {best, reason};
}

}  // namespace igacast::gpu
