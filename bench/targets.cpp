#include "targets.h"

#include <optional>
#include <string>

#include <fmt/format.h>

namespace sdfc::bench {

namespace {

const Result* find(const std::vector<Result>& results, const std::string& scene, const std::string& variant,
                   std::uint32_t width, std::uint32_t height) {
  for (const Result& r : results)
    if (r.ok && r.scene == scene && r.variant == variant && r.width == width && r.height == height) return &r;
  return nullptr;
}

const Result* find_any_size(const std::vector<Result>& results, const std::string& scene, const std::string& variant) {
  for (const Result& r : results)
    if (r.ok && r.scene == scene && r.variant == variant) return &r;
  return nullptr;
}

void line(std::FILE* out, const std::string& target, std::optional<double> value, const std::string& unit, bool met) {
  if (!value)
    fmt::print(out, "  {:<62} not measured\n", target);
  else
    fmt::print(out, "  {:<62} {:>10.3f} {:<3} {}\n", target, *value, unit, met ? "met" : "MISSED");
}

}  // namespace

void print_targets(std::FILE* out, const std::vector<Result>& results) {
  fmt::print(out, "targets (issue 4; the GPU ones are set for the H100):\n");
  std::optional<double> ratio;
  const Result* optimized = find(results, "grid64", "-O", 1920, 1080);
  const Result* interpreted = find(results, "grid64", "interpret", 1920, 1080);
  if (optimized && interpreted) ratio = interpreted->gpu_ms.median / optimized->gpu_ms.median;
  line(out, "grid64 1920x1080: interpret / -O GPU time >= 5", ratio, "x", ratio && *ratio >= 5);

  for (const Result& r : results) {
    if (!r.ok || r.scene != "grid16" || r.variant != "-O") continue;
    const Result* big = find(results, "grid1024", "-O", r.width, r.height);
    std::optional<double> growth;
    if (big) growth = big->gpu_ms.median / r.gpu_ms.median;
    line(out, fmt::format("{}x{}: grid1024 / grid16 GPU time at -O <= 4", r.width, r.height), growth, "x",
         growth && *growth <= 4);
  }

  auto frame_time = [&](const char* scene, double limit_ms) {
    const Result* r = find(results, scene, "-O", 1920, 1080);
    std::optional<double> ms;
    if (r) ms = r->gpu_ms.median;
    line(out, fmt::format("{} at -O, 1920x1080: GPU time <= {} ms", scene, limit_ms), ms, "ms", ms && *ms <= limit_ms);
  };
  frame_time("grid1024", 4.2);
  frame_time("seed", 0.3);

  auto compile_time = [&](const char* scene, double limit_ms) {
    const Result* r = find_any_size(results, scene, "-O");
    std::optional<double> ms;
    if (r && r->compile) ms = r->compile->total_ms();
    line(out, fmt::format("{}: compile to SPIR-V at -O <= {} ms", scene, limit_ms), ms, "ms", ms && *ms <= limit_ms);
  };
  compile_time("grid1024", 250);
  compile_time("seed", 20);

  // Issue 12 (scene grids), at 1920x1080: -O against -O table (the grids off,
  // every large union a scene table as before), in the same run.
  fmt::print(out, "targets (issue 12, scene grids; the GPU ones are set for the H100):\n");
  auto ratio_of = [&](const char* scene, const char* base_scene, const char* variant, const char* base_variant) {
    const Result* a = find(results, scene, variant, 1920, 1080);
    const Result* b = find(results, base_scene, base_variant, 1920, 1080);
    return a && b ? std::optional<double>(a->gpu_ms.median / b->gpu_ms.median) : std::nullopt;
  };
  std::optional<double> growth = ratio_of("grid1024", "grid16", "-O", "-O");
  line(out, "1920x1080: grid1024 / grid16 GPU time at -O <= 4", growth, "x", growth && *growth <= 4);
  std::optional<double> scatter = ratio_of("scatter1000", "grid16", "-O", "-O");
  line(out, "1920x1080: scatter1000 / grid16 GPU time at -O <= 5", scatter, "x", scatter && *scatter <= 5);
  const Result* grid = find_any_size(results, "grid1024", "-O");
  std::optional<double> build, memory;
  if (grid && grid->grid_bytes) build = grid->grid_build_ms, memory = grid->grid_bytes / 1048576.0;
  line(out, "grid1024: grid build <= 50 ms", build, "ms", build && *build <= 50);
  line(out, "grid1024: grid memory <= 16 MiB", memory, "MiB", memory && *memory <= 16);
  for (const Result& r : results) {
    if (!r.ok || r.variant != "-O" || r.width != 1920 || r.height != 1080) continue;
    std::optional<double> slower = ratio_of(r.scene.c_str(), r.scene.c_str(), "-O", "-O table");
    if (slower) line(out, fmt::format("{}: -O / -O table GPU time <= 1.05", r.scene), slower, "x", *slower <= 1.05);
  }
}

}  // namespace sdfc::bench
