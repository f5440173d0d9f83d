#include "ir/node_fields.h"
#include "analysis/field.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "analysis/bounds.h"
#include "ir/op_info.h"

namespace sdfc::analysis {
namespace {

using ir::at;

// GLSL's vector helpers, in double.
struct V2 {
  double x, y;
};
struct V3 {
  double x, y, z;
};
V2 operator+(V2 a, V2 b) { return {a.x + b.x, a.y + b.y}; }
V2 operator-(V2 a, V2 b) { return {a.x - b.x, a.y - b.y}; }
V2 operator*(V2 a, double s) { return {a.x * s, a.y * s}; }
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(V2 a, V2 b) { return a.x * b.x + a.y * b.y; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double length(V2 a) { return std::sqrt(dot(a, a)); }
double length(V3 a) { return std::sqrt(dot(a, a)); }
V2 max0(V2 a) { return {std::max(a.x, 0.0), std::max(a.y, 0.0)}; }
V3 max0(V3 a) { return {std::max(a.x, 0.0), std::max(a.y, 0.0), std::max(a.z, 0.0)}; }
V3 abs(V3 a) { return {std::abs(a.x), std::abs(a.y), std::abs(a.z)}; }
double clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }
double sign(double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; }
double glsl_mod(double x, double y) { return x - y * std::floor(x / y); }
double length_xz(V3 p) { return std::sqrt(p.x * p.x + p.z * p.z); }
double max3(V3 a) { return std::max(a.x, std::max(a.y, a.z)); }

// A vector field's three params (ir::at names its first).
V3 field3(const ir::Params& k, int first) { return {k[first], k[first + 1], k[first + 2]}; }

// shaders/sdf/box.glsl's body, shared by the boxes built from it.
double box_of(V3 q) { return length(max0(q)) + std::min(max3(q), 0.0); }

// shaders/sdf/*.glsl, argument order as codegen/primitive_calls.cpp passes params.
double primitive(const ir::Node& n, V3 p) {
  const auto& k = n.params;
  using enum ir::Op;
  switch (n.op) {
    case ir::Op::Sphere: return length(p) - k[at(Sphere, "radius")];
    case ir::Op::Box: return box_of(abs(p) - field3(k, at(Box, "half_size")));
    case ir::Op::RoundBox: {
      const double r = k[at(RoundBox, "rounding")];
      return box_of(abs(p) - field3(k, at(RoundBox, "half_size")) + V3{r, r, r}) - r;
    }
    case ir::Op::BoxFrame: {
      const double e = k[at(BoxFrame, "half_thickness")];
      V3 q0 = abs(p) - field3(k, at(BoxFrame, "half_size"));
      V3 q = abs(q0 + V3{e, e, e}) - V3{e, e, e};
      return std::min({box_of({q0.x, q.y, q.z}), box_of({q.x, q0.y, q.z}), box_of({q.x, q.y, q0.z})});
    }
    case ir::Op::Torus: return length(V2{length_xz(p) - k[at(Torus, "radius")], p.y}) - k[at(Torus, "tube")];
    case ir::Op::CappedTorus: {
      const double ra = k[at(CappedTorus, "radius")], rb = k[at(CappedTorus, "tube")];
      const V2 sc{k[at(CappedTorus, "sin_half_angle")], k[at(CappedTorus, "cos_half_angle")]}, q{std::abs(p.x), p.z};
      const double m = (sc.y * q.x > sc.x * q.y) ? dot(q, sc) : length(q);
      return std::sqrt(std::max(dot(p, p) + ra * ra - 2.0 * ra * m, 0.0)) - rb;
    }
    case ir::Op::Link: {
      const V3 q{p.x, std::max(std::abs(p.y) - k[at(Link, "half_length")], 0.0), p.z};
      return length(V2{length(V2{q.x, q.y}) - k[at(Link, "radius")], q.z}) - k[at(Link, "tube")];
    }
    case ir::Op::InfiniteCylinder: return length_xz(p) - k[at(InfiniteCylinder, "radius")];
    case ir::Op::Cylinder: {
      const V2 d{std::abs(length_xz(p)) - k[at(Cylinder, "radius")], std::abs(p.y) - k[at(Cylinder, "half_height")]};
      return std::min(std::max(d.x, d.y), 0.0) + length(max0(d));
    }
    case ir::Op::RoundedCylinder: {
      const V2 d{length_xz(p) - k[at(RoundedCylinder, "core_radius")], std::abs(p.y) - k[at(RoundedCylinder, "core_half_height")]};
      return std::min(std::max(d.x, d.y), 0.0) + length(max0(d)) - k[at(RoundedCylinder, "rounding")];
    }
    case ir::Op::Cone: {
      const double r = k[at(Cone, "radius")], h = k[at(Cone, "height")];
      const V2 q{r, -h}, w{length_xz(p), p.y - h};
      const V2 a = w - q * clamp(dot(w, q) / dot(q, q), 0.0, 1.0);
      const V2 b = w - V2{q.x * clamp(w.x / q.x, 0.0, 1.0), q.y};
      const double d = std::min(dot(a, a), dot(b, b));
      const double s = std::max(w.y * q.x - w.x * q.y, q.y - w.y);
      return std::sqrt(d) * sign(s);
    }
    case ir::Op::CappedCone: {
      const double h = k[at(CappedCone, "half_height")], r1 = k[at(CappedCone, "bottom_radius")], r2 = k[at(CappedCone, "top_radius")];
      const V2 q{length_xz(p), p.y}, k1{r2, h}, k2{r2 - r1, 2.0 * h};
      const V2 ca{q.x - std::min(q.x, q.y < 0.0 ? r1 : r2), std::abs(q.y) - h};
      const V2 cb = q - k1 + k2 * clamp(dot(k1 - q, k2) / dot(k2, k2), 0.0, 1.0);
      const double s = (cb.x < 0.0 && ca.y < 0.0) ? -1.0 : 1.0;
      return s * std::sqrt(std::min(dot(ca, ca), dot(cb, cb)));
    }
    case ir::Op::RoundCone: {
      const double r1 = k[at(RoundCone, "bottom_radius")], r2 = k[at(RoundCone, "top_radius")], y1 = k[at(RoundCone, "bottom_y")], h = k[at(RoundCone, "length")];
      const V2 nv{k[at(RoundCone, "side_nx")], k[at(RoundCone, "side_ny")]}, q{length_xz(p), p.y - y1};
      const double along = dot(q, V2{-nv.y, nv.x});
      if (along < 0.0) return length(q) - r1;
      if (along > nv.x * h) return length(q - V2{0.0, h}) - r2;
      return dot(q, nv) - r1;
    }
    case ir::Op::Plane: return dot(p, field3(k, at(Plane, "normal")));
    case ir::Op::HexPrism: {
      const double kx = -0.8660254037844386, ky = 0.5, kz = 0.5773502691896258;
      V3 q = abs(p);
      const double fold = 2.0 * std::min(kx * q.x + ky * q.z, 0.0);
      q.x -= fold * kx;
      q.z -= fold * ky;
      const V2 d{length(V2{q.x - clamp(q.x, -kz * k[at(HexPrism, "apothem")], kz * k[at(HexPrism, "apothem")]), q.z - k[at(HexPrism, "apothem")]}) * sign(q.z - k[at(HexPrism, "apothem")]), q.y - k[at(HexPrism, "half_height")]};
      return std::min(std::max(d.x, d.y), 0.0) + length(max0(d));
    }
    case ir::Op::TriPrism:
      return std::max(std::abs(p.y) - k[at(TriPrism, "half_height")], std::max(std::abs(p.x) * 0.8660254037844386 + p.z * 0.5, -p.z) - k[at(TriPrism, "apothem")]);
    case ir::Op::Capsule: {
      V3 q = p;
      q.y -= clamp(q.y, -k[at(Capsule, "half_length")], k[at(Capsule, "half_length")]);
      return length(q) - k[at(Capsule, "radius")];
    }
    case ir::Op::Ellipsoid: {
      const V3 r{k[at(Ellipsoid, "radii", 0)], k[at(Ellipsoid, "radii", 1)], k[at(Ellipsoid, "radii", 2)]};
      const double squashed = (length(V3{p.x / r.x, p.y / r.y, p.z / r.z}) - 1.0) * std::min({r.x, r.y, r.z});
      return std::max(squashed, length(p) - max3(r));
    }
    case ir::Op::Octahedron: {
      const double s = k[at(Octahedron, "radius")];
      const V3 a = abs(p);
      const double m = a.x + a.y + a.z - s;
      V3 q;
      if (3.0 * a.x < m) q = a;
      else if (3.0 * a.y < m) q = {a.y, a.z, a.x};
      else if (3.0 * a.z < m) q = {a.z, a.x, a.y};
      else return m * 0.5773502691896258;
      const double t = clamp(0.5 * (q.z - q.y + s), 0.0, s);
      return length(V3{q.x, q.y - s + t, q.z - t});
    }
    case ir::Op::Pyramid: {
      const double w = k[at(Pyramid, "base")], h = k[at(Pyramid, "height_over_base")];
      V3 q{p.x / w, p.y / w, p.z / w};
      if (q.y < 0.0) {
        const double ex = std::max(std::abs(q.x) - 0.5, 0.0), ez = std::max(std::abs(q.z) - 0.5, 0.0);
        return w * length(V3{ex, q.y, ez});
      }
      const double m2 = h * h + 0.25;
      q.x = std::abs(q.x), q.z = std::abs(q.z);
      if (q.z > q.x) std::swap(q.x, q.z);
      q.x -= 0.5, q.z -= 0.5;
      const V3 r{q.z, h * q.y - 0.5 * q.x, h * q.x + 0.5 * q.y};
      const double s = std::max(-r.x, 0.0);
      const double t = clamp((r.y - 0.5 * q.z) / (m2 + 0.25), 0.0, 1.0);
      const double a = m2 * (r.x + s) * (r.x + s) + r.y * r.y;
      const double b = m2 * (r.x + 0.5 * t) * (r.x + 0.5 * t) + (r.y - m2 * t) * (r.y - m2 * t);
      const double d2 = std::min(r.y, -r.x * m2 - r.y * 0.5) > 0.0 ? 0.0 : std::min(a, b);
      const double sides = std::sqrt((d2 + r.z * r.z) / m2) * sign(r.z);
      return w * std::max(sides, -q.y);
    }
    SDFC_BINARY_CASES SDFC_UNARY_CASES break;
  }
  throw std::logic_error(fmt::format("internal compiler error: no field for primitive '{}'", ir::op_name(n.op)));
}

double smooth_min(double a, double b, double k) {  // ops/smooth.glsl
  const double h = clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
  return b + (a - b) * h - k * h * (1.0 - h);
}

// The binary operators of sdf_emitter.cpp with shaders/ops/.
double binary(const ir::Node& n, double a, double b) {
  const auto& k = n.params;
  using enum ir::Op;
  switch (n.op) {
    case ir::Op::Union: return std::min(a, b);
    case ir::Op::Intersect: return std::max(a, b);
    case ir::Op::Subtract: return std::max(a, -b);
    case ir::Op::SmoothUnion: return k[at(SmoothUnion, "k")] == 0 ? std::min(a, b) : smooth_min(a, b, k[at(SmoothUnion, "k")]);
    case ir::Op::SmoothIntersect: return k[at(SmoothIntersect, "k")] == 0 ? std::max(a, b) : -smooth_min(-a, -b, k[at(SmoothIntersect, "k")]);
    case ir::Op::SmoothSubtract: return k[at(SmoothSubtract, "k")] == 0 ? std::max(a, -b) : -smooth_min(-a, b, k[at(SmoothSubtract, "k")]);
    case ir::Op::ChamferUnion: return std::min(std::min(a, b), (a - k[at(ChamferUnion, "r")] + b) * std::sqrt(0.5));
    case ir::Op::StairsUnion: {  // ops/stairs.glsl
      const double r = k[at(StairsUnion, "r")], s = r / (k[at(StairsUnion, "steps")] + 1.0), u = b - r;
      return std::min(std::min(a, b), 0.5 * (u + a + std::abs(glsl_mod(u - a + s, 2.0 * s) - s)));
    }
    case ir::Op::ColumnsUnion: {  // ops/columns.glsl
      const double r = k[at(ColumnsUnion, "r")], count = k[at(ColumnsUnion, "columns")] + 1.0;
      if (!(a < r && b < r)) return std::min(a, b);
      const double column = r * std::sqrt(2.0) / ((count - 1.0) * 2.0 + std::sqrt(2.0));
      V2 q{(a + b) * std::sqrt(0.5), (b - a) * std::sqrt(0.5)};
      q.x += column * std::sqrt(2.0) - std::sqrt(0.5) * r;
      if (glsl_mod(count, 2.0) == 1.0) q.y += column;
      q.y -= 2.0 * column * std::floor(q.y / (2.0 * column) + 0.5);
      return std::min(std::min(std::min(length(q) - column, q.x), a), b);
    }
    case ir::Op::GrooveSubtract: return std::max(a, std::min(a + k[at(GrooveSubtract, "depth")], k[at(GrooveSubtract, "half_width")] - std::abs(b)));
    case ir::Op::TongueUnion: return std::min(a, std::max(a - k[at(TongueUnion, "height")], std::abs(b) - k[at(TongueUnion, "half_width")]));
    SDFC_PRIMITIVE_CASES SDFC_UNARY_CASES break;
  }
  throw std::logic_error(fmt::format("internal compiler error: '{}' is not a binary operator", ir::op_name(n.op)));
}

// ops/rotate2.glsl: (u, v) counter-clockwise by `angle`.
void rotate2(double& u, double& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const double nu = c * u - s * v, nv = s * u + c * v;
  u = nu, v = nv;
}

double& component(V3& p, int axis) { return axis == 0 ? p.x : axis == 1 ? p.y : p.z; }

double repeat_axis(double x, double c, double count) {  // ops/repeat.glsl
  if (c == 0) return x;
  if (count == 0) return x - c * std::floor(x / c + 0.5);
  const double half_span = 0.5 * (count - 1.0);
  return x - c * (clamp(std::floor(x / c + 0.5 + half_span), 0.0, count - 1.0) - half_span);
}

double evaluate(const ir::Module& m, ir::NodeId id, V3 p);

// A list is a left-deep chain as long as the list (100 000 objects at -O0):
// walked in a loop, never recursed down.
double evaluate_chain(const ir::Module& m, ir::NodeId top, V3 p) {
  std::vector<ir::NodeId> spine;
  ir::NodeId bottom = top;
  while (ir::operand_count(m.node(bottom).op) == 2) {
    spine.push_back(bottom);
    bottom = m.node(bottom).operands[0];
  }
  double d = evaluate(m, bottom, p);
  for (std::size_t i = spine.size(); i-- > 0;) {
    const ir::Node& n = m.node(spine[i]);
    d = binary(n, d, evaluate(m, n.operands[1], p));
  }
  return d;
}

// Twist and bend beyond their guard: the distance to the child's bounding
// sphere (sdf_emitter.cpp's rotate_plane).
double guarded(const ir::Node& n, V3 p, double inner) {
  const ir::DistortionGuard g = ir::guard(n);
  if (!g.active()) return inner;
  const double outside = length(p) - g.sphere_radius;
  return outside > g.threshold() ? outside : inner;
}

double evaluate(const ir::Module& m, ir::NodeId id, V3 p) {
  const ir::Node& n = m.node(id);
  const auto& k = n.params;
  using enum ir::Op;
  if (ir::is_primitive(n.op)) return primitive(n, p);
  if (ir::operand_count(n.op) == 2) return evaluate_chain(m, id, p);
  auto child = [&](V3 q) { return evaluate(m, n.operands[0], q); };
  switch (n.op) {
    case ir::Op::Round: return child(p) - k[at(Round, "r")];
    case ir::Op::Onion: return std::abs(child(p)) - k[at(Onion, "t")];
    case ir::Op::Displace: return child(p) + k[at(Displace, "amplitude")] * (std::sin(k[at(Displace, "frequency")] * p.x) * std::sin(k[at(Displace, "frequency")] * p.y) * std::sin(k[at(Displace, "frequency")] * p.z));
    case ir::Op::Elongate: return child({p.x - clamp(p.x, -k[at(Elongate, "h", 0)], k[at(Elongate, "h", 0)]), p.y - clamp(p.y, -k[at(Elongate, "h", 1)], k[at(Elongate, "h", 1)]), p.z - clamp(p.z, -k[at(Elongate, "h", 2)], k[at(Elongate, "h", 2)])});
    case ir::Op::Twist: {  // the point turned in the emitter's planes: x (z, y), y (x, z), z (y, x)
      const int axis = static_cast<int>(k[at(Twist, "axis")]);
      V3 q = p;
      const double angle = k[at(Twist, "rate")] * component(p, axis);
      if (axis == 0) rotate2(q.z, q.y, angle);
      else if (axis == 1) rotate2(q.x, q.z, angle);
      else rotate2(q.y, q.x, angle);
      return guarded(n, p, child(q));
    }
    case ir::Op::Bend: {  // the plane (y, x) by rate x
      V3 q = p;
      rotate2(q.y, q.x, k[at(Bend, "rate")] * p.x);
      return guarded(n, p, child(q));
    }
    case ir::Op::Repeat: return child({repeat_axis(p.x, k[at(Repeat, "period", 0)], k[at(Repeat, "count", 0)]), repeat_axis(p.y, k[at(Repeat, "period", 1)], k[at(Repeat, "count", 1)]), repeat_axis(p.z, k[at(Repeat, "period", 2)], k[at(Repeat, "count", 2)])});
    case ir::Op::Mirror: return child({k[at(Mirror, "axes", 0)] != 0 ? std::abs(p.x) : p.x, k[at(Mirror, "axes", 1)] != 0 ? std::abs(p.y) : p.y, k[at(Mirror, "axes", 2)] != 0 ? std::abs(p.z) : p.z});
    case ir::Op::RepeatPolar: {  // ops/polar.glsl in the plane (y, z), (x, z) or (x, y)
      const int axis = static_cast<int>(k[at(RepeatPolar, "axis")]);
      V3 q = p;
      double& u = component(q, axis == 0 ? 1 : 0);
      double& v = component(q, axis == 2 ? 1 : 2);
      const double sector = 2.0 * std::numbers::pi / k[at(RepeatPolar, "count")];
      const double angle = (u != 0.0 || v != 0.0) ? std::atan2(v, u) : 0.0;
      rotate2(u, v, -sector * std::floor(angle / sector + 0.5));
      return child(q);
    }
    case ir::Op::Transform: {  // q = L p + o, the distance times s
      const Mat3 l = ir::transform_linear(n);
      const ir::Vec3 o = ir::transform_offset(n);
      const V3 q{l[0] * p.x + l[1] * p.y + l[2] * p.z + o.x, l[3] * p.x + l[4] * p.y + l[5] * p.z + o.y,
                 l[6] * p.x + l[7] * p.y + l[8] * p.z + o.z};
      return child(q) * ir::transform_scale(n);
    }
    SDFC_PRIMITIVE_CASES SDFC_BINARY_CASES break;
  }
  throw std::logic_error(fmt::format("internal compiler error: no field for '{}'", ir::op_name(n.op)));
}

}  // namespace

double field_distance(const ir::Module& module, ir::Vec3 p) { return field_distance(module, module.root, p); }

double field_distance(const ir::Module& module, ir::NodeId node, ir::Vec3 p) {
  return evaluate(module, node, {p.x, p.y, p.z});
}

ir::Vec3 field_gradient(const ir::Module& module, ir::Vec3 p, double h) {
  auto d = [&](double dx, double dy, double dz) { return field_distance(module, {p.x + dx, p.y + dy, p.z + dz}); };
  return {(d(h, 0, 0) - d(-h, 0, 0)) / (2 * h), (d(0, h, 0) - d(0, -h, 0)) / (2 * h), (d(0, 0, h) - d(0, 0, -h)) / (2 * h)};
}

}  // namespace sdfc::analysis
