// Puts finished frames on the window: a swapchain over the context's surface,
// and per frame a copy of the 8-bit picture into the acquired image, then a
// render pass in which the overlay draws on top, then present. One frame in
// flight: the viewer's frame is already waited for when it is shown.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>
#include <vulkan/vulkan.h>

#include "device_object.h"
#include "image_output.h"
#include "renderer.h"

namespace sdfc::rt {
class VulkanContext;
}

namespace sdfc::view {

class Swapchain {
 public:
  // The context must have been made with a surface (ContextOptions::create_surface).
  Swapchain(const rt::VulkanContext& context, std::uint32_t width, std::uint32_t height);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  VkExtent2D extent() const { return extent_; }
  VkRenderPass render_pass() const { return render_pass_; }
  std::uint32_t image_count() const { return static_cast<std::uint32_t>(images_.size()); }
  std::uint32_t min_image_count() const { return min_image_count_; }
  VkFormat format() const { return format_; }

  // Rebuilds the swapchain for a new window size (after a resize or when
  // presenting reported it out of date).
  void recreate(std::uint32_t width, std::uint32_t height);

  // Shows `picture` (extent-sized; other sizes are scaled to it, nearest
  // pixel), with `overlay` recording its draws inside the render pass.
  // Returns false when the swapchain was out of date: recreate() and draw again.
  bool present(const rt::Rgba8Image& picture, const std::function<void(VkCommandBuffer)>& overlay);

  // Runs `record` in a one-time command buffer and waits (e.g. the overlay's font upload).
  void submit_once(const std::function<void(VkCommandBuffer)>& record);

 private:
  void create(std::uint32_t width, std::uint32_t height);
  void destroy_swapchain();
  void fill_staging(const rt::Rgba8Image& picture);

  const rt::VulkanContext& context_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  bool bgra_ = false;  // the swapchain's bytes are B, G, R, A
  VkExtent2D extent_{};
  std::uint32_t min_image_count_ = 2;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  std::vector<VkFramebuffer> framebuffers_;
  std::vector<VkSemaphore> rendered_;  // per image: the present waits on it
  VkRenderPass render_pass_ = VK_NULL_HANDLE;
  VkSemaphore acquired_ = VK_NULL_HANDLE;
  rt::Fence fence_;
  rt::CommandBuffer command_buffer_;
  rt::BufferAllocation staging_;
};

}  // namespace sdfc::view
