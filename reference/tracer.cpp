#include "tracer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "evaluator.h"
#include "ir/camera_rays.h"

namespace sdfc::reference {

namespace {

ir::Vec3 along(ir::Vec3 o, ir::Vec3 d, double t) { return {o.x + d.x * t, o.y + d.y * t, o.z + d.z * t}; }

}  // namespace

double hit_tolerance(const ir::Module& module, double reach) { return hit_tolerance(module, reach, 0, 0); }

double hit_tolerance(const ir::Module& module, double reach, double t, double pixel_angle, TraceOptions options) {
  const ir::RenderSettings& s = module.settings;
  double user = options.epsilon > 0 ? options.epsilon : std::max(s.epsilon, s.epsilon_pixels * pixel_angle * t);
  return std::max(user, reach * ir::kHitSpacings * ir::kFloatSpacing);
}

double camera_reach(const ir::Module& module, ir::Vec3 point) {
  const ir::Vec3& camera = module.camera.position;
  return std::max({std::abs(point.x - camera.x), std::abs(point.y - camera.y), std::abs(point.z - camera.z)});
}

TraceImage TraceImage::blank(std::uint32_t width, std::uint32_t height) {
  TraceImage image;
  image.width = width, image.height = height;
  const std::size_t pixels = std::size_t{width} * height;
  image.depth.assign(pixels, -1);
  image.material.assign(pixels, 0);
  image.normal.assign(pixels, {});
  image.steps.assign(pixels, 0);
  return image;
}

double pixel_angle(const ir::Module& module, std::uint32_t height) {
  return 2 * ir::camera_basis(module.camera).tan_half_fov / height;
}

TraceResult trace_ray(const ir::Module& module, ir::Vec3 origin, ir::Vec3 direction, TraceOptions options,
                      double pixel_angle) {
  const ir::RenderSettings& s = module.settings;
  const std::uint32_t max_steps = options.max_steps ? options.max_steps : s.max_steps;
  const double reach = camera_reach(module, origin);
  TraceResult r;
  double t = 0, closest = INFINITY, closest_t = 0;
  bool sided = false;
  for (std::uint32_t i = 0; i < max_steps; ++i) {
    r.steps = i + 1;
    ir::Vec3 p = along(origin, direction, t);
    double d = r.side * distance(module, p);
    double tolerance = hit_tolerance(module, reach + t, t, pixel_angle, options);
    if (!sided) {
      if (t == 0 && std::abs(d) < tolerance) {  // on a surface: decide a little way along
        t = 4 * std::max(tolerance, options.epsilon > 0 ? options.epsilon : s.epsilon);
        continue;
      }
      if (d < 0) r.side = -1, d = -d;
      sided = true;
    }
    if (d < tolerance) {
      r.depth = t;
      break;
    }
    if (d < closest) closest = d, closest_t = t;
    t += d * s.step_scale;  // the compiler's Lipschitz step reduction, as the GPU does
    if (t > s.max_distance) return r;
  }
  if (r.depth < 0) {
    r.exhausted = true;
    r.depth = closest_t;
  }
  Sample hit = evaluate(module, along(origin, direction, r.depth));
  double len = std::sqrt(hit.gradient.x * hit.gradient.x + hit.gradient.y * hit.gradient.y + hit.gradient.z * hit.gradient.z);
  r.material = hit.material;
  // As scene_normal(): a vanishing gradient (a centre, a crease) gives "up", not NaN.
  r.normal = len > 0 ? ir::Vec3{r.side * hit.gradient.x / len, r.side * hit.gradient.y / len, r.side * hit.gradient.z / len}
                     : ir::Vec3{0, 1, 0};
  return r;
}

void parallel_rows(std::uint32_t height, unsigned threads, const std::function<void(std::uint32_t)>& row) {
  std::atomic<std::uint32_t> next_row{0};
  auto work = [&] {
    for (std::uint32_t y; (y = next_row.fetch_add(1)) < height;) row(y);
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, std::max<std::uint32_t>(height, 1));
  std::vector<std::jthread> helpers;
  for (unsigned i = 1; i < threads; ++i) helpers.emplace_back(work);
  work();
}  // helpers join here

TraceImage trace(const ir::Module& module, std::uint32_t width, std::uint32_t height, unsigned threads,
                 TraceOptions options) {
  TraceImage image = TraceImage::blank(width, height);

  const ir::CameraBasis basis = ir::camera_basis(module.camera);
  const double angle = pixel_angle(module, height);
  std::atomic<std::size_t> exhausted{0};
  parallel_rows(height, threads, [&](std::uint32_t y) {
    for (std::uint32_t x = 0; x < width; ++x) {
      TraceResult r = trace_ray(module, basis.position, ir::camera_ray(basis, x, y, width, height), options, angle);
      std::size_t i = image.index(x, y);
      exhausted += r.exhausted;
      image.store(i, r);
    }
  });
  image.exhausted = exhausted;
  return image;
}

}  // namespace sdfc::reference
