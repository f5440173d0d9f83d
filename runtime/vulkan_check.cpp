#include "vulkan_check.h"

#include <atomic>
#include <cstdlib>
#include <string>

#include <fmt/format.h>

namespace sdfc::rt {

namespace {

struct NamedResult {
  VkResult result;
  std::string_view name;
};

#define SDFC_NAMED(code) NamedResult{code, #code}
constexpr NamedResult kResultNames[] = {
    SDFC_NAMED(VK_SUCCESS),
    SDFC_NAMED(VK_NOT_READY),
    SDFC_NAMED(VK_TIMEOUT),
    SDFC_NAMED(VK_EVENT_SET),
    SDFC_NAMED(VK_EVENT_RESET),
    SDFC_NAMED(VK_INCOMPLETE),
    SDFC_NAMED(VK_ERROR_OUT_OF_HOST_MEMORY),
    SDFC_NAMED(VK_ERROR_OUT_OF_DEVICE_MEMORY),
    SDFC_NAMED(VK_ERROR_INITIALIZATION_FAILED),
    SDFC_NAMED(VK_ERROR_DEVICE_LOST),
    SDFC_NAMED(VK_ERROR_MEMORY_MAP_FAILED),
    SDFC_NAMED(VK_ERROR_LAYER_NOT_PRESENT),
    SDFC_NAMED(VK_ERROR_EXTENSION_NOT_PRESENT),
    SDFC_NAMED(VK_ERROR_FEATURE_NOT_PRESENT),
    SDFC_NAMED(VK_ERROR_INCOMPATIBLE_DRIVER),
    SDFC_NAMED(VK_ERROR_TOO_MANY_OBJECTS),
    SDFC_NAMED(VK_ERROR_FORMAT_NOT_SUPPORTED),
    SDFC_NAMED(VK_ERROR_FRAGMENTED_POOL),
    SDFC_NAMED(VK_ERROR_UNKNOWN),
    SDFC_NAMED(VK_ERROR_OUT_OF_POOL_MEMORY),
    SDFC_NAMED(VK_ERROR_INVALID_EXTERNAL_HANDLE),
    SDFC_NAMED(VK_ERROR_FRAGMENTATION),
    SDFC_NAMED(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS),
    SDFC_NAMED(VK_PIPELINE_COMPILE_REQUIRED),
    SDFC_NAMED(VK_ERROR_VALIDATION_FAILED_EXT),
    SDFC_NAMED(VK_ERROR_INVALID_SHADER_NV),
};
#undef SDFC_NAMED

}  // namespace

std::string result_name(VkResult result) {
  for (const NamedResult& n : kResultNames)
    if (n.result == result) return std::string(n.name);
  return fmt::format("VkResult({})", static_cast<int>(result));
}

namespace {

std::string_view function_of(std::string_view call) { return call.substr(0, call.find('(')); }

// What the code means to someone rendering a scene, for the codes that are not a bug in sdfc.
std::string_view advice(VkResult result) {
  switch (result) {
    case VK_ERROR_DEVICE_LOST:
      return ": the GPU device was lost (the driver reset it after a hang or a fault, or it was removed); "
             "nothing was written. Run again; if it repeats, lower 'max_steps' or '--size', or check the driver";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY:
      return ": the GPU is out of memory; nothing was written. Try a smaller '--size' or close other GPU programs";
    case VK_ERROR_OUT_OF_HOST_MEMORY:
      return ": the system is out of memory; nothing was written. Try a smaller '--size'";
    default:
      return "";
  }
}

struct InjectedFault {
  std::string function;
  VkResult result = VK_SUCCESS;
};

InjectedFault read_injected_fault() {
  const char* spec = std::getenv("SDFC_FAIL_VULKAN_CALL");
  if (!spec) return {};
  const std::string_view text(spec);
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos) return {};
  const std::string_view code = text.substr(colon + 1);
  for (const NamedResult& n : kResultNames)
    if (n.name == code) return {std::string(text.substr(0, colon)), n.result};
  return {};
}

}  // namespace

VkResult injected_fault(std::string_view call) {
  static const InjectedFault fault = read_injected_fault();
  static std::atomic<bool> fired{false};
  if (fault.result == VK_SUCCESS || function_of(call) != fault.function || fired.exchange(true)) return VK_SUCCESS;
  return fault.result;
}

void check(VkResult result, std::string_view call) {
  if (result == VK_SUCCESS) return;
  throw VulkanError(fmt::format("{} failed: {}{}", function_of(call), result_name(result), advice(result)), result);
}

}  // namespace sdfc::rt
