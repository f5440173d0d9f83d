#include "latency.h"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "timing_stats.h"

namespace sdfc::view {
namespace {

double ms_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

std::vector<double> samples(const std::vector<EditLatency>& edits, double EditLatency::*field) {
  std::vector<double> values;
  for (const EditLatency& e : edits)
    if (e.*field >= 0) values.push_back(e.*field);
  return values;
}

}  // namespace

EditLatency& LatencyLog::entry(const CompiledScene& scene) {
  for (EditLatency& e : edits_)
    if (e.generation == scene.generation) return e;
  EditLatency e;
  e.generation = scene.generation;
  e.saved_at = scene.changed_at;
  // The earliest scripted save before the compile thread saw this version is its start.
  auto earliest = std::ranges::find_if(pending_saves_, [&](Clock::time_point t) { return t <= scene.changed_at; });
  if (earliest != pending_saves_.end()) {
    e.saved_at = *earliest;
    std::erase_if(pending_saves_, [&](Clock::time_point t) { return t <= scene.changed_at; });
  }
  edits_.push_back(e);
  return edits_.back();
}

void LatencyLog::shown(const CompiledScene& scene, Clock::time_point shown_at) {
  if (!scene.from_save) return;  // the first read or an instrumented rebuild: no edit to time
  EditLatency& e = entry(scene);
  double& field = scene.kind == ShaderKind::Interpreter ? e.to_preview_ms : e.to_specialized_ms;
  if (field < 0) field = ms_between(e.saved_at, shown_at);
}

std::string LatencyLog::table() const {
  std::string out = fmt::format("{:<34} {:>6} {:>9} {:>9} {:>9}\n", "save -> first frame showing it", "edits",
                                "p50 ms", "p95 ms", "max ms");
  auto row = [](const char* name, const std::vector<double>& values) {
    if (values.empty()) return fmt::format("{:<34} {:>6}\n", name, 0);
    return fmt::format("{:<34} {:>6} {:>9.1f} {:>9.1f} {:>9.1f}\n", name, values.size(), rt::quantile(values, 0.5),
                       rt::quantile(values, 0.95), *std::ranges::max_element(values));
  };
  out += row("interpreter preview", samples(edits_, &EditLatency::to_preview_ms));
  out += row("specialized shader", samples(edits_, &EditLatency::to_specialized_ms));
  out += fmt::format("{:<34} {:>6} {:>9} {:>9} {:>9}\n", "render loop frame time", "frames", "p50 ms", "p95 ms",
                     "max ms");
  out += row("  no compile running", idle_frames_ms_);
  out += row("  while compiling", compiling_frames_ms_);
  return out;
}

std::string LatencyLog::json() const {
  nlohmann::json j;
  for (const char* which : {"preview", "specialized"}) {
    const std::vector<double> values =
        samples(edits_, std::string_view(which) == "preview" ? &EditLatency::to_preview_ms : &EditLatency::to_specialized_ms);
    j[which] = {{"edits", values.size()},
                {"p50_ms", values.empty() ? 0.0 : rt::quantile(values, 0.5)},
                {"p95_ms", values.empty() ? 0.0 : rt::quantile(values, 0.95)},
                {"samples_ms", values}};
  }
  for (const auto& [which, values] : {std::pair{"frames_idle", &idle_frames_ms_},
                                      std::pair{"frames_compiling", &compiling_frames_ms_}})
    j[which] = {{"frames", values->size()},
                {"p50_ms", values->empty() ? 0.0 : rt::quantile(*values, 0.5)},
                {"p95_ms", values->empty() ? 0.0 : rt::quantile(*values, 0.95)}};
  return j.dump(2) + "\n";
}

}  // namespace sdfc::view
