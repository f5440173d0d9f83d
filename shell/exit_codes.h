// The exit status of every sdfc program (sdfc, sdfr, sdfview, sdfc-bench),
// documented in the README: one table, so scripts can tell the cases apart.
#pragma once

namespace sdfc::cli {

constexpr int kOk = 0;
constexpr int kInputError = 1;        // the scene has errors (or a render failed its own checks)
constexpr int kUsageError = 2;        // a bad command line, or a file that cannot be read or written
constexpr int kVulkanError = 3;       // no suitable device, or a Vulkan call failed
constexpr int kValidationFailed = 4;  // the Khronos validation layer reported a message

}  // namespace sdfc::cli
