#include "swapchain.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include <fmt/format.h>

#include "vulkan_check.h"
#include "vulkan_context.h"

namespace sdfc::view {
namespace {

constexpr VkMemoryPropertyFlags kHostCoherent =
    VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
constexpr std::uint64_t kNoTimeout = std::numeric_limits<std::uint64_t>::max();

// An 8-bit UNORM format: the picture's bytes are sRGB-encoded already, and the
// overlay's colours are meant as written.
VkSurfaceFormatKHR choose_format(VkPhysicalDevice device, VkSurfaceKHR surface) {
  std::uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(device, surface, &count, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(count);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(device, surface, &count, formats.data()));
  for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM})
    for (const VkSurfaceFormatKHR& f : formats)
      if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
  throw rt::VulkanError("the window offers no B8G8R8A8_UNORM or R8G8B8A8_UNORM format", VK_ERROR_FORMAT_NOT_SUPPORTED);
}

// Mailbox or immediate when offered: an edit shows without waiting for a
// vertical blank. FIFO is always there.
VkPresentModeKHR choose_present_mode(VkPhysicalDevice device, VkSurfaceKHR surface) {
  std::uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(device, surface, &count, nullptr));
  std::vector<VkPresentModeKHR> modes(count);
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(device, surface, &count, modes.data()));
  for (VkPresentModeKHR wanted : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
    if (std::ranges::find(modes, wanted) != modes.end()) return wanted;
  return VK_PRESENT_MODE_FIFO_KHR;
}

VkRenderPass create_render_pass(VkDevice device, VkFormat format) {
  // The picture was copied in (TRANSFER_DST); the overlay draws over it.
  VkAttachmentDescription color{};
  color.format = format;
  color.samples = VK_SAMPLE_COUNT_1_BIT;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.initialLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  color.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  const VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &reference;
  VkSubpassDependency after_copy{};
  after_copy.srcSubpass = VK_SUBPASS_EXTERNAL;
  after_copy.dstSubpass = 0;
  after_copy.srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  after_copy.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  after_copy.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  after_copy.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 1;
  info.pAttachments = &color;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 1;
  info.pDependencies = &after_copy;
  VkRenderPass pass = VK_NULL_HANDLE;
  VK_CHECK(vkCreateRenderPass(device, &info, nullptr, &pass));
  return pass;
}

VkSemaphore create_semaphore(VkDevice device) {
  const VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore semaphore = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSemaphore(device, &info, nullptr, &semaphore));
  return semaphore;
}

}  // namespace

Swapchain::Swapchain(const rt::VulkanContext& context, std::uint32_t width, std::uint32_t height)
    : context_(context) {
  if (context.surface() == VK_NULL_HANDLE) throw std::invalid_argument("the Vulkan context has no surface");
  const VkDevice device = context.device();
  format_ = choose_format(context.physical_device(), context.surface()).format;
  bgra_ = format_ == VK_FORMAT_B8G8R8A8_UNORM;
  render_pass_ = create_render_pass(device, format_);
  acquired_ = create_semaphore(device);

  fence_ = context.create_fence(/*signaled=*/true);  // the first frame has nothing to wait for
  command_buffer_ = context.allocate_command_buffer();

  create(width, height);
}

Swapchain::~Swapchain() {
  const VkDevice device = context_.device();
  vkDeviceWaitIdle(device);  // nothing may still use what is destroyed; a failure here changes nothing
  destroy_swapchain();
  vkDestroySemaphore(device, acquired_, nullptr);
  vkDestroyRenderPass(device, render_pass_, nullptr);
}

void Swapchain::create(std::uint32_t width, std::uint32_t height) {
  const VkDevice device = context_.device();
  VkSurfaceCapabilitiesKHR caps{};
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physical_device(), context_.surface(), &caps));
  if (caps.currentExtent.width != std::numeric_limits<std::uint32_t>::max()) {
    extent_ = caps.currentExtent;
  } else {
    extent_.width = std::clamp(width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent_.height = std::clamp(height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (extent_.width == 0 || extent_.height == 0) return;  // minimized: nothing to draw on
  if ((caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT) == 0)
    throw rt::VulkanError("the window's images cannot be copied to", VK_ERROR_FEATURE_NOT_PRESENT);
  min_image_count_ = std::max(caps.minImageCount + 1, 2u);
  if (caps.maxImageCount > 0) min_image_count_ = std::min(min_image_count_, caps.maxImageCount);

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = context_.surface();
  info.minImageCount = min_image_count_;
  info.imageFormat = format_;
  info.imageColorSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  info.imageExtent = extent_;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  if ((caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR) == 0)
    info.compositeAlpha = VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;
  info.presentMode = choose_present_mode(context_.physical_device(), context_.surface());
  info.clipped = VK_TRUE;
  VK_CHECK(vkCreateSwapchainKHR(device, &info, nullptr, &swapchain_));

  std::uint32_t count = 0;
  VK_CHECK(vkGetSwapchainImagesKHR(device, swapchain_, &count, nullptr));
  images_.resize(count);
  VK_CHECK(vkGetSwapchainImagesKHR(device, swapchain_, &count, images_.data()));
  for (VkImage image : images_) {
    VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view_info.image = image;
    view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view_info.format = format_;
    view_info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(device, &view_info, nullptr, &view));
    views_.push_back(view);
    VkFramebufferCreateInfo fb_info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fb_info.renderPass = render_pass_;
    fb_info.attachmentCount = 1;
    fb_info.pAttachments = &view;
    fb_info.width = extent_.width;
    fb_info.height = extent_.height;
    fb_info.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    VK_CHECK(vkCreateFramebuffer(device, &fb_info, nullptr, &framebuffer));
    framebuffers_.push_back(framebuffer);
    rendered_.push_back(create_semaphore(device));
  }
  staging_ = rt::allocate_buffer(context_, VkDeviceSize{extent_.width} * extent_.height * 4,
                                 VK_BUFFER_USAGE_TRANSFER_SRC_BIT, kHostCoherent);
}

void Swapchain::destroy_swapchain() {
  const VkDevice device = context_.device();
  for (VkFramebuffer fb : framebuffers_) vkDestroyFramebuffer(device, fb, nullptr);
  for (VkImageView view : views_) vkDestroyImageView(device, view, nullptr);
  for (VkSemaphore s : rendered_) vkDestroySemaphore(device, s, nullptr);
  framebuffers_.clear();
  views_.clear();
  rendered_.clear();
  images_.clear();
  if (swapchain_ != VK_NULL_HANDLE) vkDestroySwapchainKHR(device, swapchain_, nullptr);
  swapchain_ = VK_NULL_HANDLE;
  staging_.reset();
}

void Swapchain::recreate(std::uint32_t width, std::uint32_t height) {
  VK_CHECK(vkDeviceWaitIdle(context_.device()));
  destroy_swapchain();
  create(width, height);
}

void Swapchain::fill_staging(const rt::Rgba8Image& picture) {
  auto* out = static_cast<std::uint8_t*>(staging_.mapped);
  const bool same_size = picture.width == extent_.width && picture.height == extent_.height;
  for (std::uint32_t y = 0; y < extent_.height; ++y) {
    const std::uint32_t sy = same_size ? y : std::min(picture.height - 1, y * picture.height / extent_.height);
    for (std::uint32_t x = 0; x < extent_.width; ++x) {
      const std::uint32_t sx = same_size ? x : std::min(picture.width - 1, x * picture.width / extent_.width);
      const std::uint8_t* in = &picture.pixels[(std::size_t{sy} * picture.width + sx) * 4];
      std::uint8_t* px = out + (std::size_t{y} * extent_.width + x) * 4;
      px[0] = in[bgra_ ? 2 : 0];
      px[1] = in[1];
      px[2] = in[bgra_ ? 0 : 2];
      px[3] = 255;
    }
  }
}

bool Swapchain::present(const rt::Rgba8Image& picture, const std::function<void(VkCommandBuffer)>& overlay) {
  if (swapchain_ == VK_NULL_HANDLE || picture.width == 0 || picture.height == 0) return true;  // minimized
  const VkDevice device = context_.device();
  const VkFence fence = fence_.get();
  VK_CHECK(vkWaitForFences(device, 1, &fence, VK_TRUE, kNoTimeout));

  std::uint32_t index = 0;
  const VkResult acquired = vkAcquireNextImageKHR(device, swapchain_, kNoTimeout, acquired_, VK_NULL_HANDLE, &index);
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) return false;
  if (acquired != VK_SUBOPTIMAL_KHR) VK_CHECK(acquired);
  VK_CHECK(vkResetFences(device, 1, &fence));  // only now: a frame that returned early above waits on nothing

  fill_staging(picture);
  const VkCommandBuffer cmd = command_buffer_.get();
  VK_CHECK(vkResetCommandBuffer(cmd, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  VkImageMemoryBarrier to_copy{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  to_copy.srcAccessMask = 0;
  to_copy.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  to_copy.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;  // every pixel is overwritten
  to_copy.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  to_copy.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  to_copy.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  to_copy.image = images_[index];
  to_copy.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr,
                       1, &to_copy);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent_.width, extent_.height, 1};
  vkCmdCopyBufferToImage(cmd, staging_.buffer.get(), images_[index], VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);

  VkRenderPassBeginInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  pass.renderPass = render_pass_;
  pass.framebuffer = framebuffers_[index];
  pass.renderArea.extent = extent_;
  vkCmdBeginRenderPass(cmd, &pass, VK_SUBPASS_CONTENTS_INLINE);
  overlay(cmd);
  vkCmdEndRenderPass(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));

  // The acquire semaphore guards the copy into the image, the first use.
  const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.waitSemaphoreCount = 1;
  submit.pWaitSemaphores = &acquired_;
  submit.pWaitDstStageMask = &wait_stage;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = command_buffer_.address();
  submit.signalSemaphoreCount = 1;
  submit.pSignalSemaphores = &rendered_[index];
  VK_CHECK(vkQueueSubmit(context_.queue(), 1, &submit, fence));

  VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &rendered_[index];
  present.swapchainCount = 1;
  present.pSwapchains = &swapchain_;
  present.pImageIndices = &index;
  const VkResult presented = vkQueuePresentKHR(context_.queue(), &present);
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) return false;
  VK_CHECK(presented);
  return acquired != VK_SUBOPTIMAL_KHR;
}

void Swapchain::submit_once(const std::function<void(VkCommandBuffer)>& record) {
  const VkDevice device = context_.device();
  const VkFence fence = fence_.get();
  VK_CHECK(vkWaitForFences(device, 1, &fence, VK_TRUE, kNoTimeout));
  VK_CHECK(vkResetFences(device, 1, &fence));
  const VkCommandBuffer cmd = command_buffer_.get();
  VK_CHECK(vkResetCommandBuffer(cmd, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  record(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = command_buffer_.address();
  VK_CHECK(vkQueueSubmit(context_.queue(), 1, &submit, fence));
  VK_CHECK(vkWaitForFences(device, 1, &fence, VK_TRUE, kNoTimeout));
}

}  // namespace sdfc::view
