#include "analytic.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ir/affine.h"

namespace sdfc::reference::analytic {

namespace {

double dot(ir::Vec3 a, ir::Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

}  // namespace

double ray_sphere(ir::Vec3 origin, ir::Vec3 direction, ir::Vec3 center, double radius) {
  // |oc + t d|^2 = r^2  →  a t^2 + 2 b t + c = 0
  ir::Vec3 oc = minus(origin, center);
  double a = dot(direction, direction), b = dot(oc, direction), c = dot(oc, oc) - radius * radius;
  if (c <= 0) return 0;
  double disc = b * b - a * c;
  if (disc < 0) return -1;
  // Outside, the roots share a sign (product c / a > 0): the nearer one or none.
  double t = (-b - std::sqrt(disc)) / a;
  return t >= 0 ? t : -1;
}

double ray_half_space(ir::Vec3 origin, ir::Vec3 direction, ir::Vec3 normal, double offset) {
  double height = dot(origin, normal) - offset;
  if (height <= 0) return 0;
  double rate = dot(direction, normal);
  if (rate >= 0) return -1;  // parallel or leaving: never reaches the plane
  return height / -rate;
}

double ray_box(ir::Vec3 origin, ir::Vec3 direction, ir::Vec3 center, ir::Vec3 half_extents) {
  const double o[3] = {origin.x - center.x, origin.y - center.y, origin.z - center.z};
  const double d[3] = {direction.x, direction.y, direction.z};
  const double h[3] = {half_extents.x, half_extents.y, half_extents.z};
  double enter = 0, leave = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0) {  // parallel to this slab: inside it for all t, or never
      if (std::abs(o[i]) > h[i]) return -1;
      continue;
    }
    double t0 = (-h[i] - o[i]) / d[i], t1 = (h[i] - o[i]) / d[i];
    enter = std::max(enter, std::min(t0, t1));
    leave = std::min(leave, std::max(t0, t1));
  }
  return enter <= leave ? enter : -1;
}

}  // namespace sdfc::reference::analytic
