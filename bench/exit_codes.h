// sdfc-bench's exit codes (shell/exit_codes.h), and the one place that turns an
// escaped exception into one.
#pragma once
#include <cstdio>
#include <exception>

#include <fmt/format.h>

#include "shell/exit_codes.h"
#include "vulkan_check.h"

namespace sdfc::bench {

// shell/exit_codes.h's; kInputError also when some scene or combination failed to compile or render.
using cli::kInputError;
using cli::kOk;
using cli::kUsageError;
using cli::kValidationFailed;
using cli::kVulkanError;

// run(), with a Vulkan failure or anything else that escapes it reported as kVulkanError.
template <typename Run>
int run_reporting_errors(Run run) {
  try {
    return run();
  } catch (const rt::VulkanError& e) {
    fmt::print(stderr, "vulkan error: {}\n", e.what());
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
  }
  return kVulkanError;
}

}  // namespace sdfc::bench
