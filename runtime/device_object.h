// Move-only owner of one device-level Vulkan handle. Members of this type are
// destroyed in reverse declaration order, and a constructor that throws halfway
// still releases whatever it had already created.
#pragma once
#include <utility>
#include <vulkan/vulkan.h>

namespace sdfc::rt {

template <typename Handle, auto Destroy>  // Destroy: vkDestroyX / vkFreeMemory
class DeviceObject {
 public:
  DeviceObject() = default;
  DeviceObject(VkDevice device, Handle handle) : device_(device), handle_(handle) {}
  ~DeviceObject() { reset(); }

  DeviceObject(DeviceObject&& other) noexcept
      : device_(other.device_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  DeviceObject& operator=(DeviceObject&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = other.device_;
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }

  Handle get() const { return handle_; }
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

  void reset() {
    if (handle_ != VK_NULL_HANDLE) Destroy(device_, std::exchange(handle_, VK_NULL_HANDLE), nullptr);
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  Handle handle_ = VK_NULL_HANDLE;
};

using ShaderModule = DeviceObject<VkShaderModule, vkDestroyShaderModule>;
using DescriptorSetLayout = DeviceObject<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using PipelineLayout = DeviceObject<VkPipelineLayout, vkDestroyPipelineLayout>;
using Pipeline = DeviceObject<VkPipeline, vkDestroyPipeline>;
using DescriptorPool = DeviceObject<VkDescriptorPool, vkDestroyDescriptorPool>;
using QueryPool = DeviceObject<VkQueryPool, vkDestroyQueryPool>;
using Fence = DeviceObject<VkFence, vkDestroyFence>;
using Buffer = DeviceObject<VkBuffer, vkDestroyBuffer>;
using DeviceMemory = DeviceObject<VkDeviceMemory, vkFreeMemory>;

}  // namespace sdfc::rt
