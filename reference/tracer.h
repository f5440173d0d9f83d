// A CPU sphere tracer mirroring shaders/march.glsl, in double precision, with
// the module's render settings and camera.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "ir/ir.h"

namespace sdfc::reference {

struct TraceResult {
  double depth = -1;           // t along the ray at the hit; -1 on a miss; the closest approach when exhausted
  std::uint32_t steps = 0;     // distance evaluations the march made (hit or miss)
  std::uint32_t material = 0;  // at the hit; 0 on a miss
  ir::Vec3 normal;             // unit gradient at the hit (towards the ray's side), (0, 1, 0) where it vanishes; 0 on a miss
  bool exhausted = false;      // ran out of steps; depth is then where the distance was smallest
  double side = 1;             // -1: the ray started inside a solid and marched -d
  bool hit() const { return depth >= 0; }
};

// How far a ray may march. By default the module's max_steps, as the GPU;
// `converged()` lifts the cap so that no ray of a test scene stops for lack of
// steps: the reference is then the surface, not the GPU's budget, and a
// shortfall on the GPU shows up as a difference (tests assert that no
// reference ray ran out).
struct TraceOptions {
  std::uint32_t max_steps = 0;  // 0: the module's
  // The hit tolerance's epsilon; 0: the module's (with its epsilon_pixels).
  // The sweep's reference sets a tiny one: the surface itself, not where a
  // setting stops.
  double epsilon = 0;
  static TraceOptions converged() { return {1'000'000}; }
  static TraceOptions exact(double epsilon) { return {1'000'000, epsilon}; }
};

// The largest coordinate of `point` relative to the camera: what the GPU's
// reach_of() sees in its camera-relative coordinates.
double camera_reach(const ir::Module& module, ir::Vec3 point);

// The shader's tolerance (shaders/tolerances.glsl) in double: a hit is d
// below epsilon or 16 float spacings of `reach` (the ray origin's largest
// camera-relative coordinate + t), whatever the precision of the evaluation,
// so that the reference and the GPU stop at the same surface. The GPU's
// coordinates are camera-relative (the camera-relative pass), so its reach
// |ro| is this camera-relative one whatever frame the module is in.
// With the module's epsilon_pixels, the tolerance also grows to that many
// pixel footprints at distance t (pixel_angle: 2 tan(fov / 2) / height).
double hit_tolerance(const ir::Module& module, double reach);
double hit_tolerance(const ir::Module& module, double reach, double t, double pixel_angle, TraceOptions options = {});

// March from `origin` along unit `direction`, as shaders/march.glsl: t = 0;
// the sign of the first distance picks the side (a ray starting inside
// marches -d; one starting on a surface decides a few epsilons along); up to
// max_steps times, d = side·sdf(origin + t direction); d below the hit
// tolerance is a hit at t; t += d·step_scale; t > max_distance is a miss;
// out of steps, the closest approach.
TraceResult trace_ray(const ir::Module& module, ir::Vec3 origin, ir::Vec3 direction, TraceOptions options = {},
                      double pixel_angle = 0);
// The angle a pixel of an image `height` rows high spans under the module's camera.
double pixel_angle(const ir::Module& module, std::uint32_t height);

// Row-major, (0, 0) the top-left pixel, as the GPU's output buffer.
struct TraceImage {
  std::uint32_t width = 0, height = 0;
  std::vector<double> depth;  // -1 = miss
  std::vector<std::uint32_t> material;
  std::vector<ir::Vec3> normal;  // unit gradient at the hit
  std::vector<std::uint32_t> steps;
  std::size_t exhausted = 0;  // rays that ran out of steps
  std::size_t index(std::uint32_t x, std::uint32_t y) const { return std::size_t{y} * width + x; }
  // width x height pixels, every one a miss.
  static TraceImage blank(std::uint32_t width, std::uint32_t height);
  // Pixel i's ray (not its exhausted count, which the caller sums).
  void store(std::size_t i, const TraceResult& r) {
    depth[i] = r.depth, material[i] = r.material, normal[i] = r.normal, steps[i] = r.steps;
  }
};

// Calls row(y) for every y < height, rows shared out over `threads` threads
// (0: hardware_concurrency); returns when all are done.
void parallel_rows(std::uint32_t height, unsigned threads, const std::function<void(std::uint32_t)>& row);

// Primary rays through every pixel centre (ir::camera_ray). Rows are shared out
// over `threads` threads (0: hardware_concurrency); every pixel is independent,
// so the image does not depend on the thread count.
TraceImage trace(const ir::Module& module, std::uint32_t width, std::uint32_t height, unsigned threads = 0,
                 TraceOptions options = {});

}  // namespace sdfc::reference
