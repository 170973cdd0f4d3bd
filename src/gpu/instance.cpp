#include "gpu/instance.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>

#include "gpu/devices.h"
#include "gpu/error.h"

namespace igacast::gpu {

bool validationFromEnvironment() {
  const char* v = std::getenv("IGACAST_VK_VALIDATION");
  return v != nullptr && std::strcmp(v, "1") == 0;
}

bool validationLayerAvailable() {
  uint32_t n = 0;
  if (vkEnumerateInstanceLayerProperties(&n, nullptr) != VK_SUCCESS) return false;
  std::vector<VkLayerProperties> layers(n);
  if (vkEnumerateInstanceLayerProperties(&n, layers.data()) != VK_SUCCESS) return false;
  for (const auto& l : layers)
    if (std::strcmp(l.layerName, kValidationLayer) == 0) return true;
  return false;
}

void ValidationLog::add(ValidationMessage m) {
  std::lock_guard lock(mutex_);
  if (echo) std::fprintf(stderr, "vulkan %s: %s\n", m.error ? "error" : "warning", m.text.c_str());
  (m.error ? errors_ : warnings_) += 1;
  messages_.push_back(std::move(m));
}

std::size_t ValidationLog::errors() const {
  std::lock_guard lock(mutex_);
  return errors_;
}

std::size_t ValidationLog::warnings() const {
  std::lock_guard lock(mutex_);
  return warnings_;
}

std::vector<ValidationMessage> ValidationLog::messages() const {
  std::lock_guard lock(mutex_);
  return messages_;
}

std::string ValidationLog::text() const {
  std::string s;
  for (const auto& m : messages())
    s += fmt::format("{} [{}] {}\n", m.error ? "error" : "warning", m.id, m.text);
  return s;
}

namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                         VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data,
                                         void* user) {
  auto* log = static_cast<ValidationLog*>(user);
  ValidationMessage m;
  m.error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
  m.id = data->pMessageIdName ? data->pMessageIdName : "";
  m.text = data->pMessage ? data->pMessage : "";
  log->add(std::move(m));
  return VK_FALSE;  // the spec: applications must return false
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(ValidationLog* log) {
  VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = onMessage;
  info.pUserData = log;
  return info;
}

}  // namespace

Instance::Instance(InstanceOptions options) : validation_(options.validation) {
  // vkEnumerateInstanceVersion is 1.1; a 1.0 loader does not export it.
  loaderVersion_ = VK_API_VERSION_1_0;
  if (vkEnumerateInstanceVersion(&loaderVersion_) != VK_SUCCESS)
    loaderVersion_ = VK_API_VERSION_1_0;
  if (loaderVersion_ < VK_API_VERSION_1_3)
    throw GpuError(fmt::format("the Vulkan loader is version {}; the GPU twin needs 1.3",
                               versionText(loaderVersion_)));
  if (validation_) {
    if (!validationLayerAvailable())
      throw GpuError(
          fmt::format("Vulkan validation was requested but {} is not installed (install "
                      "vulkan-validationlayers, or unset IGACAST_VK_VALIDATION)",
                      kValidationLayer));
    log_ = options.log ? options.log : std::make_shared<ValidationLog>();
  }

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "igacast";
  app.applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
  app.pEngineName = "igacast";
  app.apiVersion = VK_API_VERSION_1_3;

  std::vector<const char*> layers, extensions;
  // Chained into the instance's create info, the messenger also hears what
  // vkCreateInstance and vkDestroyInstance say; the validation features ride the same chain.
  VkDebugUtilsMessengerCreateInfoEXT chained = messengerInfo(log_.get());
  const VkValidationFeatureEnableEXT syncEnable =
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  if (validation_) {
    layers.push_back(kValidationLayer);
    // The validation layer implements both extensions itself.
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    if (options.synchronizationValidation) {
      features.enabledValidationFeatureCount = 1;
      features.pEnabledValidationFeatures = &syncEnable;
      chained.pNext = &features;
    }
    info.pNext = &chained;
  }
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();

  const VkResult r = vkCreateInstance(&info, nullptr, &instance_);
  if (r == VK_ERROR_OUT_OF_HOST_MEMORY || r == VK_ERROR_LAYER_NOT_PRESENT ||
      r == VK_ERROR_EXTENSION_NOT_PRESENT)
    vkCheck(r, "vkCreateInstance");
  // Anything else (INCOMPATIBLE_DRIVER above all) means no driver the loader could use.
  if (r != VK_SUCCESS) throw GpuError(kNoDeviceMessage);

  if (validation_) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    setObjectName_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
    VkDebugUtilsMessengerCreateInfoEXT mi = messengerInfo(log_.get());
    const VkResult mr =
        create ? create(instance_, &mi, nullptr, &messenger_) : VK_ERROR_EXTENSION_NOT_PRESENT;
    if (mr != VK_SUCCESS) {
      vkDestroyInstance(instance_, nullptr);
      vkCheck(mr, "vkCreateDebugUtilsMessengerEXT");
    }
  }
}

Instance::~Instance() {
  if (messenger_ != VK_NULL_HANDLE) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
  }
  vkDestroyInstance(instance_, nullptr);
}

std::vector<VkPhysicalDevice> Instance::physicalDevices() const {
  uint32_t n = 0;
  const VkResult r = vkEnumeratePhysicalDevices(instance_, &n, nullptr);
  if (r == VK_ERROR_INITIALIZATION_FAILED || (r == VK_SUCCESS && n == 0))
    throw GpuError(kNoDeviceMessage);
  vkCheck(r, "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> devices(n);
  vkCheck(vkEnumeratePhysicalDevices(instance_, &n, devices.data()), "vkEnumeratePhysicalDevices");
  devices.resize(n);
  if (devices.empty()) throw GpuError(kNoDeviceMessage);
  return devices;
}

void Instance::setName(VkDevice device, VkObjectType type, uint64_t handle,
                       const std::string& name) const {
  if (setObjectName_ == nullptr || name.empty()) return;
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name.c_str();
  setObjectName_(device, &info);
}

}  // namespace igacast::gpu
