// One compiled scene shader as a Vulkan compute pipeline, with the fixed
// layout of shaders/interface.h: one storage buffer + the push constants.
#pragma once
#include <cstdint>
#include <span>
#include <vulkan/vulkan.h>

#include "device_object.h"

namespace sdfc::rt {

class VulkanContext;

class ComputePipeline {
 public:
  // `spirv` must be a valid compute module with entry point "main".
  // Throws VulkanError when the driver rejects it, std::invalid_argument when empty.
  ComputePipeline(const VulkanContext& context, std::span<const std::uint32_t> spirv);

  VkPipeline pipeline() const { return pipeline_.get(); }
  VkPipelineLayout layout() const { return layout_.get(); }
  VkDescriptorSetLayout descriptor_set_layout() const { return set_layout_.get(); }

  // Wall-clock time of the whole construction; dominated by the driver
  // compiling SPIR-V to machine code in vkCreateComputePipelines.
  double creation_ms() const { return creation_ms_; }

 private:
  DescriptorSetLayout set_layout_;
  PipelineLayout layout_;
  Pipeline pipeline_;
  double creation_ms_ = 0;
};

}  // namespace sdfc::rt
