// Dispatches scenes compiled by sdfc with this program's own Vulkan code. All
// it knows of a shader comes from its reflection JSON: the bindings, the
// buffer layout, the workgroup size, the push constants by name and offset,
// and the live parameters' defaults. No sdfc header is included.
//
// Writes <name>.ppm for each scene and fails (exit 1) on a Vulkan error, a
// validation-layer message (when the layer is installed), a NaN pixel, or a
// picture with no hit at all.
#include <vulkan/vulkan.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lantern_spirv.h"

namespace {

using nlohmann::json;

void check(VkResult result, const char* what) {
  if (result != VK_SUCCESS) throw std::runtime_error(std::string(what) + " failed: VkResult " + std::to_string(result));
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<std::uint32_t> read_words(const std::string& path) {
  std::string bytes = read_text(path);
  std::vector<std::uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), words.size() * 4);
  return words;
}

int validation_messages = 0;

VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                          const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
  ++validation_messages;
  std::fprintf(stderr, "validation: %s\n", data->pMessage);
  return VK_FALSE;
}

struct Gpu {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  std::uint32_t family = 0;

  Gpu() {
    std::uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    bool validation = false;
    for (const VkLayerProperties& l : layers) validation |= std::strcmp(l.layerName, "VK_LAYER_KHRONOS_validation") == 0;
    const char* layer = "VK_LAYER_KHRONOS_validation";
    const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "sdfc consumer";
    app.apiVersion = VK_API_VERSION_1_2;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    if (validation) {
      info.enabledLayerCount = 1;
      info.ppEnabledLayerNames = &layer;
      info.enabledExtensionCount = 1;
      info.ppEnabledExtensionNames = &extension;
    }
    check(vkCreateInstance(&info, nullptr, &instance), "vkCreateInstance");
    std::printf("validation layer: %s\n", validation ? "on" : "not installed");
    if (validation) {
      VkDebugUtilsMessengerCreateInfoEXT m{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
      m.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
      m.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                      VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
      m.pfnUserCallback = on_message;
      auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
      check(create(instance, &m, nullptr, &messenger), "vkCreateDebugUtilsMessengerEXT");
    }
    count = 0;
    check(vkEnumeratePhysicalDevices(instance, &count, nullptr), "vkEnumeratePhysicalDevices");
    if (count == 0) throw std::runtime_error("no Vulkan device");
    std::vector<VkPhysicalDevice> devices(count);
    check(vkEnumeratePhysicalDevices(instance, &count, devices.data()), "vkEnumeratePhysicalDevices");
    physical = devices[0];
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(physical, &props);
    std::printf("device: %s\n", props.deviceName);
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, families.data());
    while (family < count && !(families[family].queueFlags & VK_QUEUE_COMPUTE_BIT)) ++family;
    if (family == count) throw std::runtime_error("no compute queue");
    float priority = 1;
    VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue_info.queueFamilyIndex = family;
    queue_info.queueCount = 1;
    queue_info.pQueuePriorities = &priority;
    VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    device_info.queueCreateInfoCount = 1;
    device_info.pQueueCreateInfos = &queue_info;
    check(vkCreateDevice(physical, &device_info, nullptr, &device), "vkCreateDevice");
    vkGetDeviceQueue(device, family, 0, &queue);
  }
  ~Gpu() {
    vkDestroyDevice(device, nullptr);
    if (messenger) {
      auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
      destroy(instance, messenger, nullptr);
    }
    vkDestroyInstance(instance, nullptr);
  }

  // A host-visible, coherent storage buffer.
  struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;
  };
  Buffer buffer(VkDeviceSize size) {
    Buffer b;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    check(vkCreateBuffer(device, &info, nullptr, &b.buffer), "vkCreateBuffer");
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device, b.buffer, &req);
    VkPhysicalDeviceMemoryProperties mem;
    vkGetPhysicalDeviceMemoryProperties(physical, &mem);
    const VkMemoryPropertyFlags wanted = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    std::uint32_t type = 0;
    while (type < mem.memoryTypeCount && !((req.memoryTypeBits >> type & 1) && (mem.memoryTypes[type].propertyFlags & wanted) == wanted)) ++type;
    if (type == mem.memoryTypeCount) throw std::runtime_error("no host-visible memory");
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = type;
    check(vkAllocateMemory(device, &alloc, nullptr, &b.memory), "vkAllocateMemory");
    check(vkBindBufferMemory(device, b.buffer, b.memory, 0), "vkBindBufferMemory");
    check(vkMapMemory(device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped), "vkMapMemory");
    return b;
  }
  void free(Buffer& b) {
    vkDestroyBuffer(device, b.buffer, nullptr);
    vkFreeMemory(device, b.memory, nullptr);
  }
};

// The push-constant block filled by member name, at the reflection's offsets.
std::vector<char> push_constants(const json& reflection, std::uint32_t width, std::uint32_t height) {
  const json& block = reflection["push_constants"];
  std::vector<char> bytes(block["bytes"].get<std::size_t>(), 0);
  auto put = [&](std::size_t offset, auto value) { std::memcpy(bytes.data() + offset, &value, sizeof value); };
  for (const json& m : block["members"]) {
    if (m["name"] == "width") put(m["offset"].get<std::size_t>(), width);
    if (m["name"] == "height") put(m["offset"].get<std::size_t>(), height);
    // view_mode 0 (shaded), live_tan_half_fov 0 (the scene's camera): zeros already.
  }
  for (const json& p : reflection["parameters"]) put(p["offset"].get<std::size_t>(), p["default"].get<float>());
  return bytes;
}

struct Picture {
  std::uint32_t width, height;
  std::vector<float> rgbt;  // 4 floats a pixel
};

Picture dispatch(Gpu& gpu, const std::vector<std::uint32_t>& spirv, const json& reflection, const std::string& reflection_dir,
                 std::uint32_t width, std::uint32_t height) {
  std::vector<VkDescriptorSetLayoutBinding> bindings;
  std::vector<Gpu::Buffer> buffers;
  const json* output = nullptr;
  for (const json& b : reflection["bindings"]) {
    VkDescriptorSetLayoutBinding l{};
    l.binding = b["binding"];
    l.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    l.descriptorCount = 1;
    l.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    bindings.push_back(l);
    if (b["access"] == "read_write") {
      output = &b;
      const std::size_t size = b["pixels_offset"].get<std::size_t>() + b["pixel_stride"].get<std::size_t>() * width * height;
      buffers.push_back(gpu.buffer(size));
      std::memset(buffers.back().mapped, 0, size);  // the header's counters start at zero
    } else {  // the scene buffer: the sidecar's bytes after its header
      std::string file = read_text(reflection_dir + "/" + std::string(b["file"]).substr(std::string(b["file"]).rfind('/') + 1));
      const std::size_t offset = b["file_offset"], size = b["bytes"];
      buffers.push_back(gpu.buffer(size));
      std::memcpy(buffers.back().mapped, file.data() + offset, size);
    }
  }
  if (!output) throw std::runtime_error("the reflection names no output buffer");

  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = static_cast<std::uint32_t>(bindings.size());
  set_info.pBindings = bindings.data();
  VkDescriptorSetLayout set_layout;
  check(vkCreateDescriptorSetLayout(gpu.device, &set_info, nullptr, &set_layout), "vkCreateDescriptorSetLayout");
  VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, reflection["push_constants"]["bytes"].get<std::uint32_t>()};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &set_layout;
  layout_info.pushConstantRangeCount = 1;
  layout_info.pPushConstantRanges = &range;
  VkPipelineLayout layout;
  check(vkCreatePipelineLayout(gpu.device, &layout_info, nullptr, &layout), "vkCreatePipelineLayout");
  VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  module_info.codeSize = spirv.size() * 4;
  module_info.pCode = spirv.data();
  VkShaderModule module;
  check(vkCreateShaderModule(gpu.device, &module_info, nullptr, &module), "vkCreateShaderModule");
  const std::string entry = reflection["shader"]["entry_point"];
  VkComputePipelineCreateInfo pipeline_info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  pipeline_info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module, entry.c_str()};
  pipeline_info.layout = layout;
  VkPipeline pipeline;
  check(vkCreateComputePipelines(gpu.device, VK_NULL_HANDLE, 1, &pipeline_info, nullptr, &pipeline), "vkCreateComputePipelines");

  VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, static_cast<std::uint32_t>(bindings.size())};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = 1;
  pool_info.pPoolSizes = &pool_size;
  VkDescriptorPool pool;
  check(vkCreateDescriptorPool(gpu.device, &pool_info, nullptr, &pool), "vkCreateDescriptorPool");
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &set_layout;
  VkDescriptorSet set;
  check(vkAllocateDescriptorSets(gpu.device, &alloc, &set), "vkAllocateDescriptorSets");
  std::vector<VkDescriptorBufferInfo> infos(bindings.size());
  std::vector<VkWriteDescriptorSet> writes(bindings.size());
  for (std::size_t i = 0; i < bindings.size(); ++i) {
    infos[i] = {buffers[i].buffer, 0, VK_WHOLE_SIZE};
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set;
    writes[i].dstBinding = bindings[i].binding;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(gpu.device, static_cast<std::uint32_t>(writes.size()), writes.data(), 0, nullptr);

  VkCommandPoolCreateInfo command_pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  command_pool_info.queueFamilyIndex = gpu.family;
  VkCommandPool command_pool;
  check(vkCreateCommandPool(gpu.device, &command_pool_info, nullptr, &command_pool), "vkCreateCommandPool");
  VkCommandBufferAllocateInfo command_alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  command_alloc.commandPool = command_pool;
  command_alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  command_alloc.commandBufferCount = 1;
  VkCommandBuffer commands;
  check(vkAllocateCommandBuffers(gpu.device, &command_alloc, &commands), "vkAllocateCommandBuffers");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(commands, &begin), "vkBeginCommandBuffer");
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
  std::vector<char> push = push_constants(reflection, width, height);
  vkCmdPushConstants(commands, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, static_cast<std::uint32_t>(push.size()), push.data());
  const std::uint32_t gx = reflection["workgroup_size"][0], gy = reflection["workgroup_size"][1];
  vkCmdDispatch(commands, (width + gx - 1) / gx, (height + gy - 1) / gy, 1);
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_HOST_READ_BIT};
  vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0, nullptr, 0, nullptr);
  check(vkEndCommandBuffer(commands), "vkEndCommandBuffer");
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands;
  check(vkQueueSubmit(gpu.queue, 1, &submit, VK_NULL_HANDLE), "vkQueueSubmit");
  check(vkQueueWaitIdle(gpu.queue), "vkQueueWaitIdle");

  Picture picture{width, height, std::vector<float>(std::size_t{4} * width * height)};
  std::memcpy(picture.rgbt.data(), static_cast<const char*>(buffers[0].mapped) + (*output)["pixels_offset"].get<std::size_t>(),
              picture.rgbt.size() * sizeof(float));

  vkDestroyCommandPool(gpu.device, command_pool, nullptr);
  vkDestroyDescriptorPool(gpu.device, pool, nullptr);
  vkDestroyPipeline(gpu.device, pipeline, nullptr);
  vkDestroyShaderModule(gpu.device, module, nullptr);
  vkDestroyPipelineLayout(gpu.device, layout, nullptr);
  vkDestroyDescriptorSetLayout(gpu.device, set_layout, nullptr);
  for (Gpu::Buffer& b : buffers) gpu.free(b);
  return picture;
}

// A binary PPM, gamma-encoded; returns the share of pixels that hit something.
double write_ppm(const Picture& p, const std::string& path, int& non_finite) {
  std::ofstream out(path, std::ios::binary);
  out << "P6\n" << p.width << " " << p.height << "\n255\n";
  std::size_t hits = 0;
  for (std::size_t i = 0; i < std::size_t{p.width} * p.height; ++i) {
    for (int c = 0; c < 4; ++c) non_finite += !std::isfinite(p.rgbt[4 * i + c]);
    hits += p.rgbt[4 * i + 3] >= 0;
    for (int c = 0; c < 3; ++c) {
      float v = std::pow(std::fmin(std::fmax(p.rgbt[4 * i + c], 0.0f), 1.0f), 1 / 2.2f);
      out.put(static_cast<char>(std::lround(v * 255)));
    }
  }
  return static_cast<double>(hits) / (std::size_t{p.width} * p.height);
}

}  // namespace

int main() {
  try {
    Gpu gpu;
    struct Scene {
      std::string name;
      std::vector<std::uint32_t> spirv;
      std::string reflection_path;
    };
    const Scene scenes[] = {
        {"lantern", std::vector<std::uint32_t>(std::begin(lantern_spirv), std::end(lantern_spirv)), LANTERN_SPIRV_REFLECTION},
        {"ring", read_words(RING_SPV), RING_REFLECTION},
        {"field", read_words(FIELD_SPV), FIELD_REFLECTION},
    };
    // The embedded array is the .spv that sdfc_add_scene() wrote beside it, word for word.
    if (read_words(LANTERN_SPV) != scenes[0].spirv) throw std::runtime_error("lantern_spirv[] differs from lantern.spv");
    int failures = 0;
    for (const Scene& s : scenes) {
      json reflection = json::parse(read_text(s.reflection_path));
      if (reflection["shader"]["bytes"].get<std::size_t>() != s.spirv.size() * 4)
        throw std::runtime_error(s.name + ": the SPIR-V is not the one its reflection describes");
      const std::string dir = s.reflection_path.substr(0, s.reflection_path.rfind('/'));
      Picture picture = dispatch(gpu, s.spirv, reflection, dir, 160, 120);
      int non_finite = 0;
      const double hit = write_ppm(picture, s.name + ".ppm", non_finite);
      std::printf("%s: %zu bindings, %zu parameters, SPIR-V %s, %.0f%% of pixels hit, %d non-finite values -> %s.ppm\n",
                  s.name.c_str(), reflection["bindings"].size(), reflection["parameters"].size(),
                  std::string(reflection["shader"]["spirv_version"]).c_str(), 100 * hit, non_finite, s.name.c_str());
      failures += non_finite > 0 || hit <= 0.05 || hit >= 1;
    }
    if (validation_messages > 0) std::fprintf(stderr, "%d validation messages\n", validation_messages);
    return failures == 0 && validation_messages == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_scenes: %s\n", e.what());
    return 1;
  }
}
