// Warm-up frames before timed ones, shared by the benchmark and the sweep.
#pragma once
#include <cstdint>

#include "renderer.h"

namespace sdfc::bench {

// At least `frames` untimed frames, and more until kWarmUpMs have passed: a
// discrete GPU idles at a low clock while the CPU compiles and builds the
// pipeline (the H100 sat at 360 of 1980 MHz), and three frames of a fast
// scene are over before it boosts, so those rows measured the clock ramp.
constexpr double kWarmUpMs = 300;
void warm_up_clocks(rt::Renderer& renderer, std::uint32_t width, std::uint32_t height, int frames);

}  // namespace sdfc::bench
