#include "results.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include <fmt/format.h>

namespace sdfc::bench {
namespace {

std::string size_text(const Result& r) { return fmt::format("{}x{}", r.width, r.height); }

// Fixed-point text, or `missing` for NaN.
std::string number(double value, int decimals, std::string_view missing) {
  if (!std::isfinite(value)) return std::string(missing);
  return fmt::format("{:.{}f}", value, decimals);
}

std::string json_string(std::string_view text) {
  std::string s = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': s += "\\\""; break;
      case '\\': s += "\\\\"; break;
      case '\n': s += "\\n"; break;
      case '\t': s += "\\t"; break;
      case '\r': s += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) s += fmt::format("\\u{:04x}", static_cast<unsigned char>(c));
        else s += c;
    }
  }
  return s + "\"";
}

// Shortest round-tripping form; null for NaN/Inf (JSON has neither).
std::string json_number(double value) { return std::isfinite(value) ? fmt::format("{}", value) : "null"; }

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

double stage(const std::optional<CompileTimings>& t, double CompileTimings::*member) {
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
               number(stage(t, &CompileTimings::codegen_ms), 2, "-"),
               number(stage(t, &CompileTimings::glslang_ms), 2, "-"),
               number(stage(t, &CompileTimings::spirv_opt_ms), 2, "-"),
               number(stage(t, &CompileTimings::spirv_val_ms), 2, "-"), number(r.pipeline_ms, 2, "-"),
               r.spirv_bytes, r.grid_bytes ? number(r.grid_build_ms, 2, "-") : "-",
               r.grid_bytes ? number(r.grid_bytes / 1024.0, 1, "-") : "-");
  }
}

std::string write_json(const std::filesystem::path& path, const RunInfo& info, const std::vector<Result>& results) {
  auto string_list = [](const std::vector<std::string>& items) {
    std::string s = "[";
    for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + json_string(items[i]);
    return s + "]";
  };
  std::string s = "{\n";
  s += "  \"run\": {\n";
  s += fmt::format("    \"device\": {},\n", json_string(info.device));
  s += fmt::format("    \"device_type\": {},\n", json_string(info.device_type));
  s += fmt::format("    \"staged_output\": {},\n", info.staged_output);
  s += fmt::format("    \"timestamps\": {},\n", info.timestamps);
  s += fmt::format("    \"validation\": {},\n", info.validation);
  s += fmt::format("    \"frames\": {},\n", info.frames);
  s += fmt::format("    \"warmup_frames\": {},\n", info.warmup);
  s += fmt::format("    \"compile_repetitions\": {},\n", info.compile_repetitions);
  s += fmt::format("    \"sizes\": {},\n", string_list(info.sizes));
  s += fmt::format("    \"variants\": {},\n", string_list(info.variants));
  s += fmt::format("    \"warm_up_glslang_first_ms\": {},\n", json_number(info.first_glslang_ms));
  s += fmt::format("    \"warm_up_glslang_warm_ms\": {},\n", json_number(info.warm_glslang_ms));
  s += fmt::format("    \"started_at\": {},\n", json_string(info.started_at));
  s += "    \"evals_per_pixel_view\": \"shaded (primary ray, normal, shadow rays); march_evals_per_pixel: distance view\"\n";
  s += "  },\n  \"results\": [\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const Result& r = results[i];
    const auto& t = r.compile;
    s += "    {";
    s += fmt::format("\"scene\": {}, \"primitives\": {}, \"grid\": {}, \"variant\": {}, \"width\": {}, "
                     "\"height\": {}, \"ok\": {}",
                     json_string(r.scene), r.primitives, r.grid, json_string(r.variant), r.width, r.height, r.ok);
    if (!r.ok) s += fmt::format(", \"error\": {}", json_string(r.error));
    s += fmt::format(",\n     \"gpu_ms\": {{\"frames\": {}, \"median\": {}, \"min\": {}, \"p90\": {}, \"mean\": {}, "
                     "\"max\": {}}}",
                     r.gpu_ms.count, json_number(r.gpu_ms.median), json_number(r.gpu_ms.min),
                     json_number(r.gpu_ms.p90), json_number(r.gpu_ms.mean), json_number(r.gpu_ms.max));
    s += fmt::format(",\n     \"evals_per_pixel\": {}, \"march_evals_per_pixel\": {}, \"bound_tests_per_pixel\": {}, "
                     "\"hit_fraction\": {}, \"non_finite\": {}, \"exhausted_primary_fraction\": {}, "
                     "\"exhausted_shadow_rays\": {}",
                     json_number(r.evals_per_pixel), json_number(r.march_evals_per_pixel),
                     json_number(r.bound_tests_per_pixel), json_number(r.hit_fraction), r.non_finite,
                     json_number(r.exhausted_fraction), r.exhausted_shadow);
    if (t)
      s += fmt::format(",\n     \"compile_ms\": {{\"frontend\": {}, \"passes\": {}, \"codegen\": {}, \"glslang\": {}, "
                       "\"spirv_opt\": {}, \"spirv_val\": {}, \"total\": {}}}",
                       json_number(t->frontend_ms), json_number(t->passes_ms), json_number(t->codegen_ms),
                       json_number(t->glslang_ms), json_number(t->spirv_opt_ms), json_number(t->spirv_val_ms),
                       json_number(t->total_ms()));
    else
      s += ",\n     \"compile_ms\": null";
    s += fmt::format(", \"compile_repetitions\": {}, \"pipeline_ms\": {}, \"spirv_bytes\": {}, \"grid_build_ms\": {}, "
                     "\"grid_bytes\": {}}}",
                     r.compile_repetitions, json_number(r.pipeline_ms), r.spirv_bytes, json_number(r.grid_build_ms), r.grid_bytes);
    s += i + 1 < results.size() ? ",\n" : "\n";
  }
  s += "  ]\n}\n";
  return write_text(path, s);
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
    s += fmt::format("{},{},{},{},{},{},{},", csv_number(stage(t, &CompileTimings::frontend_ms)),
                     csv_number(stage(t, &CompileTimings::passes_ms)),
                     csv_number(stage(t, &CompileTimings::codegen_ms)),
                     csv_number(stage(t, &CompileTimings::glslang_ms)),
                     csv_number(stage(t, &CompileTimings::spirv_opt_ms)),
                     csv_number(stage(t, &CompileTimings::spirv_val_ms)), csv_number(t ? t->total_ms() : kNaN));
    s += fmt::format("{},{},{},{},{}\n", r.compile_repetitions, csv_number(r.pipeline_ms), r.spirv_bytes,
                     csv_number(r.grid_build_ms), r.grid_bytes);
  }
  return write_text(path, s);
}

}  // namespace sdfc::bench
