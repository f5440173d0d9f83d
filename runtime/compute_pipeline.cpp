#include "compute_pipeline.h"

#include <chrono>
#include <stdexcept>

#include "interface.h"
#include "vulkan_check.h"
#include "vulkan_context.h"

namespace sdfc::rt {

ComputePipeline::ComputePipeline(const VulkanContext& context, std::span<const std::uint32_t> spirv,
                                 PipelineBindings bindings)
    : bindings_(bindings) {
  if (spirv.empty()) throw std::invalid_argument("empty SPIR-V module");
  context.check_capabilities(spirv);
  const auto start = std::chrono::steady_clock::now();
  const VkDevice device = context.device();

  VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  module_info.codeSize = spirv.size_bytes();
  module_info.pCode = spirv.data();
  VkShaderModule raw_module = VK_NULL_HANDLE;
  VK_CHECK(vkCreateShaderModule(device, &module_info, nullptr, &raw_module));
  const ShaderModule module(device, raw_module);  // only needed until the pipeline exists

  VkDescriptorSetLayoutBinding layout_bindings[2]{};
  for (VkDescriptorSetLayoutBinding& binding : layout_bindings) {
    binding.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    binding.descriptorCount = 1;
    binding.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
  }
  layout_bindings[0].binding = iface::kOutputBinding;
  layout_bindings[1].binding = iface::kSceneBinding;
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = has_scene_binding() ? 2 : 1;
  set_info.pBindings = layout_bindings;
  VkDescriptorSetLayout raw_set_layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &set_info, nullptr, &raw_set_layout));
  set_layout_ = DescriptorSetLayout(device, raw_set_layout);

  const VkPushConstantRange push_range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(iface::PushConstants)};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &raw_set_layout;
  layout_info.pushConstantRangeCount = 1;
  layout_info.pPushConstantRanges = &push_range;
  VkPipelineLayout raw_layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(device, &layout_info, nullptr, &raw_layout));
  layout_ = PipelineLayout(device, raw_layout);

  VkComputePipelineCreateInfo pipeline_info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  pipeline_info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  pipeline_info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  pipeline_info.stage.module = module.get();
  pipeline_info.stage.pName = "main";
  pipeline_info.layout = raw_layout;
  VkPipeline raw_pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipeline_info, nullptr, &raw_pipeline));
  pipeline_ = Pipeline(device, raw_pipeline);

  creation_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace sdfc::rt
