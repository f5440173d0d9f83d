// sdfc-bench: compiles a fixed set of generated scenes with each variant,
// renders them at each resolution on one Vulkan device and reports GPU time,
// primitive evaluations per pixel, the compile-time split, pipeline creation
// time and SPIR-V size: a table on stdout, results.json, results.csv, a plot
// of GPU time against primitive count, and each scene's .sdf and PNG.
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <tuple>
#include <limits>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "compute_pipeline.h"
#include "exit_codes.h"
#include "image_output.h"
#include "lists.h"
#include "interface.h"
#include "renderer.h"
#include "results.h"
#include "scenes.h"
#include "sweep.h"
#include "timing_stats.h"
#include "targets.h"
#include "variants.h"
#include "vulkan_check.h"
#include "vulkan_context.h"
#include "warm_up.h"

namespace {

namespace fs = std::filesystem;
namespace rt = sdfc::rt;
namespace bench = sdfc::bench;
namespace iface = sdfc::iface;

using bench::kOk;
using bench::kInputError;
using bench::kUsageError;
using bench::kValidationFailed;

struct Options {
  std::string device = "auto";
  fs::path out = "bench-out";
  std::string sizes = "512x512,1920x1080";
  int frames = 20;
  int warmup = 3;
  std::string scenes;  // default: all
  std::string variants = "O0,O,interpret";
  int compile_repetitions = 3;
  bool quick = false;
  bool validation = false;
  bool scenes_only = false;  // --write-scenes: the .sdf files, nothing measured
};

// --quick: small images, few frames, one compile each; explicit flags still win.
constexpr const char* kQuickSizes = "128x128,256x144";
constexpr int kQuickFrames = 3;
constexpr int kQuickWarmup = 1;
constexpr int kQuickCompileRepetitions = 1;
// grid1024 takes minutes per pipeline and per frame on lavapipe: not in --quick.
constexpr const char* kQuickScenes = "seed,grid16,grid64,grid256,repetition,smooth_blobs";
// Compiles of one scene and variant stop repeating once they took this long together.
constexpr double kCompileBudgetMs = 3000;

struct ImageSize {
  std::uint32_t width, height;
  std::string text() const { return fmt::format("{}x{}", width, height); }
};

using bench::split;

std::optional<std::uint32_t> parse_positive(std::string_view text) {
  std::uint32_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value == 0) return std::nullopt;
  return value;
}

std::optional<std::vector<ImageSize>> parse_sizes(std::string_view text) {
  std::vector<ImageSize> sizes;
  for (const std::string& item : split(text, ',')) {
    const auto x = item.find('x');
    if (x == std::string::npos) return std::nullopt;
    const auto w = parse_positive(std::string_view(item).substr(0, x));
    const auto h = parse_positive(std::string_view(item).substr(x + 1));
    if (!w || !h) return std::nullopt;
    sizes.push_back({*w, *h});
  }
  if (sizes.empty()) return std::nullopt;
  return sizes;
}

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? std::string(separator) : "") + items[i];
  return s;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

void progress(const std::string& line) {
  fmt::print(stderr, "{}\n", line);
  std::fflush(stderr);
}

std::string write_file(const fs::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  return out ? "" : fmt::format("cannot write '{}'", path.string());
}

// Per stage, the median over the repetitions.
sdfc::api::Timings median_timings(const std::vector<sdfc::api::Timings>& runs) {
  auto median_of = [&](double sdfc::api::Timings::*member) {
    std::vector<double> values;
    for (const auto& t : runs) values.push_back(t.*member);
    return rt::quantile(values, 0.5);
  };
  sdfc::api::Timings t;
  t.frontend_ms = median_of(&sdfc::api::Timings::frontend_ms);
  t.passes_ms = median_of(&sdfc::api::Timings::passes_ms);
  t.codegen_ms = median_of(&sdfc::api::Timings::codegen_ms);
  t.glslang_ms = median_of(&sdfc::api::Timings::glslang_ms);
  t.spirv_opt_ms = median_of(&sdfc::api::Timings::spirv_opt_ms);
  t.spirv_val_ms = median_of(&sdfc::api::Timings::spirv_val_ms);
  return t;
}

// From a frame of an instrumented build: the means of channel 0 (primitive
// evaluations) and channel 1 (bounding-sphere tests), and the fraction of hits.
struct EvaluationStats {
  double evaluations = 0, bound_tests = 0, hit_fraction = 0;
};

EvaluationStats evaluation_stats(const rt::Frame& frame) {
  const std::size_t pixels = std::size_t{frame.width} * frame.height;
  double evaluations = 0, tests = 0;
  std::size_t hits = 0;
  for (std::size_t i = 0; i < pixels; ++i) {
    evaluations += frame.pixels[4 * i];
    tests += frame.pixels[4 * i + 1];
    hits += frame.pixels[4 * i + 3] >= 0 ? 1 : 0;
  }
  const auto n = static_cast<double>(pixels);
  return {evaluations / n, tests / n, static_cast<double>(hits) / n};
}

// A prepared shader as a pipeline and renderer (both live in the optionals).
void make_renderer(const rt::VulkanContext& context, const bench::PreparedShader& shader,
                   std::optional<rt::ComputePipeline>& pipeline, std::optional<rt::Renderer>& renderer) {
  pipeline.emplace(context, shader.spirv, rt::bindings_for(shader.scene_buffer));
  renderer.emplace(context, *pipeline, shader.scene_buffer);
}

struct Run {
  const Options& options;
  const std::vector<ImageSize>& sizes;
  const std::vector<bench::Variant>& variants;
  const rt::VulkanContext& context;
  std::vector<bench::Result> results;
  bool wrote_image = false;  // for the current scene
};

// Everything for one scene x variant: one row per size appended to run.results.
void measure(Run& run, const bench::Scene& scene, const bench::Variant& variant, std::size_t index,
             std::size_t total) {
  const Options& options = run.options;
  const std::string tag = fmt::format("[{}/{}] {} {}", index, total, scene.name, variant.name);
  bench::Result base;
  base.scene = scene.name;
  base.primitives = scene.primitives;
  base.grid = scene.grid;
  base.variant = variant.name;
  auto fail_all = [&](const std::string& error) {
    progress(fmt::format("{}: FAILED: {}", tag, error));
    for (const ImageSize& size : run.sizes) {
      bench::Result r = base;
      r.width = size.width, r.height = size.height;
      r.ok = false;
      r.error = error;
      run.results.push_back(r);
    }
  };

  progress(fmt::format("{}: compiling", tag));
  std::optional<bench::PreparedShader> shader;
  std::vector<sdfc::api::Timings> timings;
  double compile_ms = 0;
  // Up to --compile-reps compiles, but no more once they took kCompileBudgetMs
  // together: the largest scenes take tens of seconds each at -O.
  for (int rep = 0; rep < options.compile_repetitions && (rep == 0 || compile_ms < kCompileBudgetMs); ++rep) {
    shader = variant.prepare(scene, false);
    if (!shader || !shader->ok) break;
    if (shader->timings) {
      timings.push_back(*shader->timings);
      compile_ms += shader->timings->total_ms();
    }
  }
  if (!shader) return fail_all("the variant has no shader for this scene");
  if (!shader->ok) return fail_all(shader->error);
  if (!timings.empty()) base.compile = median_timings(timings);
  base.compile_repetitions = static_cast<int>(timings.size());
  if (!timings.empty())
    progress(fmt::format("{}: compiled in {:.1f} ms (median of {})", tag, base.compile->total_ms(), timings.size()));
  base.spirv_bytes = shader->spirv.size() * sizeof(std::uint32_t);
  base.grid_build_ms = shader->grid_build_ms;
  base.grid_bytes = shader->grid_bytes;

  try {
    std::optional<rt::ComputePipeline> pipeline;
    std::optional<rt::Renderer> renderer;
    make_renderer(run.context, *shader, pipeline, renderer);
    base.pipeline_ms = pipeline->creation_ms();

    std::optional<rt::ComputePipeline> counting_pipeline;
    std::optional<rt::Renderer> counting_renderer;
    if (std::optional<bench::PreparedShader> counting = variant.prepare(scene, true)) {
      if (!counting->ok) return fail_all("instrumented build: " + counting->error);
      make_renderer(run.context, *counting, counting_pipeline, counting_renderer);
    }

    for (std::size_t s = 0; s < run.sizes.size(); ++s) {
      const ImageSize size = run.sizes[s];
      bench::Result r = base;
      r.width = size.width, r.height = size.height;
      progress(fmt::format("{} {}: {} warm-up + {} timed frames", tag, size.text(), options.warmup, options.frames));
      bench::warm_up_clocks(*renderer, size.width, size.height, options.warmup);
      const rt::Frame timed = renderer->render(size.width, size.height, iface::kViewShaded, options.frames, false);
      r.gpu_ms = rt::summarize(timed.gpu_ms);

      // One read-back frame: NaN check, and the scene's picture at the first size.
      const rt::Frame image = renderer->render(size.width, size.height, iface::kViewShaded, 1, true);
      r.non_finite = rt::count_non_finite(image);
      if (r.non_finite > 0) progress(fmt::format("{}: warning: {} non-finite values", tag, r.non_finite));
      r.exhausted_fraction = image.exhausted_primary_fraction();
      r.exhausted_shadow = image.exhausted_shadow;
      if (image.too_many_exhausted())
        progress(fmt::format("{}: warning: {:.2f} % of primary rays ran out of steps", tag, 100 * r.exhausted_fraction));
      if (s == 0 && !run.wrote_image) {
        const fs::path png = options.out / "scenes" / (scene.name + ".png");
        if (const std::string error = rt::write_png(png, rt::to_rgba8(image, iface::kViewShaded)); !error.empty())
          progress(fmt::format("{}: {}", tag, error));
        run.wrote_image = true;
      }

      if (counting_renderer) {
        const rt::Frame shaded = counting_renderer->render(size.width, size.height, iface::kViewShaded, 1, true);
        const EvaluationStats stats = evaluation_stats(shaded);
        r.evals_per_pixel = stats.evaluations;
        r.bound_tests_per_pixel = stats.bound_tests;
        r.hit_fraction = stats.hit_fraction;
        const rt::Frame march = counting_renderer->render(size.width, size.height, iface::kViewDistance, 1, true);
        r.march_evals_per_pixel = evaluation_stats(march).evaluations;
        if (r.hit_fraction == 0) progress(fmt::format("{}: warning: no primary ray hit anything", tag));
      } else {
        r.evals_per_pixel = r.march_evals_per_pixel = r.bound_tests_per_pixel = r.hit_fraction =
            std::numeric_limits<double>::quiet_NaN();
      }
      r.ok = true;
      progress(fmt::format("{} {}: gpu {} ms (median), {:.1f} evaluations/pixel", tag, size.text(),
                           std::isfinite(r.gpu_ms.median) ? fmt::format("{:.3f}", r.gpu_ms.median) : "n/a",
                           r.evals_per_pixel));
      run.results.push_back(r);
    }
  } catch (const rt::VulkanError& e) {
    fail_all(fmt::format("vulkan: {}", e.what()));
  } catch (const std::invalid_argument& e) {  // e.g. a size the device cannot hold
    fail_all(e.what());
  }
}

// Compiles the warm-up scene with every variant and renders it once, so that
// one-time costs (glslang's initialization, the driver's first pipeline) are
// not charged to the first measured scene. Records glslang's time for the
// process's first compile and for the same compile once warm.
void warm_up(const rt::VulkanContext& context, const std::vector<bench::Variant>& variants, bench::RunInfo& info) {
  const bench::Scene scene = bench::warm_up_scene();
  info.first_glslang_ms = info.warm_glslang_ms = std::numeric_limits<double>::quiet_NaN();
  for (const bench::Variant& variant : variants)
    for (const bool instrumented : {false, false, true}) {
      const std::optional<bench::PreparedShader> shader = variant.prepare(scene, instrumented);
      if (!shader || !shader->ok) continue;
      if (shader->timings && &variant == &variants.front() && !instrumented)
        (std::isnan(info.first_glslang_ms) ? info.first_glslang_ms : info.warm_glslang_ms) = shader->timings->glslang_ms;
      std::optional<rt::ComputePipeline> pipeline;
      std::optional<rt::Renderer> renderer;
      make_renderer(context, *shader, pipeline, renderer);
      renderer->render(64, 64, iface::kViewShaded, 1, true);
      info.staged_output = renderer->staged_output();  // the same for every renderer on this device
    }
}

// results.json and results.csv (bench/plot-bench.py draws the plot from the JSON); the problems, if any.
std::vector<std::string> write_outputs(const fs::path& out, const bench::RunInfo& info,
                                       const std::vector<bench::Result>& results) {
  std::vector<std::string> problems;
  if (auto m = bench::write_json(out / "results.json", info, results); !m.empty()) problems.push_back(m);
  if (auto m = bench::write_csv(out / "results.csv", results); !m.empty()) problems.push_back(m);
  return problems;
}


int run(const Options& options) {
  const std::vector<ImageSize> sizes = *parse_sizes(options.sizes);  // validated by CLI11
  std::vector<bench::Scene> scenes;
  for (const std::string& name : split(options.scenes, ',')) {
    std::optional<bench::Scene> scene = bench::make_scene(name);
    if (!scene) {
      fmt::print(stderr, "error: unknown scene '{}' (known: {}, or gridN for any N)\n", name,
                 join(bench::default_scene_names(), ", "));
      return kUsageError;
    }
    scenes.push_back(std::move(*scene));
  }
  std::vector<bench::Variant> variants;
  for (const std::string& id : split(options.variants, ',')) {
    std::optional<bench::Variant> variant = bench::make_variant(id);
    if (!variant) {
      fmt::print(stderr, "error: unknown variant '{}' (known: {})\n", id, join(bench::known_variant_ids(), ", "));
      return kUsageError;
    }
    variants.push_back(std::move(*variant));
  }
  if (scenes.empty() || variants.empty()) {
    fmt::print(stderr, "error: no scenes or no variants to run\n");
    return kUsageError;
  }

  std::error_code error;
  fs::create_directories(options.out / "scenes", error);
  if (error) {
    fmt::print(stderr, "error: cannot create '{}': {}\n", (options.out / "scenes").string(), error.message());
    return kUsageError;
  }
  for (const bench::Scene& scene : scenes)
    if (const std::string message = write_file(options.out / "scenes" / (scene.name + ".sdf"), scene.source);
        !message.empty()) {
      fmt::print(stderr, "error: {}\n", message);
      return kUsageError;
    }
  if (options.scenes_only) {
    fmt::print("wrote {} scene(s) to {}\n", scenes.size(), (options.out / "scenes").string());
    return kOk;
  }

  const rt::VulkanContext context(
      {.device = *rt::parse_device_preference(options.device), .validation = options.validation});
  bench::RunInfo info;
  info.device = context.device_name();
  info.device_type = context.device_type_name();
  info.timestamps = context.timestamp_valid_bits() > 0;
  info.validation = context.validation_enabled();
  info.frames = options.frames;
  info.warmup = options.warmup;
  info.compile_repetitions = options.compile_repetitions;
  for (const ImageSize& size : sizes) info.sizes.push_back(size.text());
  for (const bench::Variant& variant : variants) info.variants.push_back(variant.name);
  info.started_at = utc_now();

  int status = kOk;
  try {
    progress("warming up (glslang initialization, first pipeline)");
    warm_up(context, variants, info);
    fmt::print("device: {} ({}), output: {}, timestamps: {}\n", info.device, info.device_type,
               info.staged_output ? "device-local + copy" : "host-visible", info.timestamps ? "yes" : "no");
    fmt::print("sizes: {}; {} warm-up + {} timed frames; {} compile(s) per scene and variant; variants: {}\n",
               join(info.sizes, ", "), options.warmup, options.frames, options.compile_repetitions,
               join(info.variants, ", "));
    std::fflush(stdout);

    Run state{options, sizes, variants, context, {}, false};
    std::size_t index = 0;
    for (const bench::Scene& scene : scenes) {
      state.wrote_image = false;
      for (const bench::Variant& variant : variants) {
        measure(state, scene, variant, ++index, scenes.size() * variants.size());
        // After every step, so that a run stopped early still leaves what it measured.
        write_outputs(options.out, info, state.results);
      }
    }

    fmt::print("\n");
    bench::print_table(stdout, state.results);
    fmt::print("\nevals/px: mean primitive evaluations per pixel of the instrumented build, shaded view (primary ray,\n"
               "normal, shadow rays); results.json also has the distance view's (primary ray only). Compile times:\n"
               "median of up to {} compiles, after warm-up compiles (glslang on the warm-up scene: {:.2f} ms in the\n"
               "process's first compile, {:.2f} ms warm). hit%: pixels whose primary ray hit a surface.\n",
               options.compile_repetitions, info.first_glslang_ms, info.warm_glslang_ms);
    fmt::print("\n");
    bench::print_targets(stdout, state.results);

    for (const bench::Result& r : state.results)
      if (!r.ok) status = kInputError;
    const std::vector<std::string> problems = write_outputs(options.out, info, state.results);
    for (const std::string& m : problems) fmt::print(stderr, "error: {}\n", m);
    if (!problems.empty()) status = kInputError;
    fmt::print("\nwrote {0}/results.json, {0}/results.csv, {0}/scenes/*.sdf, {0}/scenes/*.png; "
               "plot: bench/plot-bench.py {0}/results.json\n",
               options.out.string());
  } catch (...) {
    rt::report_validation(context);
    throw;
  }
  return rt::report_validation(context) ? kValidationFailed : status;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "sweep") return sdfc::bench::sweep_main(argc - 1, argv + 1);
  Options options;
  options.scenes = join(bench::default_scene_names(), ",");
  CLI::App app{"Benchmarks sdfc's generated shaders on one Vulkan device: GPU time, primitive evaluations per\n"
               "pixel, compile-time split, pipeline creation time and SPIR-V size per scene, resolution and variant."};
  app.add_option("--device", options.device, "auto | gpu | cpu (auto defers to SDFC_DEVICE)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "gpu", "cpu"}));
  app.add_option("--out", options.out, "output folder (created)")->capture_default_str();
  app.add_option("--sizes", options.sizes, "comma-separated WxH list")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](const std::string& text) {
            return parse_sizes(text) ? std::string() : fmt::format("must be WxH[,WxH...] (got '{}')", text);
          },
          ""));
  app.add_option("--frames", options.frames, "timed frames per measurement (after the warm-up frames)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--warmup", options.warmup, "untimed frames before the timed ones")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  app.add_option("--scenes", options.scenes, "comma-separated scene names (gridN for any N)")->capture_default_str();
  app.add_option("--variants", options.variants,
                 fmt::format("comma-separated variants: {}", join(bench::known_variant_ids(), ", ")))
      ->capture_default_str();
  app.add_option("--compile-reps", options.compile_repetitions,
                 "compiles per scene and variant, median reported (fewer once they took 3 s together)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  app.add_flag("--quick", options.quick,
               fmt::format("smoke run: sizes {}, {} warm-up + {} frames, {} compile, scenes {} (explicit flags win)",
                           kQuickSizes, kQuickWarmup, kQuickFrames, kQuickCompileRepetitions, kQuickScenes));
  app.add_flag("--write-scenes", options.scenes_only,
               "only write the scenes' .sdf files to OUT/scenes (for other benchmarks, e.g. bench/viewer-latency.sh)");
  app.add_flag("--validation", options.validation,
               "enable the Khronos validation layer; any message makes the exit code 4");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kUsageError;
  }
  if (options.quick) {
    if (app.count("--sizes") == 0) options.sizes = kQuickSizes;
    if (app.count("--frames") == 0) options.frames = kQuickFrames;
    if (app.count("--warmup") == 0) options.warmup = kQuickWarmup;
    if (app.count("--compile-reps") == 0) options.compile_repetitions = kQuickCompileRepetitions;
    if (app.count("--scenes") == 0) options.scenes = kQuickScenes;
  }

  return bench::run_reporting_errors([&] { return run(options); });
}
