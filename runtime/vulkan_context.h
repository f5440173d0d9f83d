// The Vulkan instance, the chosen physical device, a logical device with one
// compute queue and a command pool: everything a compute dispatch needs that
// does not depend on the shader.
#pragma once
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>
#include <vulkan/vulkan.h>

#include "device_object.h"

namespace sdfc::rt {

enum class DevicePreference {
  Auto,  // a real GPU (discrete > integrated > virtual) if present, else a CPU device
  Gpu,   // a real GPU or an error
  Cpu,   // a CPU implementation such as lavapipe
};

// "auto" | "gpu" | "cpu" (as used by --device and SDFC_DEVICE); nullopt otherwise.
std::optional<DevicePreference> parse_device_preference(std::string_view text);

struct ContextOptions {
  // Auto defers to the SDFC_DEVICE environment variable when it is set.
  DevicePreference device = DevicePreference::Auto;
  // SDFC_VALIDATION=1 in the environment forces this on.
  bool validation = false;
  // Presenting to a window: the instance extensions its surface needs (from
  // the window system, e.g. glfwGetRequiredInstanceExtensions) and a function
  // that makes the surface once the instance exists. The context then owns
  // the surface, picks a queue family that computes, draws and presents to
  // it, and enables VK_KHR_swapchain.
  std::vector<std::string> instance_extensions;
  std::function<VkSurfaceKHR(VkInstance)> create_surface;
};

class VulkanContext {
 public:
  // Throws VulkanError when no suitable device exists or a Vulkan call fails
  // (VK_ERROR_LAYER_NOT_PRESENT when validation is asked for but not installed),
  // std::invalid_argument for a bad SDFC_DEVICE value.
  explicit VulkanContext(const ContextOptions& options = {});
  ~VulkanContext();
  // The debug messenger keeps a pointer to this object: neither copyable nor movable.
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_device_; }
  std::uint32_t queue_family() const { return queue_family_; }
  // VK_NULL_HANDLE unless ContextOptions::create_surface was given.
  VkSurfaceKHR surface() const { return surface_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  VkCommandPool command_pool() const { return command_pool_; }
  const VkPhysicalDeviceLimits& limits() const { return properties_.limits; }

  std::string device_name() const { return properties_.deviceName; }
  bool is_cpu() const { return properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU; }
  // Half-precision arithmetic in shaders (VK_KHR_shader_float16_int8's
  // shaderFloat16), enabled when the device has it: `precision fp16` needs it.
  bool supports_float16() const { return float16_; }
  VkPhysicalDeviceType device_type() const { return properties_.deviceType; }
  // "discrete GPU", "integrated GPU", "virtual GPU", "CPU" or "other".
  std::string device_type_name() const;
  // Integrated GPUs and CPU implementations: device memory is system memory.
  bool has_unified_memory() const;
  const VkPhysicalDeviceMemoryProperties& memory_properties() const { return memory_properties_; }
  float timestamp_period() const { return properties_.limits.timestampPeriod; }  // ns per tick
  std::uint32_t timestamp_valid_bits() const { return timestamp_valid_bits_; }   // 0: no timestamps

  // A primary command buffer from the context's pool (resettable), and a fence.
  CommandBuffer allocate_command_buffer() const;
  Fence create_fence(bool signaled = false) const;

  bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }
  // Throws VulkanError naming the device and the missing feature when `spirv`
  // declares a capability this device did not enable (half precision).
  void check_capabilities(std::span<const std::uint32_t> spirv) const;
  // Every warning and error the validation layer (or loader) reported so far,
  // from any thread (a viewer creates pipelines on a background thread).
  std::vector<std::string> validation_messages() const;

  // A memory type allowed by `type_bits` with all `required` flags, preferring
  // one that also has `preferred`; throws VulkanError when there is none.
  std::uint32_t find_memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags required,
                                 VkMemoryPropertyFlags preferred = 0) const;
  // The same, but nullopt instead of throwing when no type has `required`;
  // among those that do, one without any of `avoided` flags wins over one with them.
  std::optional<std::uint32_t> try_find_memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags required,
                                                    VkMemoryPropertyFlags preferred = 0,
                                                    VkMemoryPropertyFlags avoided = 0) const;

 private:
  void create_instance(bool validation, const std::vector<std::string>& extensions);
  void pick_physical_device(DevicePreference preference);
  void create_device();
  void destroy() noexcept;

  static VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(
      VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
      const VkDebugUtilsMessengerCallbackDataEXT* data, void* user_data);

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  std::uint32_t queue_family_ = 0;
  std::uint32_t timestamp_valid_bits_ = 0;
  VkDevice device_ = VK_NULL_HANDLE;
  bool float16_ = false;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  mutable std::mutex messages_mutex_;
  std::vector<std::string> messages_;
};

// Prints what the validation layer reported to stderr; true when there was anything.
bool report_validation(const VulkanContext& context);

}  // namespace sdfc::rt
