// One compiled scene shader as a Vulkan compute pipeline, with the fixed
// layout of shaders/interface.h: the output storage buffer (kOutputBinding),
// optionally a read-only scene storage buffer (kSceneBinding), and the push
// constants.
#pragma once
#include <cstdint>
#include <span>
#include <vulkan/vulkan.h>

#include "device_object.h"

namespace sdfc::rt {

class VulkanContext;

// Which storage buffers the descriptor set layout has.
enum class PipelineBindings {
  Output,          // kOutputBinding only: a specialized scene shader
  OutputAndScene,  // also kSceneBinding: a shader that reads the scene from a buffer
};

// The bindings for a shader compiled with this scene buffer (CompileOutput::scene_buffer):
// one is bound exactly when there is one.
inline PipelineBindings bindings_for(std::span<const std::byte> scene_buffer) {
  return scene_buffer.empty() ? PipelineBindings::Output : PipelineBindings::OutputAndScene;
}

class ComputePipeline {
 public:
  // `spirv` must be a valid compute module with entry point "main".
  // Throws VulkanError when the driver rejects it, std::invalid_argument when empty.
  ComputePipeline(const VulkanContext& context, std::span<const std::uint32_t> spirv,
                  PipelineBindings bindings = PipelineBindings::Output);

  VkPipeline pipeline() const { return pipeline_.get(); }
  VkPipelineLayout layout() const { return layout_.get(); }
  VkDescriptorSetLayout descriptor_set_layout() const { return set_layout_.get(); }
  bool has_scene_binding() const { return bindings_ == PipelineBindings::OutputAndScene; }

  // Wall-clock time of the whole construction; dominated by the driver
  // compiling SPIR-V to machine code in vkCreateComputePipelines.
  double creation_ms() const { return creation_ms_; }

 private:
  DescriptorSetLayout set_layout_;
  PipelineLayout layout_;
  Pipeline pipeline_;
  PipelineBindings bindings_;
  double creation_ms_ = 0;
};

}  // namespace sdfc::rt
