// A CPU sphere tracer mirroring shaders/march.glsl, in double precision, with
// the module's render settings and camera.
#pragma once
#include <cstdint>
#include <vector>

#include "ir/ir.h"

namespace sdfc::reference {

struct TraceResult {
  double depth = -1;           // t along the ray at the hit; -1 on a miss
  std::uint32_t steps = 0;     // distance evaluations the march made (hit or miss)
  std::uint32_t material = 0;  // at the hit; 0 on a miss
  ir::Vec3 normal;             // unit gradient at the hit, (0, 1, 0) where it vanishes; 0 on a miss
  bool hit() const { return depth >= 0; }
};

// March from `origin` along unit `direction`: t = 0; up to max_steps times,
// d = sdf(origin + t direction); d < epsilon is a hit at t; t += d; t > max_distance is a miss.
TraceResult trace_ray(const ir::Module& module, ir::Vec3 origin, ir::Vec3 direction);

// Row-major, (0, 0) the top-left pixel, as the GPU's output buffer.
struct TraceImage {
  std::uint32_t width = 0, height = 0;
  std::vector<double> depth;  // -1 = miss
  std::vector<std::uint32_t> material;
  std::vector<ir::Vec3> normal;  // unit gradient at the hit
  std::vector<std::uint32_t> steps;
  std::size_t index(std::uint32_t x, std::uint32_t y) const { return std::size_t{y} * width + x; }
};

// Primary rays through every pixel centre (ir::camera_ray). Rows are shared out
// over `threads` threads (0: hardware_concurrency); every pixel is independent,
// so the image does not depend on the thread count.
TraceImage trace(const ir::Module& module, std::uint32_t width, std::uint32_t height, unsigned threads = 0);

}  // namespace sdfc::reference
