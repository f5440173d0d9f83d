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

// Move-only owner of one primary command buffer from a pool.
class CommandBuffer {
 public:
  CommandBuffer() = default;
  CommandBuffer(VkDevice device, VkCommandPool pool, VkCommandBuffer handle)
      : device_(device), pool_(pool), handle_(handle) {}
  ~CommandBuffer() { reset(); }

  CommandBuffer(CommandBuffer&& other) noexcept
      : device_(other.device_), pool_(other.pool_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  CommandBuffer& operator=(CommandBuffer&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = other.device_;
      pool_ = other.pool_;
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }

  VkCommandBuffer get() const { return handle_; }
  const VkCommandBuffer* address() const { return &handle_; }
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

  void reset() {
    if (handle_ != VK_NULL_HANDLE) {
      const VkCommandBuffer handle = std::exchange(handle_, VK_NULL_HANDLE);
      vkFreeCommandBuffers(device_, pool_, 1, &handle);
    }
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer handle_ = VK_NULL_HANDLE;
};

}  // namespace sdfc::rt
