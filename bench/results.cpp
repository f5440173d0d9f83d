#include "results.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace sdfc::bench {
namespace {

std::string size_text(const Result& r) { return fmt::format("{}x{}", r.width, r.height); }

// Fixed-point text, or `missing` for NaN.
std::string number(double value, int decimals, std::string_view missing) {
  if (!std::isfinite(value)) return std::string(missing);
  return fmt::format("{:.{}f}", value, decimals);
}

// JSON has no NaN or infinity: those are null.
nlohmann::ordered_json json_number(double value) { return std::isfinite(value) ? nlohmann::ordered_json(value) : nullptr; }

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\n") == std::string_view::npos) return std::string(text);
  std::string s = "\"";
  for (const char c : text) s += c == '"' ? std::string("\"\"") : std::string(1, c);
  return s + "\"";
}

std::string csv_number(double value) { return std::isfinite(value) ? fmt::format("{}", value) : ""; }

// Via a temporary file renamed into place: a run stopped mid-write leaves the previous version.
std::string write_text(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  std::error_code error;
  if (out) std::filesystem::rename(tmp, path, error);
  if (!out || error) {
    std::filesystem::remove(tmp, error);
    return fmt::format("cannot write '{}'", path.string());
  }
  return "";
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double stage(const std::optional<api::Timings>& t, double api::Timings::*member) {
  return t ? (*t).*member : kNaN;
}

}  // namespace

void print_table(std::FILE* out, const std::vector<Result>& results) {
  const std::string header = fmt::format(
      "{:<13} {:>6} {:>10} {:<11} | {:>9} {:>9} {:>9} | {:>9} {:>9} {:>6} {:>6} | {:>8} {:>8} {:>8} {:>8} | {:>9} | {:>8} | {:>7} {:>8}",
      "scene", "prims", "size", "variant", "gpu med", "gpu min", "gpu p90", "evals/px", "tests/px", "hit%", "exh%",
      "codegen", "glslang", "spv-opt", "spv-val", "pipeline", "spirv B", "grid", "grid");
  fmt::print(out, "{}\n", header);
  fmt::print(out, "{:<13} {:>6} {:>10} {:<11} | {:>9} {:>9} {:>9} | {:>9} {:>9} {:>6} {:>6} | {:>8} {:>8} {:>8} {:>8} | {:>9} | {:>8} | {:>7} {:>8}\n",
             "", "", "", "", "ms", "ms", "ms", "(shaded)", "(shaded)", "", "", "ms", "ms", "ms", "ms", "ms", "", "ms", "KiB");
  fmt::print(out, "{}\n", std::string(header.size(), '-'));
  std::string previous_scene;
  for (const Result& r : results) {
    if (!previous_scene.empty() && r.scene != previous_scene) fmt::print(out, "\n");
    previous_scene = r.scene;
    if (!r.ok) {
      fmt::print(out, "{:<13} {:>6} {:>10} {:<11} | FAILED: {}\n", r.scene, r.primitives, size_text(r), r.variant,
                 r.error.substr(0, r.error.find('\n')));
      continue;
    }
    const auto& t = r.compile;
    fmt::print(out,
               "{:<13} {:>6} {:>10} {:<11} | {:>9} {:>9} {:>9} | {:>9} {:>9} {:>6} {:>6} | {:>8} {:>8} {:>8} {:>8} | {:>9} | {:>8} | {:>7} {:>8}\n",
               r.scene, r.primitives, size_text(r), r.variant, number(r.gpu_ms.median, 3, "n/a"),
               number(r.gpu_ms.min, 3, "n/a"), number(r.gpu_ms.p90, 3, "n/a"), number(r.evals_per_pixel, 1, "n/a"),
               number(r.bound_tests_per_pixel, 1, "n/a"),
               number(100 * r.hit_fraction, 1, "n/a"), number(100 * r.exhausted_fraction, 2, "n/a"),
               number(stage(t, &api::Timings::codegen_ms), 2, "-"),
               number(stage(t, &api::Timings::glslang_ms), 2, "-"),
               number(stage(t, &api::Timings::spirv_opt_ms), 2, "-"),
               number(stage(t, &api::Timings::spirv_val_ms), 2, "-"), number(r.pipeline_ms, 2, "-"),
               r.spirv_bytes, r.grid_bytes ? number(r.grid_build_ms, 2, "-") : "-",
               r.grid_bytes ? number(r.grid_bytes / 1024.0, 1, "-") : "-");
  }
}

std::string write_json(const std::filesystem::path& path, const RunInfo& info, const std::vector<Result>& results) {
  using json = nlohmann::ordered_json;  // keys in the order written: the file reads top-down
  json run = {
      {"device", info.device},
      {"device_type", info.device_type},
      {"staged_output", info.staged_output},
      {"timestamps", info.timestamps},
      {"validation", info.validation},
      {"frames", info.frames},
      {"warmup_frames", info.warmup},
      {"compile_repetitions", info.compile_repetitions},
      {"sizes", info.sizes},
      {"variants", info.variants},
      {"warm_up_glslang_first_ms", json_number(info.first_glslang_ms)},
      {"warm_up_glslang_warm_ms", json_number(info.warm_glslang_ms)},
      {"started_at", info.started_at},
      {"evals_per_pixel_view", "shaded (primary ray, normal, shadow rays); march_evals_per_pixel: distance view"},
  };
  json rows = json::array();
  for (const Result& r : results) {
    json row = {{"scene", r.scene}, {"primitives", r.primitives}, {"grid", r.grid}, {"variant", r.variant},
                {"width", r.width}, {"height", r.height},         {"ok", r.ok}};
    if (!r.ok) row["error"] = r.error;
    row["gpu_ms"] = {{"frames", r.gpu_ms.count},           {"median", json_number(r.gpu_ms.median)},
                     {"min", json_number(r.gpu_ms.min)},   {"p90", json_number(r.gpu_ms.p90)},
                     {"mean", json_number(r.gpu_ms.mean)}, {"max", json_number(r.gpu_ms.max)}};
    row["evals_per_pixel"] = json_number(r.evals_per_pixel);
    row["march_evals_per_pixel"] = json_number(r.march_evals_per_pixel);
    row["bound_tests_per_pixel"] = json_number(r.bound_tests_per_pixel);
    row["hit_fraction"] = json_number(r.hit_fraction);
    row["non_finite"] = r.non_finite;
    row["exhausted_primary_fraction"] = json_number(r.exhausted_fraction);
    row["exhausted_shadow_rays"] = r.exhausted_shadow;
    if (const auto& t = r.compile)
      row["compile_ms"] = {{"frontend", json_number(t->frontend_ms)},   {"passes", json_number(t->passes_ms)},
                           {"codegen", json_number(t->codegen_ms)},     {"glslang", json_number(t->glslang_ms)},
                           {"spirv_opt", json_number(t->spirv_opt_ms)}, {"spirv_val", json_number(t->spirv_val_ms)},
                           {"total", json_number(t->total_ms())}};
    else
      row["compile_ms"] = nullptr;
    row["compile_repetitions"] = r.compile_repetitions;
    row["pipeline_ms"] = json_number(r.pipeline_ms);
    row["spirv_bytes"] = r.spirv_bytes;
    row["grid_build_ms"] = json_number(r.grid_build_ms);
    row["grid_bytes"] = r.grid_bytes;
    rows.push_back(std::move(row));
  }
  return write_text(path, json{{"run", std::move(run)}, {"results", std::move(rows)}}.dump(2) + "\n");
}

std::string write_csv(const std::filesystem::path& path, const std::vector<Result>& results) {
  std::string s =
      "scene,primitives,grid,variant,width,height,ok,error,frames,gpu_median_ms,gpu_min_ms,gpu_p90_ms,gpu_mean_ms,"
      "gpu_max_ms,evals_per_pixel,march_evals_per_pixel,bound_tests_per_pixel,hit_fraction,non_finite,exhausted_primary_fraction,exhausted_shadow_rays,frontend_ms,passes_ms,codegen_ms,"
      "glslang_ms,spirv_opt_ms,spirv_val_ms,compile_total_ms,compile_repetitions,pipeline_ms,spirv_bytes,grid_build_ms,grid_bytes\n";
  for (const Result& r : results) {
    const auto& t = r.compile;
    s += fmt::format("{},{},{},{},{},{},{},{},{},", csv_field(r.scene), r.primitives, r.grid ? 1 : 0,
                     csv_field(r.variant), r.width, r.height, r.ok ? 1 : 0,
                     csv_field(r.error.substr(0, r.error.find('\n'))), r.gpu_ms.count);
    s += fmt::format("{},{},{},{},{},", csv_number(r.gpu_ms.median), csv_number(r.gpu_ms.min),
                     csv_number(r.gpu_ms.p90), csv_number(r.gpu_ms.mean), csv_number(r.gpu_ms.max));
    s += fmt::format("{},{},{},{},{},", csv_number(r.evals_per_pixel), csv_number(r.march_evals_per_pixel),
                     csv_number(r.bound_tests_per_pixel), csv_number(r.hit_fraction), r.non_finite);
    s += fmt::format("{},{},", csv_number(r.exhausted_fraction), r.exhausted_shadow);
    s += fmt::format("{},{},{},{},{},{},{},", csv_number(stage(t, &api::Timings::frontend_ms)),
                     csv_number(stage(t, &api::Timings::passes_ms)),
                     csv_number(stage(t, &api::Timings::codegen_ms)),
                     csv_number(stage(t, &api::Timings::glslang_ms)),
                     csv_number(stage(t, &api::Timings::spirv_opt_ms)),
                     csv_number(stage(t, &api::Timings::spirv_val_ms)), csv_number(t ? t->total_ms() : kNaN));
    s += fmt::format("{},{},{},{},{}\n", r.compile_repetitions, csv_number(r.pipeline_ms), r.spirv_bytes,
                     csv_number(r.grid_build_ms), r.grid_bytes);
  }
  return write_text(path, s);
}

}  // namespace sdfc::bench
