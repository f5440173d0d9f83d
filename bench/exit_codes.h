// sdfc-bench's exit codes (as sdfr's), and the one place that turns an
// escaped exception into one.
#pragma once
#include <cstdio>
#include <exception>

#include <fmt/format.h>

#include "vulkan_check.h"

namespace sdfc::bench {

constexpr int kOk = 0;
constexpr int kUserError = 1;  // also: some scene or combination failed to compile or render
constexpr int kVulkanError = 2;
constexpr int kValidationFailed = 3;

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
