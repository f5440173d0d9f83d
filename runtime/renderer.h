// Dispatches a ComputePipeline over a width x height image and reads the
// pixels back, timing each frame on the GPU with timestamp queries.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>
#include <vulkan/vulkan.h>

#include "device_object.h"

namespace sdfc::rt {

class ComputePipeline;
class VulkanContext;

struct Frame {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<float> pixels;   // 4 floats per pixel, row-major, top row first (see interface.h)
  std::vector<double> gpu_ms;  // one per submitted frame; empty when timing is unavailable

  // NaN when gpu_ms is empty.
  double median_gpu_ms() const;
};

class Renderer {
 public:
  // Both must outlive the renderer.
  Renderer(const VulkanContext& context, const ComputePipeline& pipeline);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // False when the queue family has no timestamp support (timestampValidBits == 0).
  bool timing_available() const { return static_cast<bool>(query_pool_); }

  // Submits the dispatch `frames` times, waiting for each, and returns the
  // pixels of the last one. Throws std::invalid_argument for a zero or
  // too-large size or frames < 1, VulkanError when Vulkan fails.
  Frame render(std::uint32_t width, std::uint32_t height, std::uint32_t view_mode, int frames = 1);

 private:
  void ensure_output_buffer(VkDeviceSize size);
  void record(std::uint32_t width, std::uint32_t height, std::uint32_t view_mode);
  double read_gpu_ms() const;

  const VulkanContext& context_;
  const ComputePipeline& pipeline_;
  DescriptorPool descriptor_pool_;
  VkDescriptorSet descriptor_set_ = VK_NULL_HANDLE;  // freed with descriptor_pool_
  QueryPool query_pool_;                             // null when timing is unavailable
  Fence fence_;
  // Persistently mapped; memory_ is declared first so the buffer is destroyed before it.
  DeviceMemory memory_;
  Buffer buffer_;
  VkDeviceSize buffer_size_ = 0;
  const float* mapped_ = nullptr;
  VkCommandBuffer command_buffer_ = VK_NULL_HANDLE;  // from the context's pool; freed in ~Renderer
};

}  // namespace sdfc::rt
