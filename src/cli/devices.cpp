// igacast devices: every Vulkan device the loader sees, the features the GPU twin
// needs (yes/no each), the limits it works within, and which device --device vulkan
// would run on. No device at all: GpuError's one message, exit 2 (main prints it).
#include <cstdio>

#include <fmt/format.h>

#include "cli/commands.h"
#include "gpu/devices.h"
#include "gpu/error.h"
#include "gpu/instance.h"

namespace igacast::cli {

namespace {

std::string mib(uint64_t bytes) {
  return fmt::format("{} MiB", bytes / (1024 * 1024));
}

void printDevice(const gpu::DeviceInfo& d, bool chosen) {
  fmt::print("{} {}: {}\n", chosen ? "*" : " ", d.index, d.name);
  fmt::print("    type                            {}\n", gpu::typeName(d.type));
  fmt::print("    Vulkan                          {}\n", gpu::versionText(d.apiVersion));
  if (!d.driverName.empty())
    fmt::print("    driver                          {} ({})\n", d.driverName, d.driverInfo);
  for (std::size_t f = 0; f < std::size(gpu::kNeededFeatures); ++f)
    fmt::print("    {:<31} {}\n", gpu::kNeededFeatures[f], d.has[f] ? "yes" : "no");
  fmt::print("    maxStorageBufferRange           {} (one binding)\n",
             mib(d.maxStorageBufferRange));
  fmt::print("    maxMemoryAllocationSize         {}\n", mib(d.maxMemoryAllocationSize));
  fmt::print("    host-visible coherent heap      {}{}\n", mib(d.hostVisibleHeapBytes),
             d.hostVisibleIsDeviceLocal ? " (device-local: no staging)" : "");
  fmt::print("    maxPushConstantsSize            {} bytes\n", d.maxPushConstantsSize);
  fmt::print("    maxComputeWorkGroupInvocations  {}\n", d.maxComputeWorkGroupInvocations);
  fmt::print("    maxComputeSharedMemorySize      {} KiB\n", d.maxComputeSharedMemorySize / 1024);
  fmt::print("    subgroupSize                    {}\n", d.subgroupSize);
  fmt::print("    timestampPeriod                 {} ns ({} valid bits)\n", d.timestampPeriod,
             d.timestampValidBits);
  const auto missing = d.missing();
  if (missing.empty()) {
    fmt::print("    usable                          yes\n");
  } else {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    fmt::print("    usable                          no: lacks {}\n", list);
  }
}

}  // namespace

int runDevices(const DevicesOptions& o) {
  // Validation only where IGACAST_VK_VALIDATION=1 asks; then its messages go to stderr.
  gpu::Instance instance;
  if (instance.log()) instance.log()->echo = true;
  const std::vector<gpu::DeviceInfo> devices = gpu::queryDevices(instance);
  const gpu::DeviceChoice choice = gpu::chooseDevice(devices, o.gpu);
  fmt::print("Vulkan loader {}, {} device{}\n", gpu::versionText(instance.loaderVersion()),
             devices.size(), devices.size() == 1 ? "" : "s");
  for (const auto& d : devices) printDevice(d, d.index == devices[choice.index].index);
  const gpu::DeviceInfo& c = devices[choice.index];
  fmt::print("chosen: {} ({}): {}{}\n", c.index, c.name, choice.reason,
             c.usable() ? "" : "; --device vulkan would fail on it");
  std::fflush(stdout);
  return 0;
}

}  // namespace igacast::cli
