#include "image_agreement.h"

#include <algorithm>
#include <cmath>

namespace sdfc::extremes {

namespace {

constexpr double kNormalCosine = 0.95;  // 18 degrees
constexpr double kColourTolerance = 0.05;

// Whether some pixel within one pixel of (x, y) satisfies `agrees(j)`.
template <class F>
bool near_agreement(std::uint32_t width, std::uint32_t height, std::uint32_t x, std::uint32_t y, F agrees) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      int nx = int(x) + dx, ny = int(y) + dy;
      if (nx < 0 || ny < 0 || nx >= int(width) || ny >= int(height)) continue;
      if (agrees(std::size_t(ny) * width + std::size_t(nx))) return true;
    }
  return false;
}

}  // namespace

Agreement agree_with_reference(const rt::Frame& gpu, const reference::TraceImage& cpu, const ir::Module& module,
                               const std::vector<bool>& normal_defined, const std::vector<bool>& skipped) {
  const double angle = reference::pixel_angle(module, cpu.height);
  const double reach = reference::camera_reach(module, module.camera.position);
  Agreement a;
  a.off_mask.assign(std::size_t{gpu.width} * gpu.height, false);
  for (std::uint32_t y = 0; y < gpu.height; ++y)
    for (std::uint32_t x = 0; x < gpu.width; ++x) {
      const std::size_t i = std::size_t{y} * gpu.width + x;
      if (!skipped.empty() && skipped[i]) continue;
      ++a.pixels;
      const float* g = &gpu.pixels[(std::size_t{y} * gpu.width + x) * 4];
      const bool hit = g[3] >= 0;
      const double n[3] = {2.0 * g[0] - 1, 2.0 * g[1] - 1, 2.0 * g[2] - 1};
      bool ok = near_agreement(gpu.width, gpu.height, x, y, [&](std::size_t j) {
        double t = cpu.depth[j];
        if ((t >= 0) != hit) return false;
        if (!hit) return true;
        if (std::abs(g[3] - t) > 0.01 * t + 4 * reference::hit_tolerance(module, reach + t, t, angle)) return false;
        if (!normal_defined.empty() && !normal_defined[j]) return true;
        const ir::Vec3& r = cpu.normal[j];
        return n[0] * r.x + n[1] * r.y + n[2] * r.z >= kNormalCosine;
      });
      a.off += !ok;
      a.off_mask[i] = !ok;
    }
  return a;
}

Agreement agree_in_colour(const rt::Frame& a, const rt::Frame& b) {
  Agreement out;
  out.pixels = std::size_t{a.width} * a.height;
  out.off_mask.assign(out.pixels, false);
  for (std::uint32_t y = 0; y < a.height; ++y)
    for (std::uint32_t x = 0; x < a.width; ++x) {
      const float* p = &a.pixels[(std::size_t{y} * a.width + x) * 4];
      bool ok = near_agreement(a.width, a.height, x, y, [&](std::size_t j) {
        const float* q = &b.pixels[j * 4];
        if ((p[3] >= 0) != (q[3] >= 0)) return false;
        for (int c = 0; c < 3; ++c)
          if (std::abs(p[c] - q[c]) > kColourTolerance) return false;
        return true;
      });
      out.off += !ok;
      out.off_mask[std::size_t{y} * a.width + x] = !ok;
    }
  return out;
}

}  // namespace sdfc::extremes
