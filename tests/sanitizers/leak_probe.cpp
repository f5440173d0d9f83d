// A test-only program for tests/sanitizers/leak_check_test.sh: it leaks on
// purpose, or not, with or without a Vulkan render on lavapipe first, so the
// test can show that LeakSanitizer with tools/sanitizers/lsan.supp still
// fails a leak in our code and lets the driver's own leaks pass.
//   leak_probe clean|leak|render|render-then-leak|driver-leak
#include <cstdio>
#include <cstring>
#include <exception>
#include <span>

#include <sdfc/sdfc.h>

#include "compute_pipeline.h"
#include "interface.h"
#include "renderer.h"
#include "vulkan_context.h"

namespace {

// Kept out of line and named, so the report's stack shows where it came from.
[[gnu::noinline]] void leak_on_purpose() {
  volatile char* lost = new char[200];
  lost[0] = 1;  // the pointer goes out of scope: a direct leak of 200 bytes
}

// One small validated render on lavapipe: the driver, the loader and the
// validation layer are loaded, used and unloaded as in every runtime test.
int render() {
  sdfc::api::Result compiled = sdfc::api::compile_source("sphere { radius 1 }", "probe.sdf");
  if (compiled.spirv.empty()) {
    std::fputs(compiled.diagnostics_text.c_str(), stderr);
    return 1;
  }
  sdfc::rt::VulkanContext context({.device = sdfc::rt::DevicePreference::Cpu, .validation = true});
  {
    sdfc::rt::ComputePipeline pipeline(context, compiled.spirv);
    sdfc::rt::Renderer renderer(context, pipeline);
    sdfc::rt::Frame frame = renderer.render(16, 16, sdfc::iface::kViewShaded, 2);
    if (frame.pixels.empty()) return 1;
  }
  return context.validation_messages().empty() ? 0 : 1;
}

// A leak inside the driver, made deterministic: lavapipe allocates a VkBuffer
// with malloc and frees it only in vkDestroyBuffer, which never comes. No
// validation layer here: it would (rightly) report the buffer at
// vkDestroyDevice, and that is how the suite catches a Vulkan object that
// our code forgets (tests run with validation on).
int leak_in_driver() {
  sdfc::rt::VulkanContext context({.device = sdfc::rt::DevicePreference::Cpu, .validation = false});
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 256;
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer forgotten = VK_NULL_HANDLE;
  return vkCreateBuffer(context.device(), &info, nullptr, &forgotten) == VK_SUCCESS ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const char* mode = argc > 1 ? argv[1] : "";
  try {
    if (std::strcmp(mode, "clean") == 0) return 0;
    if (std::strcmp(mode, "leak") == 0) return leak_on_purpose(), 0;
    if (std::strcmp(mode, "render") == 0) return render();
    if (std::strcmp(mode, "driver-leak") == 0) return leak_in_driver();
    if (std::strcmp(mode, "render-then-leak") == 0) {
      if (int status = render(); status != 0) return status;
      leak_on_purpose();
      return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "leak_probe: %s\n", e.what());
    return 1;
  }
  std::fputs("usage: leak_probe clean|leak|render|render-then-leak|driver-leak\n", stderr);
  return 2;
}
