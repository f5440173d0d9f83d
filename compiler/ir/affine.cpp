#include "ir/affine.h"

#include <cmath>
#include <numbers>

namespace sdfc {

Mat3 identity3() { return {1, 0, 0, 0, 1, 0, 0, 0, 1}; }

Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i * 3 + j] += a[i * 3 + k] * b[k * 3 + j];
  return r;
}

Mat3 transpose(const Mat3& m) { return {m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]}; }

ir::Vec3 mat_vec(const Mat3& m, const ir::Vec3& v) {
  return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z, m[6] * v.x + m[7] * v.y + m[8] * v.z};
}

// Exact values for multiples of 90 degrees keep rotated boxes axis-aligned bit for bit.
static void sin_cos_degrees(double degrees, double& s, double& c) {
  double turns = std::fmod(degrees, 360.0);
  if (turns < 0) turns += 360.0;
  if (turns == 0) { s = 0, c = 1; return; }
  if (turns == 90) { s = 1, c = 0; return; }
  if (turns == 180) { s = 0, c = -1; return; }
  if (turns == 270) { s = -1, c = 0; return; }
  double r = turns * std::numbers::pi / 180.0;
  s = std::sin(r), c = std::cos(r);
}

Mat3 rotation_xyz_degrees(const ir::Vec3& deg) {
  double sx, cx, sy, cy, sz, cz;
  sin_cos_degrees(deg.x, sx, cx);
  sin_cos_degrees(deg.y, sy, cy);
  sin_cos_degrees(deg.z, sz, cz);
  Mat3 rx{1, 0, 0, 0, cx, -sx, 0, sx, cx};
  Mat3 ry{cy, 0, sy, 0, 1, 0, -sy, 0, cy};
  Mat3 rz{cz, -sz, 0, sz, cz, 0, 0, 0, 1};
  return multiply(rz, multiply(ry, rx));
}

double length(const ir::Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

ir::Vec3 normalize(const ir::Vec3& v) {
  double l = length(v);
  return {v.x / l, v.y / l, v.z / l};
}

}  // namespace sdfc
