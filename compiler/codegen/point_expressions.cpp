#include "codegen/point_expressions.h"

#include <array>

#include <fmt/format.h>

#include "codegen/glsl_literals.h"

namespace sdfc::codegen {

bool linear_part_is_identity(const ir::Node& n) {
  const auto& k = n.params;
  return k[0] == 1 && k[1] == 0 && k[2] == 0 && k[3] == 0 && k[4] == 1 && k[5] == 0 && k[6] == 0 && k[7] == 0 && k[8] == 1;
}

std::string linear_part(const ir::Node& n) {
  const auto& k = n.params;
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
    const std::array<std::string, 3> o{param_text(n, 9), param_text(n, 10), param_text(n, 11)};  // in order (TableCapture)
    return fmt::format("{} + vec3({}, {}, {})", p, o[0], o[1], o[2]);
  }
  std::string a = linear_part(n);
  const std::array<std::string, 3> o{param_text(n, 9), param_text(n, 10), param_text(n, 11)};  // after the matrix (TableCapture)
  return fmt::format("{} * {} + vec3({}, {}, {})", a, p, o[0], o[1], o[2]);
}

std::string repeated_point(const ir::Node& n, const std::string& p) {
  const auto& k = n.params;
  std::string c[3];
  for (int i = 0; i < 3; ++i) {
    std::string x = fmt::format("{}.{}", p, "xyz"[i]);
    if (k[i] == 0) c[i] = x;
    else if (k[3 + i] == 0) c[i] = fmt::format("repeat_axis({}, {})", x, float_literal(k[i]));
    else {
      const std::array<std::string, 2> l{float_literal(k[i]), float_literal(k[3 + i])};  // in order (TableCapture)
      c[i] = fmt::format("repeat_axis_limited({}, {}, {})", x, l[0], l[1]);
    }
  }
  return fmt::format("vec3({}, {}, {})", c[0], c[1], c[2]);
}

std::string mirrored_point(const ir::Node& n, const std::string& p) {
  std::string c[3];
  for (int i = 0; i < 3; ++i)
    c[i] = n.params[i] != 0 ? fmt::format("abs({}.{})", p, "xyz"[i]) : fmt::format("{}.{}", p, "xyz"[i]);
  return fmt::format("vec3({}, {}, {})", c[0], c[1], c[2]);
}

const char* polar_plane(const ir::Node& n) {
  static constexpr const char* kPlane[3] = {"yz", "xz", "xy"};  // grammar/reference.md's repeat_polar angles
  return kPlane[static_cast<int>(n.params[1])];
}

std::string polar_turn(const ir::Node& n, const std::string& p) {
  return fmt::format("polar_turn({}.{}, {})", p, polar_plane(n), float_literal(n.params[0]));
}

std::string elongation(const ir::Node& n) { return vec3_literal(n.params[0], n.params[1], n.params[2]); }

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
