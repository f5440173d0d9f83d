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

TraceResult trace_ray(const ir::Module& module, ir::Vec3 origin, ir::Vec3 direction) {
  const ir::RenderSettings& s = module.settings;
  TraceResult r;
  double t = 0;
  for (std::uint32_t i = 0; i < s.max_steps; ++i) {
    r.steps = i + 1;
    double d = distance(module, along(origin, direction, t));
    if (d < s.epsilon) {
      Sample hit = evaluate(module, along(origin, direction, t));
      double len = std::sqrt(hit.gradient.x * hit.gradient.x + hit.gradient.y * hit.gradient.y +
                             hit.gradient.z * hit.gradient.z);
      r.depth = t;
      r.material = hit.material;
      // As scene_normal(): a vanishing gradient (a centre, a crease) gives "up", not NaN.
      r.normal = len > 0 ? ir::Vec3{hit.gradient.x / len, hit.gradient.y / len, hit.gradient.z / len} : ir::Vec3{0, 1, 0};
      return r;
    }
    t += d * s.step_scale;  // the compiler's Lipschitz step reduction, as the GPU does
    if (t > s.max_distance) break;
  }
  return r;
}

TraceImage trace(const ir::Module& module, std::uint32_t width, std::uint32_t height, unsigned threads) {
  TraceImage image;
  image.width = width, image.height = height;
  std::size_t pixels = std::size_t{width} * height;
  image.depth.assign(pixels, -1);
  image.material.assign(pixels, 0);
  image.normal.assign(pixels, {});
  image.steps.assign(pixels, 0);

  const ir::CameraBasis basis = ir::camera_basis(module.camera);
  std::atomic<std::uint32_t> next_row{0};
  auto work = [&] {
    for (std::uint32_t y; (y = next_row.fetch_add(1)) < height;) {
      for (std::uint32_t x = 0; x < width; ++x) {
        TraceResult r = trace_ray(module, basis.position, ir::camera_ray(basis, x, y, width, height));
        std::size_t i = image.index(x, y);
        image.depth[i] = r.depth, image.material[i] = r.material, image.normal[i] = r.normal, image.steps[i] = r.steps;
      }
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, std::max<std::uint32_t>(height, 1));
  {
    std::vector<std::jthread> helpers;
    for (unsigned i = 1; i < threads; ++i) helpers.emplace_back(work);
    work();
  }  // joined here
  return image;
}

}  // namespace sdfc::reference
