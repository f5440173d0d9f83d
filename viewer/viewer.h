// The viewer: a window (or an offscreen image) that shows the scene file as
// it is saved. See README.md ("Live editing") for what a user does with it.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <utility>
#include <vector>

#include "vulkan_context.h"

namespace sdfc::view {

// Whether to show the interpreter while the specialized shader compiles.
enum class Preview { Auto, On, Off };  // Auto: on for GPUs, off for CPU devices

struct ViewerOptions {
  std::filesystem::path scene;
  std::uint32_t width = 960, height = 720;
  // No window: render into an image only (machines without a display; the
  // script and --screenshot still work).
  bool offscreen = false;
  std::optional<std::filesystem::path> script;
  // Write the view as a PNG once the specialized shader shows, then quit.
  std::optional<std::filesystem::path> screenshot;
  // Edit latencies as JSON when the viewer quits (the table goes to stdout).
  std::optional<std::filesystem::path> latency_json;
  std::string view = "shaded";
  Preview preview = Preview::Auto;
  bool optimize = true;
  // --quality, --epsilon, ...: knobs by their render { } names, over the file's (api::Options::quality).
  std::vector<std::pair<std::string, std::string>> quality;
  rt::DevicePreference device = rt::DevicePreference::Auto;
  bool validation = false;
  // Start the scene's animation at this instant, paused (else at 0, playing
  // in a window; offscreen the clock stands still unless a script moves it).
  std::optional<double> time;
};

// Runs until the window closes, the script quits or the screenshot is
// written. Returns the exit status: 0, 1 for a failed script step or
// screenshot, 2 for a Vulkan or window failure, 3 for validation messages.
int run_viewer(const ViewerOptions& options);

}  // namespace sdfc::view
