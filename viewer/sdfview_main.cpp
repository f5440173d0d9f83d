// sdfview: the hot-reload viewer. Only parses flags; the viewer is sdfc_viewer.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "shell/exit_codes.h"
#include "shell/quality_flags.h"
#include "image_output.h"
#include "viewer.h"
#include "vulkan_context.h"

int main(int argc, char** argv) {
  sdfc::view::ViewerOptions options;
  std::string size = "960x720";
  std::string device = "auto";
  std::string script, screenshot, latency_json;
  std::string preview = "auto";
  int opt_level = 1;

  CLI::App app{"Shows a signed-distance scene and redraws it whenever the file is saved."};
  app.add_option("scene", options.scene, "scene.sdf")->required()->check(CLI::ExistingFile);
  app.add_option("--size", size, "window (or offscreen image) size WxH")->capture_default_str();
  app.add_option("--view", options.view, std::string(sdfc::rt::kViewModeNames))->capture_default_str();
  app.add_option("--script", script, "run the steps in this file (see README: Live editing)")
      ->check(CLI::ExistingFile);
  app.add_option("--screenshot", screenshot, "write the view as a PNG once the specialized shader shows, then quit");
  app.add_option("--time", options.time, "start the scene's animation at this instant (seconds), paused");
  app.add_flag("--offscreen", options.offscreen, "no window: render into an image (with --script or --screenshot)");
  app.add_option("--latency-json", latency_json, "write the edit-to-frame latencies as JSON on quitting");
  app.add_option("--preview", preview,
                 "auto | on | off: show the interpreter while the specialized shader compiles (auto: on GPUs only)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "on", "off"}));
  app.add_option("-O", opt_level, "-O0: no IR passes, no spirv-opt")->capture_default_str()->check(CLI::Range(0, 1));
  app.add_option("--device", device, "auto | gpu | cpu (auto defers to SDFC_DEVICE)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "gpu", "cpu"}));
  app.add_flag("--validation", options.validation, "Khronos validation layer; any message makes the exit code 4");
  sdfc::cli::add_quality_flags(app, [&options](const std::string& knob, const std::string& value) {
    std::string error = sdfc::api::check_quality_knob(knob, value);
    if (error.empty()) options.quality.emplace_back(knob, value);
    return error;
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? sdfc::cli::kOk : sdfc::cli::kUsageError;
  }

  const std::optional<sdfc::rt::ImageSize> parsed = sdfc::rt::parse_image_size(size);
  if (!parsed) {
    fmt::print(stderr, "sdfview: error: --size must be WxH with positive integers (got '{}')\n", size);
    return sdfc::cli::kUsageError;
  }
  options.width = parsed->width;
  options.height = parsed->height;
  if (!script.empty()) options.script = script;
  if (!screenshot.empty()) options.screenshot = screenshot;
  if (!latency_json.empty()) options.latency_json = latency_json;
  options.preview = preview == "on"    ? sdfc::view::Preview::On
                    : preview == "off" ? sdfc::view::Preview::Off
                                       : sdfc::view::Preview::Auto;
  options.optimize = opt_level > 0;
  options.device = *sdfc::rt::parse_device_preference(device);
  return sdfc::view::run_viewer(options);
}
