#include "codegen/point_expressions.h"

#include <array>

#include <fmt/format.h>

#include "ir/node_fields.h"
#include "codegen/glsl_literals.h"

namespace sdfc::codegen {

bool linear_part_is_identity(const ir::Node& n) { return ir::transform_linear(n) == identity3(); }

std::string linear_part(const ir::Node& n) {
  const Mat3 k = ir::transform_linear(n);
  // A braced list keeps the capture order (TableCapture).
  const std::array<std::string, 9> c{float_literal(k[0]), float_literal(k[3]), float_literal(k[6]),
                                     float_literal(k[1]), float_literal(k[4]), float_literal(k[7]),
                                     float_literal(k[2]), float_literal(k[5]), float_literal(k[8])};
  return fmt::format("mat3({}, {}, {}, {}, {}, {}, {}, {}, {})", c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8]);
}

std::string transformed_point(const ir::Node& n, const std::string& p) {
  // The offset may be live (a param-driven position, rotated or not): its
  // params then hold only a factor, so it is always written by param_text.
  if (linear_part_is_identity(n)) {
    const std::array<std::string, 3> o{param_text(n, ir::kTransformOffset), param_text(n, ir::kTransformOffset + 1),
                                       param_text(n, ir::kTransformOffset + 2)};  // in order (TableCapture)
    return fmt::format("{} + vec3({}, {}, {})", p, o[0], o[1], o[2]);
  }
  std::string a = linear_part(n);
  const std::array<std::string, 3> o{param_text(n, ir::kTransformOffset), param_text(n, ir::kTransformOffset + 1),
                                     param_text(n, ir::kTransformOffset + 2)};  // after the matrix (TableCapture)
  return fmt::format("{} * {} + vec3({}, {}, {})", a, p, o[0], o[1], o[2]);
}

std::string repeated_point(const ir::Node& n, const std::string& p) {
  const auto& k = n.params;
  std::string c[3];
  for (int i = 0; i < 3; ++i) {
    std::string x = fmt::format("{}.{}", p, "xyz"[i]);
    const double period = k[ir::kRepeatPeriod + i], count = k[ir::kRepeatCount + i];
    if (period == 0) c[i] = x;
    else if (count == 0) c[i] = fmt::format("repeat_axis({}, {})", x, float_literal(period));
    else {
      const std::array<std::string, 2> l{float_literal(period), float_literal(count)};  // in order (TableCapture)
      c[i] = fmt::format("repeat_axis_limited({}, {}, {})", x, l[0], l[1]);
    }
  }
  return fmt::format("vec3({}, {}, {})", c[0], c[1], c[2]);
}

std::string mirrored_point(const ir::Node& n, const std::string& p) {
  std::string c[3];
  for (int i = 0; i < 3; ++i)
    c[i] = n.params[ir::kMirrorAxes + i] != 0 ? fmt::format("abs({}.{})", p, "xyz"[i]) : fmt::format("{}.{}", p, "xyz"[i]);
  return fmt::format("vec3({}, {}, {})", c[0], c[1], c[2]);
}

const char* polar_plane(const ir::Node& n) {
  static constexpr const char* kPlane[3] = {"yz", "xz", "xy"};  // grammar/reference.md's repeat_polar angles
  return kPlane[static_cast<int>(n.params[ir::kPolarAxis])];
}

std::string polar_turn(const ir::Node& n, const std::string& p) {
  return fmt::format("polar_turn({}.{}, {})", p, polar_plane(n), float_literal(n.params[ir::kPolarCount]));
}

std::string elongation(const ir::Node& n) {
  const ir::Vec3 h = ir::vec3_at(n, ir::kElongateH);
  return vec3_literal(h.x, h.y, h.z);
}

std::string sphere_distance(const analysis::BoundingSphere& s, const std::string& p) {
  std::string from_centre = s.center == ir::Vec3{} ? p : fmt::format("{} - {}", p, vec3_literal(s.center));
  return fmt::format("length({}) - {}", from_centre, float_literal(s.radius));
}

std::string sphere_may_beat(const analysis::BoundingSphere& s, double floor, const std::string& p, const std::string& best) {
  if (floor >= 1) return fmt::format("{} < {}", sphere_distance(s, p), best);
  // value >= floor * distance holds outside the sphere only, where the
  // product is >= 0: a best so far below 0 is beaten by no point outside, and
  // a point inside is always evaluated. The floor rounds down a little so
  // that float rounding of it cannot overstate it.
  return fmt::format("({}) * {} < max({}, 0.0)", sphere_distance(s, p), float_literal(floor * (1 - 1e-6)), best);
}

}  // namespace sdfc::codegen
