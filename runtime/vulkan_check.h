// Every VkResult goes through VK_CHECK, so a failing Vulkan call can never be
// ignored: it becomes a VulkanError naming the call and the result code.
#pragma once
#include <stdexcept>
#include <string>
#include <string_view>
#include <vulkan/vulkan.h>

namespace sdfc::rt {

class VulkanError : public std::runtime_error {
 public:
  VulkanError(const std::string& message, VkResult result)
      : std::runtime_error(message), result_(result) {}
  VkResult result() const noexcept { return result_; }

 private:
  VkResult result_;
};

// "VK_ERROR_DEVICE_LOST"; "VkResult(<n>)" for a code this table does not know.
std::string result_name(VkResult result);

// Throws VulkanError("<function> failed: <result>") unless `result` is VK_SUCCESS,
// with what it means for the user where that is known (a lost device, no memory).
// `call` is the call's source text; only the function name before '(' is kept.
void check(VkResult result, std::string_view call);

// Fault injection, so the paths for faults no test driver produces (a lost
// device, exhausted GPU memory) are tested: with
//   SDFC_FAIL_VULKAN_CALL=vkQueueSubmit:VK_ERROR_DEVICE_LOST
// the first such call is not made and reads as that result. VK_SUCCESS otherwise.
VkResult injected_fault(std::string_view call);

}  // namespace sdfc::rt

// The call is skipped when a fault is injected for it: no half-made object to leak.
#define VK_CHECK(call)                                                                    \
  ::sdfc::rt::check(                                                                      \
      [&]() -> VkResult {                                                                 \
        if (const VkResult fault = ::sdfc::rt::injected_fault(#call); fault != VK_SUCCESS) \
          return fault;                                                                   \
        return (call);                                                                    \
      }(),                                                                                \
      #call)
