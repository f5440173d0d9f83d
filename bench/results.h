// What one benchmark run measured, and the three ways it is written out:
// a table on stdout, results.json and results.csv.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <sdfc/sdfc.h>
#include "timing_stats.h"

namespace sdfc::bench {

// One scene x resolution x variant.
struct Result {
  std::string scene;
  int primitives = 0;
  bool grid = false;
  std::string variant;
  std::uint32_t width = 0, height = 0;
  bool ok = false;
  std::string error;  // why !ok (compile diagnostics, a Vulkan error)

  rt::Summary gpu_ms;                       // over the measured frames; count 0 without timestamps
  double evals_per_pixel = 0;           // shaded view of the instrumented build; NaN: n/a
  double march_evals_per_pixel = 0;     // distance view (primary rays only); NaN: n/a
  double bound_tests_per_pixel = 0;     // bounding-sphere tests, shaded view (early-outs, table records); NaN: n/a
  double hit_fraction = 0;              // pixels whose primary ray hit; NaN: n/a
  std::size_t non_finite = 0;           // NaN/Inf floats in the read-back frame
  double exhausted_fraction = 0;        // primary rays of the read-back frame that ran out of steps
  std::uint32_t exhausted_shadow = 0;   // shadow rays of that frame that ran out of steps

  std::optional<api::Timings> compile;  // each stage the median over the compile repetitions
  int compile_repetitions = 0;
  double pipeline_ms = 0;               // ComputePipeline::creation_ms of the measured pipeline
  std::size_t spirv_bytes = 0;
  double grid_build_ms = 0;             // within codegen: building the scene grids (codegen/grid_build.h)
  std::size_t grid_bytes = 0;           // the grids' part of the scene buffer
};

struct RunInfo {
  std::string device;
  std::string device_type;      // "discrete GPU", "CPU", ...
  bool staged_output = false;   // device-local output + copy (see runtime/renderer.h)
  bool timestamps = false;
  bool validation = false;
  int frames = 0, warmup = 0, compile_repetitions = 0;
  std::vector<std::string> sizes;
  std::vector<std::string> variants;
  std::string started_at;       // UTC, ISO 8601
  // glslang's time on the warm-up scene: the process's first compile (with
  // glslang's one-time initialization) and the same compile again.
  double first_glslang_ms = 0;
  double warm_glslang_ms = 0;
};

void print_table(std::FILE* out, const std::vector<Result>& results);

// Each returns "" on success, else a message.
std::string write_json(const std::filesystem::path& path, const RunInfo& info, const std::vector<Result>& results);
std::string write_csv(const std::filesystem::path& path, const std::vector<Result>& results);

}  // namespace sdfc::bench
