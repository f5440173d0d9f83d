// What a render cost, per pixel, from frames the runtime already reads back:
// march steps (a frame in the steps view), primitive evaluations (a frame of
// an instrumented build), and the rays that ran out of steps or left
// max_distance. `sdfr --stats`, the viewer and the sweep report these.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "renderer.h"

namespace sdfc::rt {

struct RenderStats {
  std::size_t pixels = 0;
  std::size_t hits = 0;
  std::size_t escaped = 0;  // primary rays that left max_distance (background)
  std::uint32_t exhausted_primary = 0;
  std::uint32_t exhausted_shadow = 0;
  // Per pixel, primary ray only; NaN without a steps frame.
  double steps_mean = 0, steps_p99 = 0, steps_max = 0;
  // Per pixel, everything the pixel evaluated (march, normal, shadows, AO);
  // NaN without an instrumented frame.
  double evaluations_mean = 0, evaluations_p99 = 0;
};

// `shaded`: any view's frame (its t and exhausted counts); `steps`: a
// kViewSteps frame of the same shader, or null; `evaluations`: an
// instrumented build's frame, or null.
RenderStats render_stats(const Frame& shaded, const Frame* steps, const Frame* evaluations);

// Multi-line text for a terminal.
std::string format_stats(const RenderStats& stats);

}  // namespace sdfc::rt
