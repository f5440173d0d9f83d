#include "ir/camera_rays.h"

#include <cmath>
#include <numbers>

#include "ir/affine.h"

namespace sdfc::ir {

static Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

CameraBasis camera_basis(const Camera& c) {
  CameraBasis b;
  b.position = c.position;
  b.forward = normalize({c.target.x - c.position.x, c.target.y - c.position.y, c.target.z - c.position.z});
  b.right = normalize(cross(c.up, b.forward));  // left-handed, as in the seed's Unity: +x right, +y up, +z forward
  b.up = cross(b.forward, b.right);
  b.tan_half_fov = std::tan(c.fov_degrees * std::numbers::pi / 360.0);
  return b;
}

Vec3 camera_ray(const CameraBasis& b, std::uint32_t x, std::uint32_t y, std::uint32_t width, std::uint32_t height) {
  double ndc_x = (x + 0.5) / width * 2.0 - 1.0;
  double ndc_y = (y + 0.5) / height * 2.0 - 1.0;
  double aspect = static_cast<double>(width) / height;
  double sx = ndc_x * aspect * b.tan_half_fov, sy = -ndc_y * b.tan_half_fov;
  return normalize({b.forward.x + sx * b.right.x + sy * b.up.x, b.forward.y + sx * b.right.y + sy * b.up.y,
                    b.forward.z + sx * b.right.z + sy * b.up.z});
}

}  // namespace sdfc::ir
