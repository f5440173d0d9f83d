#include "vulkan_context.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#include "keep_libraries_loaded.h"
#include "spirv_file.h"
#include "vulkan_check.h"

namespace sdfc::rt {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

// The environment only refines an Auto request; an explicit choice always wins.
DevicePreference resolve_preference(DevicePreference requested) {
  if (requested != DevicePreference::Auto) return requested;
  const char* env = std::getenv("SDFC_DEVICE");
  if (env == nullptr || *env == '\0') return requested;
  if (auto preference = parse_device_preference(env)) return *preference;
  throw std::invalid_argument(fmt::format("SDFC_DEVICE must be auto, gpu or cpu (got '{}')", env));
}

bool validation_forced_by_env() {
  const char* env = std::getenv("SDFC_VALIDATION");
  return env != nullptr && std::string_view(env) == "1";
}

bool validation_layer_available() {
  std::uint32_t count = 0;
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
  std::vector<VkLayerProperties> layers(count);
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
  return std::ranges::any_of(layers, [](const VkLayerProperties& layer) {
    return std::string_view(layer.layerName) == kValidationLayer;
  });
}

// Higher is better for Auto/Gpu; 0 means "not a real GPU".
int gpu_rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 1;
    default: return 0;
  }
}

struct QueueChoice {
  std::uint32_t family;
  std::uint32_t timestamp_valid_bits;  // 0: this family cannot write timestamps
};

// The first compute-capable queue family, preferring one that supports
// timestamps. With a surface, only a family that also draws (the overlay) and
// presents to it.
std::optional<QueueChoice> compute_queue_family(VkPhysicalDevice device, VkSurfaceKHR surface) {
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  std::optional<QueueChoice> best;
  for (std::uint32_t i = 0; i < count; ++i) {
    if ((families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) == 0) continue;
    if (surface != VK_NULL_HANDLE) {
      VkBool32 presents = VK_FALSE;
      VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(device, i, surface, &presents));
      if (!presents || (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) == 0) continue;
    }
    if (!best || (best->timestamp_valid_bits == 0 && families[i].timestampValidBits > 0))
      best = QueueChoice{i, families[i].timestampValidBits};
  }
  return best;
}

struct Candidate {
  VkPhysicalDevice device;
  VkPhysicalDeviceProperties properties;
  QueueChoice queue;
};

// Every physical device with a compute queue (that presents to `surface`, when given).
std::vector<Candidate> compute_devices(VkInstance instance, VkSurfaceKHR surface) {
  std::uint32_t count = 0;
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
  std::vector<Candidate> candidates;
  for (VkPhysicalDevice device : devices) {
    const std::optional<QueueChoice> queue = compute_queue_family(device, surface);
    if (!queue) continue;
    Candidate candidate{device, {}, *queue};
    vkGetPhysicalDeviceProperties(device, &candidate.properties);
    candidates.push_back(candidate);
  }
  return candidates;
}

std::string describe(const std::vector<Candidate>& candidates) {
  if (candidates.empty()) return "none";
  std::string text;
  for (const Candidate& c : candidates) {
    if (!text.empty()) text += ", ";
    text += fmt::format("{}{}", c.properties.deviceName,
                        c.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU ? " (cpu)" : "");
  }
  return text;
}

}  // namespace

std::optional<DevicePreference> parse_device_preference(std::string_view text) {
  if (text == "auto") return DevicePreference::Auto;
  if (text == "gpu") return DevicePreference::Gpu;
  if (text == "cpu") return DevicePreference::Cpu;
  return std::nullopt;
}

VulkanContext::VulkanContext(const ContextOptions& options) {
  const DevicePreference preference = resolve_preference(options.device);
  // A constructor that throws runs no destructor: release what exists so far.
  try {
    create_instance(options.validation || validation_forced_by_env(), options.instance_extensions);
    if (options.create_surface) {
      surface_ = options.create_surface(instance_);
      if (surface_ == VK_NULL_HANDLE)
        throw VulkanError("the window system could not make a Vulkan surface", VK_ERROR_INITIALIZATION_FAILED);
    }
    pick_physical_device(preference);
    create_device();
  } catch (...) {
    destroy();
    throw;
  }
}

VulkanContext::~VulkanContext() { destroy(); }

void VulkanContext::destroy() noexcept {
  if (command_pool_ != VK_NULL_HANDLE) vkDestroyCommandPool(device_, command_pool_, nullptr);
  if (device_ != VK_NULL_HANDLE) vkDestroyDevice(device_, nullptr);
  if (surface_ != VK_NULL_HANDLE) vkDestroySurfaceKHR(instance_, surface_, nullptr);
  if (messenger_ != VK_NULL_HANDLE) {
    auto destroy_messenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    destroy_messenger(instance_, messenger_, nullptr);
  }
  if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
  command_pool_ = VK_NULL_HANDLE;
  device_ = VK_NULL_HANDLE;
  surface_ = VK_NULL_HANDLE;
  messenger_ = VK_NULL_HANDLE;
  instance_ = VK_NULL_HANDLE;
}

VKAPI_ATTR VkBool32 VKAPI_CALL VulkanContext::on_debug_message(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT /*types*/,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user_data) {
  // Vulkan calls this synchronously on the thread making the offending call,
  // which may be a viewer's compile thread: hence the lock.
  auto* context = static_cast<VulkanContext*>(user_data);
  const char* level = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning";
  const std::lock_guard lock(context->messages_mutex_);
  context->messages_.push_back(fmt::format("[{}] {}", level, data->pMessage));
  return VK_FALSE;  // never abort the call that triggered the message
}

std::vector<std::string> VulkanContext::validation_messages() const {
  const std::lock_guard lock(messages_mutex_);
  return messages_;
}

void VulkanContext::create_instance(bool validation, const std::vector<std::string>& wanted_extensions) {
  if (validation && !validation_layer_available())
    throw VulkanError(fmt::format("validation requested but {} is not installed", kValidationLayer),
                      VK_ERROR_LAYER_NOT_PRESENT);

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "sdfr";
  app.pEngineName = "sdfc";
  app.apiVersion = VK_API_VERSION_1_1;

  VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = &VulkanContext::on_debug_message;
  messenger_info.pUserData = this;

  const char* layers[] = {kValidationLayer};
  std::vector<const char*> extensions;
  for (const std::string& name : wanted_extensions) extensions.push_back(name.c_str());
  if (validation) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  if (validation) {
    info.pNext = &messenger_info;  // also covers vkCreateInstance/vkDestroyInstance themselves
    info.enabledLayerCount = 1;
    info.ppEnabledLayerNames = layers;
  }
  if (VkResult created = vkCreateInstance(&info, nullptr, &instance_); created == VK_ERROR_INCOMPATIBLE_DRIVER)
    throw VulkanError("no Vulkan driver is installed, or none offers Vulkan 1.1 (on Debian: apt install mesa-vulkan-drivers "
                      "for lavapipe, or the GPU vendor's driver)",
                      created);
  else
    VK_CHECK(created);
  // The instance has loaded the driver and the layers: keep them for LeakSanitizer.
  keep_loaded_libraries_resident();

  if (validation) {
    auto create_messenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (create_messenger == nullptr)
      throw VulkanError("vkCreateDebugUtilsMessengerEXT is not available", VK_ERROR_EXTENSION_NOT_PRESENT);
    VK_CHECK(create_messenger(instance_, &messenger_info, nullptr, &messenger_));
  }
}

void VulkanContext::pick_physical_device(DevicePreference preference) {
  const std::vector<Candidate> candidates = compute_devices(instance_, surface_);
  const Candidate* chosen = nullptr;
  auto best_gpu = std::ranges::max_element(candidates, {}, [](const Candidate& c) {
    return gpu_rank(c.properties.deviceType);
  });
  if (preference != DevicePreference::Cpu && best_gpu != candidates.end() &&
      gpu_rank(best_gpu->properties.deviceType) > 0)
    chosen = &*best_gpu;
  if (chosen == nullptr && preference != DevicePreference::Gpu) {
    auto cpu = std::ranges::find(candidates, VK_PHYSICAL_DEVICE_TYPE_CPU,
                                 [](const Candidate& c) { return c.properties.deviceType; });
    if (cpu != candidates.end()) chosen = &*cpu;
  }
  if (chosen == nullptr) {
    const char* wanted = preference == DevicePreference::Gpu   ? "GPU"
                         : preference == DevicePreference::Cpu ? "CPU"
                                                               : "GPU or CPU";
    throw VulkanError(fmt::format("no {} Vulkan device with a compute queue (devices found: {})",
                                  wanted, describe(candidates)),
                      VK_ERROR_INITIALIZATION_FAILED);
  }
  physical_device_ = chosen->device;
  properties_ = chosen->properties;
  vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_properties_);
  queue_family_ = chosen->queue.family;
  timestamp_valid_bits_ = chosen->queue.timestamp_valid_bits;
}

void VulkanContext::create_device() {
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;

  std::vector<const char*> extensions;
  if (surface_ != VK_NULL_HANDLE) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  // Half precision where the device has it (Vulkan 1.1 needs the extension).
  std::uint32_t count = 0;
  VK_CHECK(vkEnumerateDeviceExtensionProperties(physical_device_, nullptr, &count, nullptr));
  std::vector<VkExtensionProperties> available(count);
  VK_CHECK(vkEnumerateDeviceExtensionProperties(physical_device_, nullptr, &count, available.data()));
  VkPhysicalDeviceShaderFloat16Int8FeaturesKHR float16{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES_KHR};
  if (std::ranges::any_of(available, [](const VkExtensionProperties& e) {
        return std::string_view(e.extensionName) == VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME;
      })) {
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    features.pNext = &float16;
    vkGetPhysicalDeviceFeatures2(physical_device_, &features);
    float16_ = float16.shaderFloat16 == VK_TRUE;
  }
  VkPhysicalDeviceShaderFloat16Int8FeaturesKHR enabled{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES_KHR};
  enabled.shaderFloat16 = VK_TRUE;
  if (float16_) extensions.push_back(VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME);
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.pNext = float16_ ? &enabled : nullptr;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue_info;
  info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VK_CHECK(vkCreateDevice(physical_device_, &info, nullptr, &device_));
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;  // re-recorded per render
  pool_info.queueFamilyIndex = queue_family_;
  VK_CHECK(vkCreateCommandPool(device_, &pool_info, nullptr, &command_pool_));
}

void VulkanContext::check_capabilities(std::span<const std::uint32_t> spirv) const {
  if (declares_capability(spirv, kCapabilityFloat16) && !float16_)
    throw VulkanError(fmt::format("the shader computes in half precision ('precision fp16'), but the device '{}' does not "
                                  "support shaderFloat16; compile it with 'precision fp32'",
                                  device_name()),
                      VK_ERROR_FEATURE_NOT_PRESENT);
}

CommandBuffer VulkanContext::allocate_command_buffer() const {
  VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  info.commandPool = command_pool_;
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  VkCommandBuffer handle = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device_, &info, &handle));
  return CommandBuffer(device_, command_pool_, handle);
}

Fence VulkanContext::create_fence(bool signaled) const {
  VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  if (signaled) info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VkFence handle = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(device_, &info, nullptr, &handle));
  return Fence(device_, handle);
}

std::string VulkanContext::device_type_name() const {
  switch (properties_.deviceType) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
  }
}

bool VulkanContext::has_unified_memory() const {
  return properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU ||
         properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
}

std::optional<std::uint32_t> VulkanContext::try_find_memory_type(std::uint32_t type_bits,
                                                                  VkMemoryPropertyFlags required,
                                                                  VkMemoryPropertyFlags preferred,
                                                                  VkMemoryPropertyFlags avoided) const {
  // Best first: preferred without avoided, then without avoided, then preferred, then any.
  std::optional<std::uint32_t> best;
  int best_score = -1;
  for (std::uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i) {
    const VkMemoryPropertyFlags flags = memory_properties_.memoryTypes[i].propertyFlags;
    if ((type_bits & (1u << i)) == 0 || (flags & required) != required) continue;
    const int score = ((flags & avoided) == 0 ? 2 : 0) + ((flags & preferred) == preferred ? 1 : 0);
    if (score > best_score) best = i, best_score = score;
  }
  return best;
}

std::uint32_t VulkanContext::find_memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags required,
                                              VkMemoryPropertyFlags preferred) const {
  if (auto type = try_find_memory_type(type_bits, required, preferred)) return *type;
  throw VulkanError(fmt::format("no memory type with property flags {:#x}", required),
                    VK_ERROR_OUT_OF_DEVICE_MEMORY);
}

bool report_validation(const VulkanContext& context) {
  const std::vector<std::string> messages = context.validation_messages();
  if (!context.validation_enabled() || messages.empty()) return false;
  fmt::print(stderr, "{} validation message(s):\n", messages.size());
  for (const std::string& message : messages) fmt::print(stderr, "  {}\n", message);
  return true;
}

}  // namespace sdfc::rt
