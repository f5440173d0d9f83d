#include "renderer.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "compute_pipeline.h"
#include "interface.h"
#include "vulkan_check.h"
#include "vulkan_context.h"

namespace sdfc::rt {
namespace {

constexpr std::uint32_t kTimestampBegin = 0;
constexpr std::uint32_t kTimestampEnd = 1;
constexpr std::size_t kFloatsPerPixel = 4;  // one vec4 per pixel

std::uint32_t group_count(std::uint32_t pixels, std::uint32_t group_size) {
  return (pixels + group_size - 1) / group_size;
}

}  // namespace

double Frame::median_gpu_ms() const {
  if (gpu_ms.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> sorted = gpu_ms;
  std::ranges::sort(sorted);
  const std::size_t mid = sorted.size() / 2;
  return sorted.size() % 2 == 1 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}

Renderer::Renderer(const VulkanContext& context, const ComputePipeline& pipeline)
    : context_(context), pipeline_(pipeline) {
  const VkDevice device = context.device();

  const VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = 1;
  pool_info.pPoolSizes = &pool_size;
  VkDescriptorPool raw_pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(device, &pool_info, nullptr, &raw_pool));
  descriptor_pool_ = DescriptorPool(device, raw_pool);

  const VkDescriptorSetLayout set_layout = pipeline.descriptor_set_layout();
  VkDescriptorSetAllocateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  set_info.descriptorPool = raw_pool;
  set_info.descriptorSetCount = 1;
  set_info.pSetLayouts = &set_layout;
  VK_CHECK(vkAllocateDescriptorSets(device, &set_info, &descriptor_set_));

  if (context.timestamp_valid_bits() > 0) {
    VkQueryPoolCreateInfo query_info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    query_info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    query_info.queryCount = 2;
    VkQueryPool raw_queries = VK_NULL_HANDLE;
    VK_CHECK(vkCreateQueryPool(device, &query_info, nullptr, &raw_queries));
    query_pool_ = QueryPool(device, raw_queries);
  }

  const VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence raw_fence = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(device, &fence_info, nullptr, &raw_fence));
  fence_ = Fence(device, raw_fence);

  // Last, so that no later step can throw and leave it unfreed.
  VkCommandBufferAllocateInfo command_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  command_info.commandPool = context.command_pool();
  command_info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  command_info.commandBufferCount = 1;
  VK_CHECK(vkAllocateCommandBuffers(device, &command_info, &command_buffer_));
}

Renderer::~Renderer() {
  // Every submission was waited for in render(), so nothing is still in use.
  vkFreeCommandBuffers(context_.device(), context_.command_pool(), 1, &command_buffer_);
}

void Renderer::ensure_output_buffer(VkDeviceSize size) {
  if (size == buffer_size_) return;
  const VkDevice device = context_.device();
  buffer_.reset();
  memory_.reset();
  buffer_size_ = 0;
  mapped_ = nullptr;

  VkBufferCreateInfo buffer_info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  buffer_info.size = size;
  buffer_info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  buffer_info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer raw_buffer = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBuffer(device, &buffer_info, nullptr, &raw_buffer));
  buffer_ = Buffer(device, raw_buffer);

  VkMemoryRequirements requirements{};
  vkGetBufferMemoryRequirements(device, raw_buffer, &requirements);
  VkMemoryAllocateInfo alloc_info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc_info.allocationSize = requirements.size;
  // Coherent: no flush/invalidate needed. Cached when available: the CPU reads
  // every pixel back, and uncached reads of GPU-written memory are slow.
  alloc_info.memoryTypeIndex = context_.find_memory_type(
      requirements.memoryTypeBits,
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
      VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
  VkDeviceMemory raw_memory = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateMemory(device, &alloc_info, nullptr, &raw_memory));
  memory_ = DeviceMemory(device, raw_memory);
  VK_CHECK(vkBindBufferMemory(device, raw_buffer, raw_memory, 0));

  void* mapped = nullptr;  // unmapped implicitly when the memory is freed
  VK_CHECK(vkMapMemory(device, raw_memory, 0, VK_WHOLE_SIZE, 0, &mapped));
  mapped_ = static_cast<const float*>(mapped);

  const VkDescriptorBufferInfo descriptor_buffer{raw_buffer, 0, size};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = descriptor_set_;
  write.dstBinding = iface::kOutputBinding;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  write.pBufferInfo = &descriptor_buffer;
  vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
  buffer_size_ = size;
}

void Renderer::record(std::uint32_t width, std::uint32_t height, std::uint32_t view_mode) {
  const VkCommandBuffer cmd = command_buffer_;
  VK_CHECK(vkResetCommandBuffer(cmd, 0));
  const VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));

  if (query_pool_) {
    vkCmdResetQueryPool(cmd, query_pool_.get(), 0, 2);
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, query_pool_.get(), kTimestampBegin);
  }
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout(), 0, 1,
                          &descriptor_set_, 0, nullptr);
  const iface::PushConstants push{width, height, view_mode, 0};
  vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vkCmdDispatch(cmd, group_count(width, iface::kWorkgroupSizeX),
                group_count(height, iface::kWorkgroupSizeY), 1);
  if (query_pool_)
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, query_pool_.get(), kTimestampEnd);

  // Make the shader's writes visible to the host reads after the fence wait.
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                       &barrier, 0, nullptr, 0, nullptr);
  VK_CHECK(vkEndCommandBuffer(cmd));
}

double Renderer::read_gpu_ms() const {
  std::uint64_t ticks[2] = {};
  VK_CHECK(vkGetQueryPoolResults(context_.device(), query_pool_.get(), 0, 2, sizeof(ticks), ticks,
                                 sizeof(ticks[0]), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  // Only the low timestampValidBits bits count; masking the difference also
  // handles a counter that wrapped between the two timestamps.
  const std::uint32_t bits = context_.timestamp_valid_bits();
  const std::uint64_t mask = bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
  const std::uint64_t elapsed = (ticks[kTimestampEnd] - ticks[kTimestampBegin]) & mask;
  return static_cast<double>(elapsed) * context_.timestamp_period() / 1e6;
}

Frame Renderer::render(std::uint32_t width, std::uint32_t height, std::uint32_t view_mode, int frames) {
  if (width == 0 || height == 0)
    throw std::invalid_argument(fmt::format("image size must be positive (got {}x{})", width, height));
  if (frames < 1) throw std::invalid_argument(fmt::format("frame count must be at least 1 (got {})", frames));
  const VkPhysicalDeviceLimits& limits = context_.limits();
  const std::uint64_t bytes = std::uint64_t{width} * height * kFloatsPerPixel * sizeof(float);
  if (bytes > limits.maxStorageBufferRange)
    throw std::invalid_argument(fmt::format("{}x{} needs a {} byte output buffer; {} allows at most {}",
                                            width, height, bytes, context_.device_name(),
                                            limits.maxStorageBufferRange));
  if (group_count(width, iface::kWorkgroupSizeX) > limits.maxComputeWorkGroupCount[0] ||
      group_count(height, iface::kWorkgroupSizeY) > limits.maxComputeWorkGroupCount[1])
    throw std::invalid_argument(
        fmt::format("{}x{} exceeds the device's workgroup count limits", width, height));

  ensure_output_buffer(bytes);
  record(width, height, view_mode);

  Frame frame{width, height, {}, {}};
  const VkFence fence = fence_.get();
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &command_buffer_;
  for (int i = 0; i < frames; ++i) {
    VK_CHECK(vkResetFences(context_.device(), 1, &fence));
    VK_CHECK(vkQueueSubmit(context_.queue(), 1, &submit, fence));
    VK_CHECK(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE,
                             std::numeric_limits<std::uint64_t>::max()));
    if (query_pool_) frame.gpu_ms.push_back(read_gpu_ms());
  }

  frame.pixels.assign(mapped_, mapped_ + std::size_t{width} * height * kFloatsPerPixel);
  return frame;
}

}  // namespace sdfc::rt
