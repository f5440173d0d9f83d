// sdfr: renders a scene (.sdf, compiled in-process) or a compiled shader (.spv)
// to a PNG. Only parses flags and reports; the work is in sdfc_runtime.
#include <charconv>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <sdfc/sdfc.h>

#include "compute_pipeline.h"
#include "frame_sequence.h"
#include "image_output.h"
#include "output_file.h"
#include "interface.h"
#include "render_stats.h"
#include "renderer.h"
#include "spirv_file.h"
#include "vulkan_check.h"
#include "vulkan_context.h"
#include "shell/error_limit_flag.h"
#include "shell/exit_codes.h"
#include "shell/quality_flags.h"

namespace {

namespace api = sdfc::api;

namespace rt = sdfc::rt;

// Exit codes.
using sdfc::cli::kInputError;
using sdfc::cli::kOk;
using sdfc::cli::kUsageError;
using sdfc::cli::kValidationFailed;
using sdfc::cli::kVulkanError;

struct Options {
  std::filesystem::path input;
  std::filesystem::path output;
  std::string size = "512x512";
  std::string view = "shaded";
  std::string device = "auto";
  bool validation = false;
  int frames = 1;
  int opt_level = 1;
  std::string backend = "specialized";
  std::vector<std::string> parameter_values;  // --param NAME=VALUE
  std::vector<std::pair<std::string, std::string>> quality;  // --quality, --epsilon, ...: (knob, value)
  std::size_t error_limit = api::Options{}.error_limit;     // -ferror-limit=N
  bool stats = false;
  std::optional<double> time;  // --time SECONDS
  bool animate = false;        // --animate: every frame of the scene's animation
};

// A CLI11 check from one of the parse_* functions: "" when it accepts the text.
template <typename Parse>
CLI::Validator accepted_by(Parse parse, std::string expected) {
  return CLI::Validator(
      [parse, expected](const std::string& text) {
        return parse(text) ? std::string() : fmt::format("must be {} (got '{}')", expected, text);
      },
      "");
}

struct Shader {
  std::vector<std::uint32_t> spirv;
  std::vector<std::byte> scene_buffer;  // the interpreter's scene or a scene table: bound at iface::kSceneBinding
  std::vector<float> parameters;        // the scene's live `param` defaults (a .spv has none recorded)
  // --stats of a scene: the instrumented build (evaluations per pixel); empty otherwise.
  std::vector<std::uint32_t> instrumented_spirv;
  std::vector<std::byte> instrumented_scene_buffer;
  api::Animation animation;  // the scene's animation block (frames == 0: none)
};

// The scene buffer sdfc wrote beside a compiled shader (<shader>.scene): the
// interpreter's scene, checked against its layout, or a specialized shader's
// scene table. Empty after printing why there is none.
std::vector<std::byte> load_scene_buffer(const std::filesystem::path& shader, std::span<const std::uint32_t> spirv,
                                         bool interpreter) {
  const std::filesystem::path path = shader.string() + ".scene";
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    fmt::print(stderr, "error: '{}' reads a {}; '{}' (written by sdfc beside it) cannot be read\n", shader.string(),
               interpreter ? "scene buffer" : "scene table", path.string());
    return {};
  }
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const auto* begin = reinterpret_cast<const std::byte*>(text.data());
  api::SidecarContents read =
      api::read_sidecar(std::span<const std::byte>(begin, text.size()), spirv, interpreter, path.string(), shader.string());
  if (!read.error.empty()) fmt::print(stderr, "error: {}\n", read.error);
  return std::move(read.scene_buffer);
}

// The shader (and for the interpreter its scene buffer), or nullopt after
// printing why there is none.
std::optional<Shader> load_shader(const Options& options) {
  const bool interpret = options.backend == "interpret";
  if (options.input.extension() == ".sdf") {
    api::Options compile_options;
    compile_options.error_limit = options.error_limit;
    compile_options.optimize = options.opt_level > 0;
    if (interpret) compile_options.backend = api::Backend::Interpret;
    compile_options.parameters = options.parameter_values;
    compile_options.quality = options.quality;
    compile_options.count_evaluations = *rt::parse_view_mode(options.view) == sdfc::iface::kViewEvaluations;
    api::Result compiled = api::compile_file(options.input.string(), compile_options);
    fmt::print(stderr, "{}", compiled.diagnostics_text);
    if (!compiled.ok) return std::nullopt;
    fmt::print("compile: {:.3f} ms\n", compiled.timings.total_ms());
    fmt::print("quality {}\n", compiled.quality_summary);
    Shader shader{std::move(compiled.spirv), std::move(compiled.scene_buffer), std::move(compiled.parameter_values)};
    shader.animation = compiled.animation;
    // The interpreter's scene buffer holds every live value baked at its
    // default: its clock would stand still at 0.
    if ((options.time || options.animate) && interpret) {
      fmt::print(stderr, "error: {} needs the specialized shader: the interpreter bakes live values, time included, into its "
                         "scene buffer (drop --backend interpret)\n",
                 options.animate ? "--animate" : "--time");
      return std::nullopt;
    }
    if ((options.time || options.animate) && compiled.animation.frames == 0) {
      fmt::print(stderr, "error: {} needs a scene that moves: '{}' has no 'animation {{ duration SECONDS }}' block\n",
                 options.animate ? "--animate" : "--time", options.input.string());
      return std::nullopt;
    }
    if (options.time && !(*options.time >= 0 && *options.time <= compiled.animation.duration)) {
      fmt::print(stderr, "error: --time {} is outside the scene's animation, [0, {}] seconds\n", *options.time,
                 compiled.animation.duration);
      return std::nullopt;
    }
    if (options.time) shader.parameters = api::parameters_at_time(shader.animation, shader.parameters, *options.time);
    if (options.stats && !compile_options.count_evaluations) {
      compile_options.count_evaluations = true;
      api::Result counted = api::compile_file(options.input.string(), compile_options);
      if (!counted.ok) return std::nullopt;  // its diagnostics were the first compile's
      shader.instrumented_spirv = std::move(counted.spirv);
      shader.instrumented_scene_buffer = std::move(counted.scene_buffer);
    }
    return shader;
  }
  if (!options.quality.empty()) {
    std::string given;
    for (const auto& [knob, value] : options.quality) given += fmt::format("{}{}={}", given.empty() ? "" : " ", knob, value);
    fmt::print(stderr, "error: quality flags ({}) need the scene (.sdf): a compiled shader has its settings baked in\n", given);
    return std::nullopt;
  }
  if (*rt::parse_view_mode(options.view) == sdfc::iface::kViewEvaluations) {
    fmt::print(stderr, "error: --view evaluations needs the scene (.sdf): it renders an instrumented build of it\n");
    return std::nullopt;
  }
  if (!options.parameter_values.empty() || options.time || options.animate) {
    fmt::print(stderr, "error: {} needs the scene (.sdf): a compiled shader does not record its parameters\n",
               !options.parameter_values.empty() ? "--param" : options.time ? "--time" : "--animate");
    return std::nullopt;
  }
  rt::SpirvFile file = rt::load_spirv_file(options.input);
  if (!file.ok()) {
    fmt::print(stderr, "error: {}\n", file.error);
    return std::nullopt;
  }
  // Drivers may crash rather than fail on a malformed module: reject it here.
  if (const std::string error = api::validate_spirv(file.words); !error.empty()) {
    fmt::print(stderr, "error: '{}' is not a valid SPIR-V module:\n{}", options.input.string(), error);
    return std::nullopt;
  }
  if (!api::is_sdfc_shader(file.words)) {
    fmt::print(stderr, "error: '{}' is not a shader sdfc wrote: no compute entry point with the output buffer at binding {}\n",
               options.input.string(), sdfc::iface::kOutputBinding);
    return std::nullopt;
  }
  Shader shader{std::move(file.words), {}};
  // The interpreter's shader, or a specialized one with a scene table (large unions as data).
  if (interpret || api::reads_scene_buffer(shader.spirv)) {
    shader.scene_buffer = load_scene_buffer(options.input, shader.spirv, interpret);
    if (shader.scene_buffer.empty()) return std::nullopt;
  }
  return shader;
}

// Pipeline and renderer live only inside this function, so that any validation
// messages their destruction triggers are recorded before the caller checks.
int render_to_png(const rt::VulkanContext& context, const Shader& shader, const Options& options, rt::ImageSize size) {
  const rt::ComputePipeline pipeline(context, shader.spirv, rt::bindings_for(shader.scene_buffer));
  fmt::print("pipeline creation: {:.3f} ms\n", pipeline.creation_ms());

  rt::Renderer renderer(context, pipeline, shader.scene_buffer);
  renderer.set_parameters(shader.parameters);
  const std::uint32_t view = *rt::parse_view_mode(options.view);  // validated by CLI11
  const rt::Frame frame = renderer.render(size.width, size.height, view, options.frames);
  if (frame.gpu_ms.empty())
    fmt::print("gpu time: unavailable (the queue has no timestamp support)\n");
  else if (options.frames > 1)
    fmt::print("gpu time: {:.3f} ms (median of {} frames)\n", frame.median_gpu_ms(), options.frames);
  else
    fmt::print("gpu time: {:.3f} ms\n", frame.median_gpu_ms());

  fmt::print("exhausted rays: {} primary ({:.3f} %), {} shadow\n", frame.exhausted_primary,
             100 * frame.exhausted_primary_fraction(), frame.exhausted_shadow);
  if (frame.too_many_exhausted())
    fmt::print(stderr,
               "warning: {:.2f} % of primary rays ran out of march steps (shaded at their closest approach); "
               "raise 'render {{ max_steps ... }}' or see them with --view exhausted\n",
               100 * frame.exhausted_primary_fraction());
  if (rt::is_heat_view(view)) {
    const rt::HeatScale scale = rt::heat_scale(frame);
    fmt::print("{} per pixel: mean {:.1f}, max {:.0f} (the colours run from black at 0 to white at the max)\n",
               view == sdfc::iface::kViewSteps ? "march steps" : "primitive evaluations", scale.mean, scale.max);
  }
  if (options.stats) {
    // One more frame in the steps view, and the instrumented build's frame (a scene only).
    const rt::Frame steps = renderer.render(size.width, size.height, sdfc::iface::kViewSteps);
    std::optional<rt::Frame> counted;
    if (view == sdfc::iface::kViewEvaluations) {
      counted = frame;
    } else if (!shader.instrumented_spirv.empty()) {
      const rt::ComputePipeline counting(context, shader.instrumented_spirv, rt::bindings_for(shader.instrumented_scene_buffer));
      rt::Renderer counting_renderer(context, counting, shader.instrumented_scene_buffer);
      counting_renderer.set_parameters(shader.parameters);
      counted = counting_renderer.render(size.width, size.height, sdfc::iface::kViewShaded);
    }
    fmt::print("{}", rt::format_stats(rt::render_stats(frame, &steps, counted ? &*counted : nullptr)));
  }
  if (const std::size_t bad = rt::count_non_finite(frame); bad > 0)
    fmt::print(stderr, "warning: the shader wrote {} non-finite values\n", bad);

  if (const std::string error = rt::write_png(options.output, rt::to_rgba8(frame, view)); !error.empty()) {
    fmt::print(stderr, "error: {}\n", error);
    return kUsageError;
  }
  return kOk;
}

// "[=========>          ] 12/30 frames" on a terminal; elsewhere a line at every tenth.
void show_progress(std::uint32_t done, std::uint32_t total) {
  if (isatty(STDERR_FILENO)) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * done / total);
    fmt::print(stderr, "\r[{:=>{}}{:>{}}] {}/{} frames{}", filled > 0 ? ">" : "", filled, "", kWidth - filled, done, total,
               done == total ? "\n" : "");
  } else if (done == total || (done * 10 / total) != ((done - 1) * 10 / total)) {
    fmt::print(stderr, "frame {}/{}\n", done, total);
  }
}

// Every frame of the scene's animation, one pipeline for all: only the clock changes.
int render_animation(const rt::VulkanContext& context, const Shader& shader, const Options& options, rt::ImageSize size) {
  const api::Animation& a = shader.animation;
  std::string error;
  std::unique_ptr<rt::FrameSequence> sequence = rt::FrameSequence::open(options.output, {size.width, size.height, a.fps, a.loop}, error);
  if (!sequence) {
    fmt::print(stderr, "error: {}\n", error);
    return kUsageError;
  }
  const rt::ComputePipeline pipeline(context, shader.spirv, rt::bindings_for(shader.scene_buffer));
  fmt::print("pipeline creation: {:.3f} ms\n", pipeline.creation_ms());
  rt::Renderer renderer(context, pipeline, shader.scene_buffer);
  const std::uint32_t view = *rt::parse_view_mode(options.view);  // validated by CLI11
  const auto start = std::chrono::steady_clock::now();
  double gpu_ms = 0;
  std::uint64_t exhausted = 0, non_finite = 0;
  for (std::uint32_t i = 0; i < a.frames; ++i) {
    renderer.set_parameters(api::parameters_at_frame(a, shader.parameters, i));
    const rt::Frame frame = renderer.render(size.width, size.height, view);
    if (!frame.gpu_ms.empty()) gpu_ms += frame.median_gpu_ms();
    exhausted += frame.exhausted_primary;
    non_finite += rt::count_non_finite(frame);
    if (std::string e = sequence->add(i, rt::to_rgba8(frame, view)); !e.empty()) {
      fmt::print(stderr, "\nerror: frame {}: {}\n", i, e);
      return kUsageError;
    }
    show_progress(i + 1, a.frames);
  }
  if (std::string e = sequence->finish(); !e.empty()) {
    fmt::print(stderr, "error: {}\n", e);
    return kUsageError;
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("animation: {} frames ({} s at {} fps{}) in {:.2f} s -> {}\n", a.frames, a.duration, a.fps, a.loop ? ", looping" : "",
             wall_s, sequence->description());
  fmt::print("gpu time: {:.3f} ms in all, {:.3f} ms a frame\n", gpu_ms, gpu_ms / a.frames);
  fmt::print("exhausted rays: {} primary over all frames\n", exhausted);
  if (non_finite > 0) fmt::print(stderr, "warning: the shader wrote {} non-finite values\n", non_finite);
  return kOk;
}

int run(const Options& options) {
  const rt::ImageSize size = *rt::parse_image_size(options.size);  // validated by CLI11
  // Before any work: the picture must not land on the scene, the shader or its sidecar.
  std::filesystem::path sidecar = options.input;
  sidecar += ".scene";
  const std::filesystem::path inputs[] = {options.input, sidecar};
  if (std::string error = sdfc::check_output_path(options.output, inputs); !error.empty()) {
    fmt::print(stderr, "error: {}\n", error);
    return kUsageError;
  }
  const std::optional<Shader> shader = load_shader(options);
  if (!shader) return kInputError;

  const rt::VulkanContext context(
      {.device = *rt::parse_device_preference(options.device), .validation = options.validation});
  fmt::print("device: {}\n", context.device_name());
  int status = kOk;
  try {
    status = options.animate ? render_animation(context, *shader, options, size) : render_to_png(context, *shader, options, size);
  } catch (...) {
    rt::report_validation(context);  // often says why the driver call failed
    throw;
  }
  return rt::report_validation(context) ? kValidationFailed : status;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"Renders a signed-distance scene (.sdf) or a compiled shader (.spv) to a PNG."};
  app.add_option("input", options.input, "scene.sdf, or any other file as a SPIR-V binary")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("-o,--output", options.output, "PNG file to write (with --animate: frames/%04d.png, or a clip)")->required();
  app.add_option("--size", options.size, "image size WxH")
      ->capture_default_str()
      ->check(accepted_by(rt::parse_image_size, "WxH with positive integers, e.g. 512x512"));
  app.add_option("--view", options.view,
                 "shaded | distance | exhausted (shaded, rays out of steps in magenta) | normal (0.5 n + 0.5) | "
                 "steps (heat map of march steps) | evaluations (heat map of primitive evaluations, an instrumented build)")
      ->capture_default_str()
      ->check(accepted_by(rt::parse_view_mode, std::string(rt::kViewModeNames)));
  app.add_option("--device", options.device, "auto | gpu | cpu (auto defers to SDFC_DEVICE)")
      ->capture_default_str()
      ->check(accepted_by(rt::parse_device_preference, "auto, gpu or cpu"));
  app.add_flag("--validation", options.validation,
               "enable the Khronos validation layer; any message makes the exit code 4");
  app.add_option("--frames", options.frames, "frames to render; > 1 reports the median GPU time")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--backend", options.backend,
                 "specialized | interpret (the generic interpreter shader; for a .spv, reads <input>.scene)")
      ->capture_default_str()
      ->check(CLI::IsMember({"specialized", "interpret"}));
  app.add_option("--param", options.parameter_values,
                 "NAME=VALUE: a live parameter's value for this render (repeatable; within its declared range)");
  app.add_option("--time", options.time,
                 "render the scene's animation at this instant, in seconds (within its 'animation { duration }')");
  app.add_flag("--animate", options.animate,
               "render every frame of the scene's animation: -o frames/%04d.png (numbered PNGs), or -o clip.mp4 / clip.gif "
               "(encoded by ffmpeg)")
      ->excludes("--time")
      ->excludes("--frames");
  app.add_flag("--stats", options.stats,
               "report march steps and primitive evaluations per pixel (mean, p99), rays out of steps and rays that "
               "left max_distance (renders a steps-view frame and an instrumented build)");
  sdfc::cli::add_quality_flags(app, [&options](const std::string& knob, const std::string& value) {
    std::string error = api::check_quality_knob(knob, value);
    if (error.empty()) options.quality.emplace_back(knob, value);
    return error;
  });
  app.add_option("-O", options.opt_level, "-O0 skips spirv-opt when compiling a .sdf")
      ->capture_default_str()
      ->check(CLI::Range(0, 1));

  app.footer("Also: -ferror-limit=N  stop showing errors after N (default 20; 0: no limit)");
  sdfc::cli::ErrorLimitFlag limit_flag = sdfc::cli::take_error_limit(argc, argv, options.error_limit);
  try {
    if (!limit_flag.error.empty()) throw CLI::ValidationError(limit_flag.error);
    app.parse(static_cast<int>(limit_flag.rest.size()), limit_flag.rest.data());
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kUsageError;  // --help is not an error
  }

  try {
    return run(options);
  } catch (const rt::VulkanError& e) {
    fmt::print(stderr, "vulkan error: {}\n", e.what());
    return kVulkanError;
  } catch (const std::invalid_argument& e) {  // e.g. a size the device cannot hold
    fmt::print(stderr, "error: {}\n", e.what());
    return kUsageError;
  } catch (const std::bad_alloc&) {  // the host's share of a large picture
    fmt::print(stderr, "error: out of memory; nothing was written. Try a smaller '--size'\n");
    return kVulkanError;
  } catch (const std::exception& e) {  // anything else failed at run time, not in the user's input
    fmt::print(stderr, "error: {}\n", e.what());
    return kVulkanError;
  }
}
