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
}

}  // namespace sdfc::bench
