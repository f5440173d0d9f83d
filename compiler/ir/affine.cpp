#include "ir/affine.h"

#include <algorithm>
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

Mat3 inverse(const Mat3& m) {
  double c00 = m[4] * m[8] - m[5] * m[7], c01 = m[5] * m[6] - m[3] * m[8], c02 = m[3] * m[7] - m[4] * m[6];
  double det = m[0] * c00 + m[1] * c01 + m[2] * c02;
  double k = 1 / det;
  return {c00 * k, (m[2] * m[7] - m[1] * m[8]) * k, (m[1] * m[5] - m[2] * m[4]) * k,
          c01 * k, (m[0] * m[8] - m[2] * m[6]) * k, (m[2] * m[3] - m[0] * m[5]) * k,
          c02 * k, (m[1] * m[6] - m[0] * m[7]) * k, (m[0] * m[4] - m[1] * m[3]) * k};
}

// Eigenvalues of the symmetric mᵀm in closed form (the trigonometric method
// for symmetric 3×3 matrices); singular values are their square roots.
SingularValues singular_values(const Mat3& m) {
  Mat3 a = multiply(transpose(m), m);
  double p1 = a[1] * a[1] + a[2] * a[2] + a[5] * a[5];
  double q = (a[0] + a[4] + a[8]) / 3;
  double e[3];
  if (p1 == 0) {
    e[0] = a[0], e[1] = a[4], e[2] = a[8];
  } else {
    double p2 = (a[0] - q) * (a[0] - q) + (a[4] - q) * (a[4] - q) + (a[8] - q) * (a[8] - q) + 2 * p1;
    double p = std::sqrt(p2 / 6);
    Mat3 b;
    for (int i = 0; i < 9; ++i) b[i] = (a[i] - (i % 4 == 0 ? q : 0)) / p;
    double det_b = b[0] * (b[4] * b[8] - b[5] * b[7]) - b[1] * (b[3] * b[8] - b[5] * b[6]) + b[2] * (b[3] * b[7] - b[4] * b[6]);
    double r = std::clamp(det_b / 2, -1.0, 1.0);
    double phi = std::acos(r) / 3;
    e[0] = q + 2 * p * std::cos(phi);
    e[2] = q + 2 * p * std::cos(phi + 2 * std::numbers::pi / 3);
    e[1] = 3 * q - e[0] - e[2];
  }
  double hi = std::max({e[0], e[1], e[2]}), lo = std::min({e[0], e[1], e[2]});
  return {std::sqrt(std::max(hi, 0.0)), std::sqrt(std::max(lo, 0.0))};
}

double length(const ir::Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
ir::Vec3 plus(const ir::Vec3& a, const ir::Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
ir::Vec3 minus(const ir::Vec3& a, const ir::Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

ir::Vec3 normalize(const ir::Vec3& v) {
  double l = length(v);
  return {v.x / l, v.y / l, v.z / l};
}

}  // namespace sdfc
