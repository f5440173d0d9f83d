#include "sweep.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <sdfc/sdfc.h>

#include "compute_pipeline.h"
#include "exit_codes.h"
#include "image_output.h"
#include "interface.h"
#include "lists.h"
#include "render_comparison.h"
#include "render_stats.h"
#include "renderer.h"
#include "scene_reference.h"
#include "timing_stats.h"
#include "vulkan_check.h"
#include "vulkan_context.h"
#include "warm_up.h"

namespace sdfc::bench {

namespace {

namespace fs = std::filesystem;


struct SweepOptions {
  fs::path scene;
  fs::path out = "sweep-out";
  std::string size = "256x256";
  std::string device = "auto";
  int frames = 10;
  int warmup = 3;
  double reference_epsilon = 1e-6;
  unsigned threads = 0;
  bool validation = false;
  // knob name → its values; the product runs in the knob table's order
  std::map<std::string, std::vector<std::string>> axes;
};

// Knobs by their render { } names, in the knob table's order (api::Options::quality).
using Knobs = std::vector<std::pair<std::string, std::string>>;

// "epsilon=1e-3 omega=1.5": a row's knobs as given.
std::string describe(const Knobs& knobs) {
  std::string out;
  for (const auto& [name, value] : knobs) out += fmt::format("{}{}={}", out.empty() ? "" : " ", name, value);
  return out;
}

struct Row {
  Knobs knobs;
  std::string error;  // compile or device error; the numbers are then unset
  nlohmann::json settings;  // every knob as compiled (the reflection's "render")
  double gpu_ms = NAN;
  double compile_ms = 0, pipeline_ms = 0;
  rt::RenderStats stats;
  accuracy::ErrorReport accuracy;
  std::size_t reference = 0;  // index into the references
  bool pareto = false;         // on the time / visibly-wrong-pixels front
};

struct Reference {
  std::string key;
  accuracy::Image image;
  std::size_t exhausted = 0, shadow_exhausted = 0;
  double cpu_ms = 0;
  double pixel_angle = 0;  // 2 tan(fov / 2) / height
  std::string error;       // why there is no picture
};

// Every combination of the axes' values, the last axis varying fastest.
std::vector<Knobs> combinations(const SweepOptions& options, std::string& error) {
  std::vector<Knobs> combos{Knobs{}};
  for (const api::QualityKnob& knob : api::quality_knobs()) {
    auto axis = options.axes.find(knob.name);
    if (axis == options.axes.end()) continue;
    std::vector<Knobs> next;
    for (const Knobs& base : combos)
      for (const std::string& value : axis->second) {
        if (std::string e = api::check_quality_knob(knob.name, value); !e.empty()) {
          error = e;
          return {};
        }
        Knobs o = base;
        o.emplace_back(knob.name, value);
        next.push_back(o);
      }
    combos = std::move(next);
  }
  return combos;
}

// What the reference depends on: the look, not the quality knobs.
std::string reference_key(const nlohmann::json& render) {
  return fmt::format("shadows={} softness={} ambient_occlusion={} ao_distance={} max_distance={}",
                     render["shadows"].get<std::string>(), render["softness"].get<double>(),
                     render["ambient_occlusion"].get<int>(), render["ao_distance"].get<double>(),
                     render["max_distance"].get<double>());
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Marks the rows no other row beats in both GPU time and visibly wrong pixels.
void mark_pareto_front(std::vector<Row>& rows) {
  for (Row& a : rows) {
    if (!a.error.empty()) continue;
    a.pareto = true;
    for (const Row& b : rows) {
      if (&a == &b || !b.error.empty()) continue;
      bool no_worse = b.gpu_ms <= a.gpu_ms && b.accuracy.visible_percent <= a.accuracy.visible_percent;
      bool better = b.gpu_ms < a.gpu_ms || b.accuracy.visible_percent < a.accuracy.visible_percent;
      if (no_worse && better) a.pareto = false;
    }
  }
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json row_json(const Row& r, std::size_t index) {
  nlohmann::json j;
  j["index"] = index;
  j["knobs"] = describe(r.knobs);
  j["settings"] = r.settings;
  if (!r.error.empty()) {
    j["error"] = r.error;
    return j;
  }
  j["gpu_ms"] = number_or_null(r.gpu_ms);
  j["compile_ms"] = r.compile_ms;
  j["pipeline_ms"] = r.pipeline_ms;
  const rt::RenderStats& st = r.stats;
  j["steps_mean"] = st.steps_mean;
  j["steps_p99"] = st.steps_p99;
  j["evaluations_mean"] = st.evaluations_mean;
  j["evaluations_p99"] = st.evaluations_p99;
  j["exhausted_primary"] = st.exhausted_primary;
  j["exhausted_shadow"] = st.exhausted_shadow;
  j["escaped"] = st.escaped;
  const accuracy::ErrorReport& a = r.accuracy;
  j["hit_mismatch_percent"] = a.hit_mismatch_percent;
  j["hit_mismatches"] = a.hit_mismatches;
  j["depth_error_mean_px"] = a.depth_mean;
  j["depth_error_p99_px"] = a.depth_p99;
  j["depth_error_max_px"] = a.depth_max;
  j["normal_error_mean_deg"] = a.normal_mean_degrees;
  j["normal_error_p99_deg"] = a.normal_p99_degrees;
  j["psnr_db"] = number_or_null(a.psnr_db);
  j["visible_percent"] = a.visible_percent;
  j["visible_pixels"] = a.visible_pixels;
  j["reference"] = r.reference;
  j["pareto"] = r.pareto;
  return j;
}

std::string psnr_text(double db) { return std::isfinite(db) ? fmt::format("{:.1f}", db) : "inf"; }

void print_table(std::FILE* f, const std::vector<Row>& rows) {
  fmt::print(f, "{:>3} {:<52} {:>9} {:>11} {:>11} {:>6} {:>7} {:>17} {:>11} {:>6} {:>7}\n", "#", "knobs", "gpu ms",
             "steps/px", "evals/px", "exh", "miss%", "depth px mean/p99", "normal °", "PSNR", "vis%");
  fmt::print(f, "{:>3} {:<52} {:>9} {:>11} {:>11} {:>6} {:>7} {:>17} {:>11} {:>6} {:>7}\n", "", "", "median", "mean/p99",
             "mean/p99", "rays", "", "(max)", "mean/p99", "dB", "> 8/255");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    std::string knobs = r.knobs.empty() ? "(the file's settings)" : describe(r.knobs);
    if (!r.error.empty()) {
      fmt::print(f, "{:>3} {:<52} failed: {}\n", i, knobs, r.error.substr(0, r.error.find('\n')));
      continue;
    }
    const accuracy::ErrorReport& a = r.accuracy;
    fmt::print(f, "{:>3}{}{:<52} {:>9.3f} {:>11} {:>11} {:>6} {:>7.3f} {:>17} {:>11} {:>6} {:>7.3f}\n", i, r.pareto ? "*" : " ",
               knobs, r.gpu_ms, fmt::format("{:.1f}/{:.0f}", r.stats.steps_mean, r.stats.steps_p99),
               fmt::format("{:.1f}/{:.0f}", r.stats.evaluations_mean, r.stats.evaluations_p99),
               r.stats.exhausted_primary + r.stats.exhausted_shadow, a.hit_mismatch_percent,
               fmt::format("{:.3f}/{:.2f} ({:.1f})", a.depth_mean, a.depth_p99, a.depth_max),
               fmt::format("{:.2f}/{:.1f}", a.normal_mean_degrees, a.normal_p99_degrees), psnr_text(a.psnr_db),
               a.visible_percent);
  }
  fmt::print(f, "* on the Pareto front of GPU time against visibly wrong pixels. exh: primary + shadow rays out of "
                "steps; miss%: pixels whose hit/miss differs from the reference; depth in pixel footprints.\n");
}

void write_outputs(const SweepOptions& options, const std::string& device, const std::vector<Row>& rows,
                   const std::vector<Reference>& references) {
  nlohmann::json j;
  j["scene"] = options.scene.string();
  j["device"] = device;
  j["size"] = options.size;
  j["frames"] = options.frames;
  j["warmup"] = options.warmup;
  j["reference_epsilon"] = options.reference_epsilon;
  j["visible_steps"] = accuracy::kVisibleSteps;
  for (const Reference& ref : references)
    j["references"].push_back({{"key", ref.key}, {"exhausted", ref.exhausted}, {"shadow_exhausted", ref.shadow_exhausted},
                               {"cpu_ms", ref.cpu_ms}});
  for (std::size_t i = 0; i < rows.size(); ++i) j["rows"].push_back(row_json(rows[i], i));
  const fs::path json_path = options.out / "sweep.json";
  {
    std::ofstream out(json_path.string() + ".tmp");
    out << j.dump(2) << "\n";
  }
  fs::rename(json_path.string() + ".tmp", json_path);

  const fs::path csv_path = options.out / "sweep.csv";
  {
    std::ofstream csv(csv_path.string() + ".tmp");
    csv << "index,knobs,gpu_ms,steps_mean,steps_p99,evaluations_mean,evaluations_p99,exhausted_primary,exhausted_shadow,"
           "escaped,hit_mismatch_percent,depth_error_mean_px,depth_error_p99_px,depth_error_max_px,normal_error_mean_deg,"
           "normal_error_p99_deg,psnr_db,visible_percent,pareto,error\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      const accuracy::ErrorReport& a = r.accuracy;
      std::string error = r.error.substr(0, r.error.find('\n'));
      for (char& c : error)
        if (c == ',' || c == '"') c = ' ';
      csv << fmt::format("{},\"{}\",{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},\"{}\"\n", i, describe(r.knobs), r.gpu_ms,
                         r.stats.steps_mean, r.stats.steps_p99, r.stats.evaluations_mean, r.stats.evaluations_p99,
                         r.stats.exhausted_primary, r.stats.exhausted_shadow, r.stats.escaped, a.hit_mismatch_percent,
                         a.depth_mean, a.depth_p99, a.depth_max, a.normal_mean_degrees, a.normal_p99_degrees, a.psnr_db,
                         a.visible_percent, r.pareto ? 1 : 0, error);
    }
  }
  fs::rename(csv_path.string() + ".tmp", csv_path);
}

void write_image(const fs::path& path, const accuracy::Image& image) {
  rt::Rgba8Image rgba{image.width, image.height, {}};
  rgba.pixels.reserve(image.srgb.size() * 4);
  for (const auto& p : image.srgb) rgba.pixels.insert(rgba.pixels.end(), {p[0], p[1], p[2], 255});
  if (std::string error = rt::write_png(path, rgba); !error.empty()) fmt::print(stderr, "warning: {}\n", error);
}

class Sweep {
 public:
  Sweep(const SweepOptions& options, const rt::VulkanContext& context, rt::ImageSize size)
      : options_(options), context_(context), size_(size) {}

  Row measure(const Knobs& knobs) {
    Row row;
    row.knobs = knobs;
    api::Options compile;
    compile.quality = knobs;
    const auto start = std::chrono::steady_clock::now();
    api::Result out = api::compile_file(options_.scene.string(), compile);
    row.compile_ms = ms_since(start);
    if (!out.ok) {
      row.error = out.diagnostics_text.empty() ? "compile failed" : out.diagnostics_text;
      return row;
    }
    row.settings = nlohmann::json::parse(out.reflection)["render"];
    compile.count_evaluations = true;
    api::Result counted = api::compile_file(options_.scene.string(), compile);
    const std::vector<float>& parameters = out.parameter_values;

    const rt::ComputePipeline pipeline(context_, out.spirv, rt::bindings_for(out.scene_buffer));
    row.pipeline_ms = pipeline.creation_ms();
    rt::Renderer renderer(context_, pipeline, out.scene_buffer);
    renderer.set_parameters(parameters);
    const std::uint32_t w = size_.width, h = size_.height;
    warm_up_clocks(renderer, w, h, options_.warmup);
    row.gpu_ms = renderer.render(w, h, iface::kViewShaded, options_.frames, false).median_gpu_ms();
    const rt::Frame shaded = renderer.render(w, h, iface::kViewShaded);
    const rt::Frame normals = renderer.render(w, h, iface::kViewNormal);
    const rt::Frame steps = renderer.render(w, h, iface::kViewSteps);
    std::optional<rt::Frame> evaluations;
    if (counted.ok) {
      const rt::ComputePipeline counting(context_, counted.spirv, rt::bindings_for(counted.scene_buffer));
      rt::Renderer counting_renderer(context_, counting, counted.scene_buffer);
      counting_renderer.set_parameters(parameters);
      evaluations = counting_renderer.render(w, h, iface::kViewShaded);
    }
    row.stats = rt::render_stats(shaded, &steps, evaluations ? &*evaluations : nullptr);

    row.reference = reference_for(knobs, row.settings);
    if (!references_[row.reference].error.empty()) {
      row.error = references_[row.reference].error;
      return row;
    }
    accuracy::Image image = accuracy::from_frames(shaded, &normals);
    row.accuracy = accuracy::compare(image, references_[row.reference].image, references_[row.reference].pixel_angle);
    write_image(options_.out / "images" / fmt::format("{:03}.png", index_++), image);
    return row;
  }

  const std::vector<Reference>& references() const { return references_; }

 private:
  // The reference of the look `render` has (the knobs that made it, for the file's compile).
  std::size_t reference_for(const Knobs& knobs, const nlohmann::json& render) {
    const std::string key = reference_key(render);
    for (std::size_t i = 0; i < references_.size(); ++i)
      if (references_[i].key == key) return i;
    fmt::print(stderr, "  reference ({}): tracing {}x{} in double precision...\n", key, size_.width, size_.height);
    std::fflush(stderr);
    const auto start = std::chrono::steady_clock::now();
    accuracy::SceneReference shaded = accuracy::shade_scene_file(options_.scene.string(), knobs, size_.width, size_.height,
                                                                 options_.threads, options_.reference_epsilon);
    Reference ref{key, std::move(shaded.image), shaded.exhausted, shaded.shadow_exhausted, ms_since(start),
                  shaded.pixel_angle, shaded.error};
    fmt::print(stderr, "  reference done in {:.1f} s; rays out of steps: {} primary, {} shadow\n", ref.cpu_ms / 1000,
               ref.exhausted, ref.shadow_exhausted);
    write_image(options_.out / "images" / fmt::format("reference-{}.png", references_.size()), ref.image);
    references_.push_back(std::move(ref));
    return references_.size() - 1;
  }

  const SweepOptions& options_;
  const rt::VulkanContext& context_;
  rt::ImageSize size_;
  std::vector<Reference> references_;
  std::size_t index_ = 0;
};

int run(const SweepOptions& options) {
  std::string error;
  const std::vector<Knobs> combos = combinations(options, error);
  if (!error.empty()) {
    fmt::print(stderr, "error: {}\n", error);
    return kUsageError;
  }
  const rt::ImageSize size = *rt::parse_image_size(options.size);
  fs::create_directories(options.out / "images");
  const rt::VulkanContext context({.device = *rt::parse_device_preference(options.device), .validation = options.validation});
  fmt::print("device: {}\nscene: {}, {}x{}, {} warm-up + {} timed frames, reference epsilon {}\n", context.device_name(),
             options.scene.string(), size.width, size.height, options.warmup, options.frames, options.reference_epsilon);
  std::fflush(stdout);
  Sweep sweep(options, context, size);
  std::vector<Row> rows;
  int status = kOk;
  try {
    for (std::size_t i = 0; i < combos.size(); ++i) {
      fmt::print(stderr, "[{}/{}] {}\n", i + 1, combos.size(), combos[i].empty() ? "(the file's settings)" : describe(combos[i]));
      std::fflush(stderr);
      rows.push_back(sweep.measure(combos[i]));
      const Row& r = rows.back();
      if (!r.error.empty()) {
        fmt::print(stderr, "  failed: {}", r.error);
        status = kInputError;
      } else {
        fmt::print(stderr, "  {:.3f} ms, {:.1f} evaluations/px, {:.3f} % visibly wrong, depth p99 {:.2f} px\n", r.gpu_ms,
                   r.stats.evaluations_mean, r.accuracy.visible_percent, r.accuracy.depth_p99);
      }
      mark_pareto_front(rows);
      write_outputs(options, context.device_name(), rows, sweep.references());  // after each row: a stopped run keeps its rows
    }
  } catch (...) {
    rt::report_validation(context);
    throw;
  }
  fmt::print("\n");
  print_table(stdout, rows);
  fmt::print("\nwrote {0}/sweep.json, {0}/sweep.csv, {0}/images/*.png; plot: bench/plot-sweep.py {0}/sweep.json\n",
             options.out.string());
  return rt::report_validation(context) ? kValidationFailed : status;
}

}  // namespace

int sweep_main(int argc, char** argv) {
  SweepOptions options;
  CLI::App app{"Sweeps the quality knobs over a scene: GPU time and statistics per combination, and the error against\n"
               "the CPU double-precision reference. Each knob flag takes a comma-separated list; the sweep renders\n"
               "every combination (knobs not given keep the scene's values).", "sdfc-bench sweep"};
  app.add_option("scene", options.scene, "scene.sdf")->required()->check(CLI::ExistingFile);
  app.add_option("--out", options.out, "output folder (created)")->capture_default_str();
  app.add_option("--size", options.size, "image size WxH")
      ->capture_default_str()
      ->check(CLI::Validator([](const std::string& t) { return rt::parse_image_size(t) ? "" : "must be WxH"; }, ""));
  app.add_option("--device", options.device, "auto | gpu | cpu")->capture_default_str()->check(CLI::IsMember({"auto", "gpu", "cpu"}));
  app.add_option("--frames", options.frames, "timed frames per combination")->capture_default_str()->check(CLI::Range(1, 100000));
  app.add_option("--warmup", options.warmup, "untimed frames first")->capture_default_str()->check(CLI::Range(0, 1000));
  app.add_option("--reference-epsilon", options.reference_epsilon, "the reference's hit tolerance")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--threads", options.threads, "CPU threads for the reference (0: all)")->capture_default_str();
  app.add_flag("--validation", options.validation, "Khronos validation layer; any message makes the exit code 4");
  for (const api::QualityKnob& knob : api::quality_knobs()) {
    app.add_option_function<std::string>(
           knob.flag, [&options, name = knob.name](const std::string& list) { options.axes[name] = split(list, ','); },
           fmt::format("{} (comma-separated values)", knob.help))
        ->group("Knobs to sweep");
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kUsageError;
  }
  return run_reporting_errors([&] { return run(options); });
}

}  // namespace sdfc::bench
