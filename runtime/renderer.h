// Dispatches a ComputePipeline over a width x height image and reads the
// pixels back, timing each frame on the GPU with timestamp queries.
//
// Memory: on a discrete GPU the shader writes a device-local output buffer,
// and a vkCmdCopyBuffer after the timed dispatch (outside the two
// timestamps) moves it into a host-visible readback buffer. Writing host
// memory over PCIe from the shader would otherwise dominate the measured time.
// Where device memory is system memory anyway (integrated GPUs, lavapipe),
// the shader writes one host-visible buffer directly.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>
#include <vulkan/vulkan.h>

#include "device_object.h"

namespace sdfc::rt {

class ComputePipeline;
class VulkanContext;

struct Frame {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<float> pixels;   // 4 floats per pixel, row-major, top row first (see interface.h);
                               // empty when rendered with read_back = false
  std::vector<double> gpu_ms;  // one per submitted frame; empty when timing is unavailable
  // Rays of the last frame that ran out of march steps (the shader's output
  // header, interface.h); 0 when not read back.
  std::uint32_t exhausted_primary = 0;
  std::uint32_t exhausted_shadow = 0;

  // NaN when gpu_ms is empty.
  double median_gpu_ms() const;
  // The share of primary rays that ran out of steps.
  double exhausted_primary_fraction() const {
    return width && height ? double(exhausted_primary) / (double(width) * height) : 0.0;
  }
  // More than this share of exhausted primary rays is worth a warning: the
  // picture is then visibly wrong (raise max_steps, or look at --view exhausted).
  static constexpr double kExhaustedWarningFraction = 0.001;
  bool too_many_exhausted() const { return exhausted_primary_fraction() > kExhaustedWarningFraction; }
};

// A camera that replaces the one baked into the shader (interface.h's live
// camera), in the shader's coordinates: unit vectors, and tan_half_fov > 0.
// The default (tan_half_fov = 0) keeps the baked camera.
struct LiveCamera {
  std::array<float, 3> position{};
  std::array<float, 3> forward{};
  std::array<float, 3> right{};
  std::array<float, 3> up{};
  float tan_half_fov = 0;
};

// Where the shader's output lives (see the top of this file).
enum class OutputMemory {
  Auto,    // Direct on unified-memory devices with a device-local host-visible type, else Staged
  Staged,  // device-local output buffer + a copy into a host-visible readback buffer
  Direct,  // one host-visible buffer the shader writes and the host reads
};

// One buffer with its own memory. `memory` is declared first so that the
// buffer is destroyed before the memory it is bound to; reset() keeps that
// order too (a move-assignment would free the memory first).
struct BufferAllocation {
  DeviceMemory memory;
  Buffer buffer;
  void* mapped = nullptr;  // persistently mapped when host-visible, else null
  VkDeviceSize size = 0;

  void reset() {
    buffer.reset();
    memory.reset();  // unmaps it
    mapped = nullptr;
    size = 0;
  }
};

// A buffer of `size` bytes in memory with all `required` property flags
// (VulkanContext::try_find_memory_type picks among types by `preferred` and
// `avoided`), persistently mapped when host-visible. Throws VulkanError.
BufferAllocation allocate_buffer(const VulkanContext& context, VkDeviceSize size, VkBufferUsageFlags usage,
                                 VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred = 0,
                                 VkMemoryPropertyFlags avoided = 0);

// What a field-probe kernel (sdfc --kernel field, shaders/probe.glsl) gives
// at one point.
struct FieldSample {
  float distance = 0;
  std::array<float, 3> diffuse{};  // the material's
  std::array<float, 3> normal{};   // unit: the scene's normal estimator, or its analytic gradient
  float specular = 0;
};

class Renderer {
 public:
  // `context` and `pipeline` must outlive the renderer. A non-empty
  // `scene_buffer` is uploaded once (to device-local memory) and bound at
  // iface::kSceneBinding; the pipeline must then have been created with
  // PipelineBindings::OutputAndScene, and only then. Throws
  // std::invalid_argument on a mismatch or a scene buffer larger than the
  // device allows, VulkanError when Vulkan fails.
  Renderer(const VulkanContext& context, const ComputePipeline& pipeline,
           std::span<const std::byte> scene_buffer = {}, OutputMemory output = OutputMemory::Auto);
  ~Renderer() = default;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // False when the queue family has no timestamp support (timestampValidBits == 0).
  bool timing_available() const { return static_cast<bool>(query_pool_); }
  // True when the output is copied from a device-local buffer (OutputMemory::Staged).
  bool staged_output() const { return staged_; }

  // Submits the dispatch `frames` times, waiting for each, and returns the
  // pixels of the last one. Only the last frame is read back (the others
  // record no copy), and with read_back = false none is: the frame's pixels
  // are then empty, for benchmark frames that need only the timings.
  // Throws std::invalid_argument for a zero or too-large size or frames < 1,
  // VulkanError when Vulkan fails.
  // The live parameter values pushed with every frame (slot order; at most
  // iface::kMaxParameters). Changing them needs no recompile.
  void set_parameters(std::span<const float> values);
  // The camera pushed with every frame; changing it needs no recompile.
  void set_camera(const LiveCamera& camera) { camera_ = camera; }

  Frame render(std::uint32_t width, std::uint32_t height, std::uint32_t view_mode, int frames = 1,
               bool read_back = true);

  // For a pipeline compiled with the field-probe kernel: the field at each
  // point, in the shader's coordinates (world minus the reflection's
  // world_origin). `normal_step` > 0 is the normals' difference step; 0 lets
  // the shader pick it per point. Throws as render() does.
  std::vector<FieldSample> probe(std::span<const std::array<float, 3>> points, float normal_step = 0);

 private:
  void upload_scene(std::span<const std::byte> scene);
  void ensure_output_buffer(VkDeviceSize size);
  void record(std::uint32_t width, std::uint32_t height, std::uint32_t view_mode, bool read_back,
              bool upload_pixels = false);
  void submit_and_wait();
  double read_gpu_ms() const;

  const VulkanContext& context_;
  const ComputePipeline& pipeline_;
  std::vector<float> parameters_;
  LiveCamera camera_;
  bool staged_ = false;
  DescriptorPool descriptor_pool_;
  VkDescriptorSet descriptor_set_ = VK_NULL_HANDLE;  // freed with descriptor_pool_
  QueryPool query_pool_;                             // null when timing is unavailable
  Fence fence_;
  CommandBuffer command_buffer_;
  BufferAllocation scene_;     // empty without a scene buffer
  BufferAllocation output_;    // what the shader writes; host-visible unless staged_
  BufferAllocation readback_;  // host-visible copy target; only when staged_
};

}  // namespace sdfc::rt
