#include "shading.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "evaluator.h"
#include "ir/camera_rays.h"

namespace sdfc::reference {

namespace {

using ir::Vec3;

Vec3 add(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 sub(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 scaled(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
Vec3 times(Vec3 a, Vec3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double length(Vec3 a) { return std::sqrt(dot(a, a)); }

struct Shader {
  const ir::Module& m;
  TraceOptions options;
  double pixel_angle;
  double epsilon() const { return options.epsilon > 0 ? options.epsilon : m.settings.epsilon; }
  std::uint32_t shadow_steps() const { return options.max_steps ? options.max_steps : m.settings.shadow_steps; }

  // The light reaching p from direction l within max_t: 1 or 0 (hard); for
  // soft shadows the penumbra's definition itself, min over the whole ray of
  // softness·d(t)/t, found by brute force rather than by the GPU's estimate
  // at its march points: steps of a quarter of the safe distance (so no
  // occluder is stepped over and every dip of d/t is bracketed), each local
  // minimum of d/t refined by golden-section search to 1e-9 of t.
  // Exhausted marches count as lit. As the GPU, the shadow ray hits at the
  // primary ray's tolerance at its hit (hit_t).
  double shadow(Vec3 origin, Vec3 l, double max_t, double hit_t, std::size_t& exhausted) const {
    const ir::RenderSettings& s = m.settings;
    const bool soft = s.shadows == ir::ShadowKind::Soft;
    const double reach = camera_reach(m, origin);
    const double fraction = soft ? 0.25 : 1.0;
    auto ratio = [&](double t) { return distance(m, add(origin, scaled(l, t))) / t; };
    double t = 0, lit = 1;
    double before = INFINITY, at = INFINITY, t_before = 0, t_at = 0;  // the last two samples of d/t
    const std::uint32_t steps = soft ? 4 * shadow_steps() + 64 : shadow_steps();
    for (std::uint32_t i = 0; i < steps; ++i) {
      const double d = distance(m, add(origin, scaled(l, t)));
      if (d < hit_tolerance(m, reach + t, hit_t, pixel_angle, options)) return 0;
      if (soft && t > 0) {
        const double now = d / t;
        if (at <= before && at <= now && t_before > 0) lit = std::min(lit, s.softness * refined_minimum(ratio, t_before, t));
        lit = std::min(lit, s.softness * now);
        before = at, at = now, t_before = t_at, t_at = t;
      }
      if (t >= max_t) return std::min(lit, 1.0);
      t = std::min(t + fraction * d * s.step_scale, max_t);  // the ray's end is a sample
    }
    ++exhausted;
    return std::min(lit, 1.0);
  }

  // The minimum of f over [a, b] by golden-section search (f unimodal there).
  template <class F>
  static double refined_minimum(const F& f, double a, double b) {
    const double g = (std::sqrt(5.0) - 1) / 2;
    double c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
    while (b - a > 1e-9 * b) {
      if (fc < fd) b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
      else a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
    }
    return std::min(fc, fd);
  }

  // What shaders/lighting/ambient_occlusion.glsl's N samples estimate, by
  // brute force: the shortfall of the field along the normal,
  // clamp((h - d(p + n h)) / h, 0, 1), integrated over the heights
  // (0, ao_distance] with the weight 2^(-h N / ao_distance) that halves from
  // one of the GPU's samples to the next, at 64 N midpoints. The GPU's sum
  // at h = i ao_distance / N is that integral's coarse Riemann sum.
  double occlusion(Vec3 p, Vec3 n) const {
    const ir::RenderSettings& s = m.settings;
    if (s.ao_samples == 0) return 1;
    const std::uint32_t steps = 64 * s.ao_samples;
    double occluded = 0, total = 0;
    for (std::uint32_t i = 0; i < steps; ++i) {
      const double h = s.ao_distance * (i + 0.5) / steps;
      const double weight = std::exp2(-h * s.ao_samples / s.ao_distance);
      const double d = distance(m, add(p, scaled(n, h)));
      occluded += weight * std::clamp((h - d) / h, 0.0, 1.0);
      total += weight;
    }
    return 1 - occluded / total;
  }

  Vec3 color(Vec3 origin, Vec3 rd, const TraceResult& hit, std::size_t& exhausted) const {
    if (!hit.hit()) return m.settings.background;
    const Vec3 p = add(origin, scaled(rd, hit.depth));
    const Vec3 n = hit.normal;
    const ir::Material mat = evaluate(m, p).blended;
    const bool outside = hit.side > 0;
    double ao = outside && m.settings.ao_samples > 0 ? occlusion(p, n) : 1;
    Vec3 c = scaled(times(m.ambient, mat.diffuse), ao);
    // The shadow ray's start: a tenth of the pixel footprint (as the GPU's
    // surface_delta) or a few epsilons off the surface, twice over.
    const double h = std::max(0.1 * hit.depth * pixel_angle, 4 * epsilon());
    const Vec3 shadow_origin = add(p, scaled(n, 2 * h));
    const Vec3 v = scaled(rd, -1);
    for (const ir::Light& light : m.lights) {
      Vec3 l;
      double max_t = m.settings.max_distance;
      if (light.kind == ir::LightKind::Directional) {
        l = scaled(light.direction, -1);
      } else {
        Vec3 to_light = sub(light.position, p);
        max_t = length(to_light);
        l = scaled(to_light, 1 / std::max(max_t, 1e-20));
      }
      double lit = light.shadows && outside ? shadow(shadow_origin, l, max_t, hit.depth, exhausted) : 1;
      double n_dot_l = dot(n, l);
      if (n_dot_l <= 0 || lit <= 0) continue;
      Vec3 r = sub(scaled(n, 2 * n_dot_l), l);  // reflect(-l, n)
      double spec = mat.specular * std::pow(std::max(dot(r, v), 0.0), mat.shininess);
      Vec3 radiance = scaled(light.color, light.intensity);
      c = add(c, scaled(times(radiance, add(scaled(mat.diffuse, n_dot_l), {spec, spec, spec})), lit));
    }
    return c;
  }
};

}  // namespace

ShadedImage shade(const ir::Module& module, std::uint32_t width, std::uint32_t height, unsigned threads, TraceOptions options) {
  ShadedImage image;
  image.trace = TraceImage::blank(width, height);
  TraceImage& trace = image.trace;
  image.color.assign(trace.depth.size(), {});

  const ir::CameraBasis basis = ir::camera_basis(module.camera);
  const Shader shader{module, options, pixel_angle(module, height)};
  std::atomic<std::size_t> exhausted{0}, shadow_exhausted{0};
  parallel_rows(height, threads, [&](std::uint32_t y) {
    std::size_t row_shadow_exhausted = 0;
    for (std::uint32_t x = 0; x < width; ++x) {
      const Vec3 rd = ir::camera_ray(basis, x, y, width, height);
      TraceResult r = trace_ray(module, basis.position, rd, options, shader.pixel_angle);
      const std::size_t i = trace.index(x, y);
      exhausted += r.exhausted;
      trace.store(i, r);
      image.color[i] = shader.color(basis.position, rd, r, row_shadow_exhausted);
    }
    shadow_exhausted += row_shadow_exhausted;
  });
  trace.exhausted = exhausted;
  image.shadow_exhausted = shadow_exhausted;
  return image;
}

}  // namespace sdfc::reference
