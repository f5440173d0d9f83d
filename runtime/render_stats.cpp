#include "render_stats.h"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "timing_stats.h"

namespace sdfc::rt {

namespace {

// Channel `channel` of every pixel (4 floats a pixel).
std::vector<double> channel_values(const Frame& frame, int channel) {
  std::vector<double> values;
  values.reserve(frame.pixels.size() / 4);
  for (std::size_t i = 0; i + 3 < frame.pixels.size(); i += 4) values.push_back(frame.pixels[i + channel]);
  return values;
}

}  // namespace

RenderStats render_stats(const Frame& shaded, const Frame* steps, const Frame* evaluations) {
  RenderStats s;
  s.pixels = shaded.pixels.size() / 4;
  for (std::size_t i = 0; i < s.pixels; ++i) (shaded.pixels[4 * i + 3] >= 0 ? s.hits : s.escaped) += 1;
  s.exhausted_primary = shaded.exhausted_primary;
  s.exhausted_shadow = shaded.exhausted_shadow;
  s.steps_mean = s.steps_p99 = s.steps_max = NAN;
  s.evaluations_mean = s.evaluations_p99 = NAN;
  if (steps && !steps->pixels.empty()) {
    std::vector<double> v = channel_values(*steps, 0);  // kViewSteps writes the count to r
    const Summary summary = summarize(v);
    s.steps_mean = summary.mean;
    s.steps_max = summary.max;
    s.steps_p99 = quantile(v, 0.99);
  }
  if (evaluations && !evaluations->pixels.empty()) {
    std::vector<double> v = channel_values(*evaluations, 0);  // instrumented: r = primitive evaluations
    s.evaluations_mean = summarize(v).mean;
    s.evaluations_p99 = quantile(v, 0.99);
  }
  return s;
}

std::string format_stats(const RenderStats& s) {
  auto percent = [&](double n) { return s.pixels ? 100.0 * n / double(s.pixels) : 0.0; };
  std::string out;
  out += fmt::format("rays: {} pixels, {} hit ({:.2f} %), {} left max_distance ({:.2f} %)\n", s.pixels, s.hits,
                     percent(double(s.hits)), s.escaped, percent(double(s.escaped)));
  out += fmt::format("out of steps: {} primary ({:.3f} %), {} shadow\n", s.exhausted_primary, percent(s.exhausted_primary),
                     s.exhausted_shadow);
  if (!std::isnan(s.steps_mean))
    out += fmt::format("march steps per pixel: mean {:.1f}, p99 {:.0f}, max {:.0f}\n", s.steps_mean, s.steps_p99, s.steps_max);
  if (!std::isnan(s.evaluations_mean))
    out += fmt::format("primitive evaluations per pixel: mean {:.1f}, p99 {:.0f}\n", s.evaluations_mean, s.evaluations_p99);
  return out;
}

}  // namespace sdfc::rt
