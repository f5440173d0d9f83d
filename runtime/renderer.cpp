#include "renderer.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "compute_pipeline.h"
#include "interface.h"
#include "timing_stats.h"
#include "vulkan_check.h"
#include "vulkan_context.h"

namespace sdfc::rt {
namespace {

constexpr std::uint32_t kTimestampBegin = 0;
constexpr std::uint32_t kTimestampEnd = 1;
constexpr std::size_t kFloatsPerPixel = 4;  // one vec4 per pixel
// The counters before the pixels (interface.h), zeroed before every dispatch.
constexpr VkDeviceSize kHeaderBytes = iface::kOutputHeaderWords * sizeof(std::uint32_t);
static_assert(kHeaderBytes % 16 == 0, "std430 places the vec4 pixels at the next 16-byte boundary");

std::uint32_t group_count(std::uint32_t pixels, std::uint32_t group_size) {
  return (pixels + group_size - 1) / group_size;
}

}  // namespace

double Frame::median_gpu_ms() const { return quantile(gpu_ms, 0.5); }  // NaN when empty

// A buffer of `size` bytes in memory with the `required` flags (see
// VulkanContext::try_find_memory_type for `preferred` and `avoided`), mapped
// when host-visible.
BufferAllocation allocate_buffer(const VulkanContext& context, VkDeviceSize size, VkBufferUsageFlags usage,
                                 VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred,
                                 VkMemoryPropertyFlags avoided) {
  const VkDevice device = context.device();
  BufferAllocation allocation;
  VkBufferCreateInfo buffer_info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  buffer_info.size = size;
  buffer_info.usage = usage;
  buffer_info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer raw_buffer = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBuffer(device, &buffer_info, nullptr, &raw_buffer));
  allocation.buffer = Buffer(device, raw_buffer);

  VkMemoryRequirements requirements{};
  vkGetBufferMemoryRequirements(device, raw_buffer, &requirements);
  const std::optional<std::uint32_t> type =
      context.try_find_memory_type(requirements.memoryTypeBits, required, preferred, avoided);
  if (!type)
    throw VulkanError(fmt::format("no memory type with property flags {:#x} for a {} byte buffer", required, size),
                      VK_ERROR_OUT_OF_DEVICE_MEMORY);
  VkMemoryAllocateInfo alloc_info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc_info.allocationSize = requirements.size;
  alloc_info.memoryTypeIndex = *type;
  VkDeviceMemory raw_memory = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateMemory(device, &alloc_info, nullptr, &raw_memory));
  allocation.memory = DeviceMemory(device, raw_memory);
  VK_CHECK(vkBindBufferMemory(device, raw_buffer, raw_memory, 0));

  const VkMemoryPropertyFlags flags = context.memory_properties().memoryTypes[*type].propertyFlags;
  if ((flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) != 0)  // unmapped implicitly when the memory is freed
    VK_CHECK(vkMapMemory(device, raw_memory, 0, VK_WHOLE_SIZE, 0, &allocation.mapped));
  allocation.size = size;
  return allocation;
}

namespace {

constexpr VkMemoryPropertyFlags kHostCoherent =
    VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

// Whether some memory type is device-local, host-visible and coherent.
bool has_host_visible_device_memory(const VulkanContext& context) {
  const VkPhysicalDeviceMemoryProperties& memory = context.memory_properties();
  for (std::uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
    const VkMemoryPropertyFlags flags = memory.memoryTypes[i].propertyFlags;
    if ((flags & (kHostCoherent | VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)) ==
        (kHostCoherent | VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT))
      return true;
  }
  return false;
}

void write_descriptor(VkDevice device, VkDescriptorSet set, std::uint32_t binding, VkBuffer buffer,
                      VkDeviceSize size) {
  const VkDescriptorBufferInfo descriptor_buffer{buffer, 0, size};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  write.pBufferInfo = &descriptor_buffer;
  vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

VkBufferMemoryBarrier buffer_barrier(VkBuffer buffer, VkAccessFlags src, VkAccessFlags dst) {
  VkBufferMemoryBarrier barrier{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
  barrier.srcAccessMask = src;
  barrier.dstAccessMask = dst;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.buffer = buffer;
  barrier.offset = 0;
  barrier.size = VK_WHOLE_SIZE;
  return barrier;
}

}  // namespace

Renderer::Renderer(const VulkanContext& context, const ComputePipeline& pipeline,
                   std::span<const std::byte> scene_buffer, OutputMemory output)
    : context_(context), pipeline_(pipeline) {
  if (pipeline.has_scene_binding() && scene_buffer.empty())
    throw std::invalid_argument("the pipeline has a scene binding but no scene buffer was given");
  if (!pipeline.has_scene_binding() && !scene_buffer.empty())
    throw std::invalid_argument("a scene buffer was given but the pipeline has no scene binding");
  if (scene_buffer.size() > context.limits().maxStorageBufferRange)
    throw std::invalid_argument(fmt::format("the {} byte scene buffer exceeds {}'s limit of {} bytes",
                                            scene_buffer.size(), context.device_name(),
                                            context.limits().maxStorageBufferRange));
  staged_ = output == OutputMemory::Staged ||
            (output == OutputMemory::Auto &&
             !(context.has_unified_memory() && has_host_visible_device_memory(context)));
  const VkDevice device = context.device();

  const VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                       pipeline.has_scene_binding() ? 2u : 1u};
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

  fence_ = context.create_fence();
  command_buffer_ = context.allocate_command_buffer();

  if (!scene_buffer.empty()) upload_scene(scene_buffer);
}

void Renderer::submit_and_wait() {
  const VkFence fence = fence_.get();
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = command_buffer_.address();
  VK_CHECK(vkResetFences(context_.device(), 1, &fence));
  VK_CHECK(vkQueueSubmit(context_.queue(), 1, &submit, fence));
  try {
    VK_CHECK(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, std::numeric_limits<std::uint64_t>::max()));
  } catch (const VulkanError&) {
    // The error unwinds through destructors: nothing may be destroyed while
    // the work may still run (on a lost device this returns at once).
    vkDeviceWaitIdle(context_.device());
    throw;
  }
}

void Renderer::upload_scene(std::span<const std::byte> scene) {
  const VkDeviceSize size = scene.size();
  if (!staged_) {
    // Device memory is host memory: write it in place (coherent, so no flush;
    // vkQueueSubmit makes host writes before it visible to the device).
    scene_ = allocate_buffer(context_, size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, kHostCoherent,
                             VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    std::memcpy(scene_.mapped, scene.data(), scene.size());
  } else {
    // Device-local, so that the shader's many reads stay on the device; filled
    // once from a host-visible staging buffer.
    scene_ = allocate_buffer(context_, size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
    const BufferAllocation staging = allocate_buffer(context_, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                                     kHostCoherent, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    std::memcpy(staging.mapped, scene.data(), scene.size());

    const VkCommandBuffer cmd = command_buffer_.get();
    VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    const VkBufferCopy region{0, 0, size};
    vkCmdCopyBuffer(cmd, staging.buffer.get(), scene_.buffer.get(), 1, &region);
    // The copy's writes become visible to every later dispatch's shader reads.
    const VkBufferMemoryBarrier barrier =
        buffer_barrier(scene_.buffer.get(), VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT);
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr,
                         1, &barrier, 0, nullptr);
    VK_CHECK(vkEndCommandBuffer(cmd));
    submit_and_wait();  // the staging buffer is freed on return
  }
  write_descriptor(context_.device(), descriptor_set_, iface::kSceneBinding, scene_.buffer.get(), size);
}

void Renderer::ensure_output_buffer(VkDeviceSize size) {
  if (size == output_.size) return;
  readback_.reset();
  output_.reset();
  if (staged_) {
    output_ = allocate_buffer(context_, size,
                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
    // Cached when available: the CPU reads every pixel back, and uncached reads
    // are slow. Not device-local: a BAR window is host-visible but uncached.
    // Also the source of a probe's points (upload_pixels in record()).
    readback_ = allocate_buffer(context_, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                kHostCoherent, VK_MEMORY_PROPERTY_HOST_CACHED_BIT, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  } else {
    output_ = allocate_buffer(context_, size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              kHostCoherent, VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
  }
  write_descriptor(context_.device(), descriptor_set_, iface::kOutputBinding, output_.buffer.get(), size);
}

void Renderer::record(std::uint32_t width, std::uint32_t height, std::uint32_t view_mode, bool read_back,
                      bool upload_pixels) {
  const VkCommandBuffer cmd = command_buffer_.get();
  VK_CHECK(vkResetCommandBuffer(cmd, 0));
  const VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));

  // Zero the counters (after an earlier frame's shader is done with them);
  // the fill's writes land before this frame's atomics.
  const VkBufferMemoryBarrier reuse = buffer_barrier(output_.buffer.get(), VK_ACCESS_SHADER_WRITE_BIT,
                                                     VK_ACCESS_TRANSFER_WRITE_BIT);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 1,
                       &reuse, 0, nullptr);
  if (upload_pixels && staged_) {  // a probe's points, written by the host into the readback buffer
    const VkBufferCopy body{kHeaderBytes, kHeaderBytes, output_.size - kHeaderBytes};
    vkCmdCopyBuffer(cmd, readback_.buffer.get(), output_.buffer.get(), 1, &body);
  }
  vkCmdFillBuffer(cmd, output_.buffer.get(), 0, kHeaderBytes, 0);
  const VkBufferMemoryBarrier zeroed = buffer_barrier(output_.buffer.get(), VK_ACCESS_TRANSFER_WRITE_BIT,
                                                      VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 1,
                       &zeroed, 0, nullptr);
  if (query_pool_) {
    vkCmdResetQueryPool(cmd, query_pool_.get(), 0, 2);
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, query_pool_.get(), kTimestampBegin);
  }
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout(), 0, 1,
                          &descriptor_set_, 0, nullptr);
  iface::PushConstants push{};
  push.width = width;
  push.height = height;
  push.view_mode = view_mode;
  std::copy(parameters_.begin(), parameters_.end(), push.params);
  push.live_tan_half_fov = camera_.tan_half_fov;
  const auto& pos = camera_.position;
  const auto& fwd = camera_.forward;
  const auto& right = camera_.right;
  const auto& up = camera_.up;
  push.live_right = {right[0], right[1], right[2], pos[0]};
  push.live_up = {up[0], up[1], up[2], pos[1]};
  push.live_forward = {fwd[0], fwd[1], fwd[2], pos[2]};
  vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vkCmdDispatch(cmd, group_count(width, iface::kWorkgroupSizeX),
                group_count(height, iface::kWorkgroupSizeY), 1);
  if (query_pool_)
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, query_pool_.get(), kTimestampEnd);

  // Everything below is after the second timestamp: not part of the GPU time.
  if (read_back && staged_) {
    // Shader writes -> copy reads; copy writes -> host reads after the fence wait.
    const VkBufferMemoryBarrier to_copy =
        buffer_barrier(output_.buffer.get(), VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT);
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr,
                         1, &to_copy, 0, nullptr);
    const VkBufferCopy region{0, 0, output_.size};
    vkCmdCopyBuffer(cmd, output_.buffer.get(), readback_.buffer.get(), 1, &region);
    const VkBufferMemoryBarrier to_host =
        buffer_barrier(readback_.buffer.get(), VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_HOST_READ_BIT);
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1,
                         &to_host, 0, nullptr);
  } else if (read_back) {
    // Make the shader's writes visible to the host reads after the fence wait.
    const VkBufferMemoryBarrier to_host =
        buffer_barrier(output_.buffer.get(), VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_HOST_READ_BIT);
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1,
                         &to_host, 0, nullptr);
  }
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

Frame Renderer::render(std::uint32_t width, std::uint32_t height, std::uint32_t view_mode, int frames,
                       bool read_back) {
  if (width == 0 || height == 0)
    throw std::invalid_argument(fmt::format("image size must be positive (got {}x{})", width, height));
  if (frames < 1) throw std::invalid_argument(fmt::format("frame count must be at least 1 (got {})", frames));
  const VkPhysicalDeviceLimits& limits = context_.limits();
  const std::uint64_t bytes = kHeaderBytes + std::uint64_t{width} * height * kFloatsPerPixel * sizeof(float);
  if (bytes > limits.maxStorageBufferRange)
    throw std::invalid_argument(fmt::format("{}x{} needs a {} byte output buffer; {} allows at most {}",
                                            width, height, bytes, context_.device_name(),
                                            limits.maxStorageBufferRange));
  if (group_count(width, iface::kWorkgroupSizeX) > limits.maxComputeWorkGroupCount[0] ||
      group_count(height, iface::kWorkgroupSizeY) > limits.maxComputeWorkGroupCount[1])
    throw std::invalid_argument(
        fmt::format("{}x{} exceeds the device's workgroup count limits", width, height));

  ensure_output_buffer(bytes);
  // Frames before the last never read back; the last one does when asked.
  bool recorded_read_back = read_back && frames == 1;
  record(width, height, view_mode, recorded_read_back);

  Frame frame{width, height, {}, {}};
  for (int i = 0; i < frames; ++i) {
    if (i == frames - 1 && read_back && !recorded_read_back) {
      record(width, height, view_mode, true);  // the previous submission has finished
      recorded_read_back = true;
    }
    submit_and_wait();
    if (query_pool_) frame.gpu_ms.push_back(read_gpu_ms());
  }

  if (read_back) {
    const auto* base = static_cast<const std::byte*>(staged_ ? readback_.mapped : output_.mapped);
    std::uint32_t stats[iface::kOutputHeaderWords];
    std::memcpy(stats, base, kHeaderBytes);
    frame.exhausted_primary = stats[iface::kStatPrimaryExhausted];
    frame.exhausted_shadow = stats[iface::kStatShadowExhausted];
    const std::size_t floats = std::size_t{width} * height * kFloatsPerPixel;
    frame.pixels.resize(floats);
    std::memcpy(frame.pixels.data(), base + kHeaderBytes, floats * sizeof(float));
  }
  return frame;
}

std::vector<FieldSample> Renderer::probe(std::span<const std::array<float, 3>> points, float normal_step) {
  if (points.empty()) return {};
  // Points as the pixels of an image of rows of 256: two vec4 each (probe.glsl).
  constexpr std::size_t kRow = 256;
  const auto width = static_cast<std::uint32_t>(std::min(points.size(), kRow));
  const auto height = static_cast<std::uint32_t>((points.size() + kRow - 1) / kRow);
  constexpr std::size_t kFloatsPerPoint = 2 * kFloatsPerPixel;
  const std::uint64_t bytes = kHeaderBytes + std::uint64_t{width} * height * kFloatsPerPoint * sizeof(float);
  if (bytes > context_.limits().maxStorageBufferRange ||
      group_count(height, iface::kWorkgroupSizeY) > context_.limits().maxComputeWorkGroupCount[1])
    throw std::invalid_argument(fmt::format("{} points exceed {}'s buffer or workgroup limits", points.size(),
                                            context_.device_name()));
  ensure_output_buffer(bytes);
  std::vector<float> queries(std::size_t{width} * height * kFloatsPerPoint, 0.0f);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::copy(points[i].begin(), points[i].end(), queries.begin() + i * kFloatsPerPoint);
    queries[i * kFloatsPerPoint + 3] = normal_step;
  }
  auto* host = static_cast<std::byte*>(staged_ ? readback_.mapped : output_.mapped);
  std::memcpy(host + kHeaderBytes, queries.data(), queries.size() * sizeof(float));
  record(width, height, iface::kViewShaded, /*read_back=*/true, /*upload_pixels=*/true);
  submit_and_wait();
  std::memcpy(queries.data(), host + kHeaderBytes, queries.size() * sizeof(float));
  std::vector<FieldSample> samples(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float* q = &queries[i * kFloatsPerPoint];
    samples[i] = {q[0], {q[1], q[2], q[3]}, {q[4], q[5], q[6]}, q[7]};
  }
  return samples;
}

void Renderer::set_parameters(std::span<const float> values) {
  if (values.size() > iface::kMaxParameters)
    throw std::invalid_argument("at most " + std::to_string(iface::kMaxParameters) + " parameters");
  parameters_.assign(values.begin(), values.end());
}

}  // namespace sdfc::rt
