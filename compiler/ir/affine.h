// Small double-precision affine helpers shared by the lowering, passes and the CPU reference.
#pragma once
#include <array>

#include "ir/ir.h"

namespace sdfc {

using Mat3 = std::array<double, 9>;  // row-major

Mat3 identity3();
Mat3 multiply(const Mat3& a, const Mat3& b);
Mat3 transpose(const Mat3& m);
ir::Vec3 mat_vec(const Mat3& m, const ir::Vec3& v);
// R = Rz * Ry * Rx: rotate about X, then Y, then Z (angles in degrees).
Mat3 rotation_xyz_degrees(const ir::Vec3& degrees);
ir::Vec3 normalize(const ir::Vec3& v);
Mat3 inverse(const Mat3& m);  // m must be invertible

// The largest and smallest singular values: how much m can stretch and shrink a vector.
struct SingularValues {
  double largest = 0;
  double smallest = 0;
};
SingularValues singular_values(const Mat3& m);
double length(const ir::Vec3& v);
ir::Vec3 plus(const ir::Vec3& a, const ir::Vec3& b);
ir::Vec3 minus(const ir::Vec3& a, const ir::Vec3& b);

}  // namespace sdfc
