#include "ir/node_fields.h"
#include "evaluator.h"

#include <array>
#include <cassert>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "analysis/bounds.h"
#include "dual.h"
#include "dual_trig.h"
#include "primitives.h"
#include "vec.h"

namespace sdfc::reference {

namespace {

using ir::at;

using std::cos;
using std::floor;
using std::sin;

// Material parameters, blended by smooth operators (values only: no gradient).
struct MaterialMix {
  ir::Vec3 diffuse;
  double specular = 0, shininess = 0;

  static MaterialMix of(const ir::Material& m) { return {m.diffuse, m.specular, m.shininess}; }
  // (1 - t)·a + t·b, like GLSL's mix.
  static MaterialMix mix(const MaterialMix& a, const MaterialMix& b, double t) {
    auto f = [t](double x, double y) { return x * (1 - t) + y * t; };
    return {{f(a.diffuse.x, b.diffuse.x), f(a.diffuse.y, b.diffuse.y), f(a.diffuse.z, b.diffuse.z)},
            f(a.specular, b.specular), f(a.shininess, b.shininess)};
  }
};

template <class T>
struct Value {
  T distance;
  std::uint32_t material;  // the dominant operand's index
  MaterialMix mix;
};

double value_of(double v) { return v; }
double value_of(const Dual& v) { return v.value; }

// Quilez's polynomial smooth minimum; h is the weight of a (as shaders/ops/smooth.glsl).
template <class T>
T smooth_weight(const T& a, const T& b, double k) {
  return clamp(T(0.5) + T(0.5) * (b - a) / T(k), T(0), T(1));
}

template <class T>
Value<T> smooth_min(const Value<T>& a, const Value<T>& b, double k) {
  T h = smooth_weight(a.distance, b.distance, k);
  T d = b.distance * (T(1) - h) + a.distance * h - T(k) * h * (T(1) - h);
  double w = value_of(h);
  return {d, w >= 0.5 ? a.material : b.material, MaterialMix::mix(b.mix, a.mix, w)};
}

template <class T>
Value<T> negated(Value<T> v) {
  v.distance = -v.distance;
  return v;
}

// GLSL's x - y·floor(x/y).
template <class T>
T glsl_mod(const T& x, double y) {
  return x - T(y) * floor(x / T(y));
}

// Rotates (u, v) counter-clockwise by angle (as shaders/ops/rotate2.glsl).
template <class T>
void rotate2(T& u, T& v, const T& angle) {
  T c = cos(angle), s = sin(angle);
  T nu = c * u - s * v, nv = s * u + c * v;
  u = nu, v = nv;
}

template <class T>
T repeat_axis(const T& x, double c, double count) {
  if (c == 0) return x;
  if (count == 0) return x - T(c) * floor(x / T(c) + T(0.5));
  double half_span = 0.5 * (count - 1);
  return x - T(c) * (clamp(floor(x / T(c) + T(0.5 + half_span)), T(0), T(count - 1)) - T(half_span));
}

template <class T>
T& axis_of(Point<T>& p, int axis) {
  return axis == 0 ? p.x : axis == 1 ? p.y : p.z;
}

// The plane across an axis, as polar repetition measures angles in it: x: (y, z), y: (x, z), z: (x, y).
constexpr int plane_u(int axis) { return axis == 0 ? 1 : 0; }
constexpr int plane_v(int axis) { return axis == 2 ? 1 : 2; }

// hg_sdf's pModPolar in its rotation form: (u, v) turned by the whole number
// of sectors that brings its angle into (-sector/2, sector/2], ties to the
// counter-clockwise sector; the origin (atan2 undefined in GLSL) stays.
template <class T>
void polar_fold(T& u, T& v, double sectors) {
  double x = value_of(u), y = value_of(v);
  double angle = x != 0 || y != 0 ? std::atan2(y, x) : 0;
  double sector = 2 * std::numbers::pi / sectors;
  rotate2(u, v, T(-sector * std::floor(angle / sector + 0.5)));
}

// Twist and bend beyond their guard radius answer with the distance to the
// child's bounding sphere (analysis::distortion_guard_radius), as the GPU does.
template <class T>
Value<T> guarded(const ir::Node& n, const Point<T>& p, Value<T> v) {
  const ir::DistortionGuard g = ir::guard(n);
  if (!g.active()) return v;
  T outside = length(p) - T(g.sphere_radius);
  if (outside > T(g.threshold())) v.distance = outside;
  return v;
}

// The binary operators, given both operands' values.
template <class T>
Value<T> combine(const ir::Node& n, const Value<T>& a, const Value<T>& b) {
  const auto& k = n.params;
  using enum ir::Op;
  switch (n.op) {
    // Hard CSG picks one operand whole: its distance and its material, with
    // the GPU's comparisons and tie side.
    case ir::Op::Union: {
      return a.distance <= b.distance ? a : b;
    }
    case ir::Op::Intersect: {
      return a.distance >= b.distance ? a : b;
    }
    case ir::Op::Subtract: {
      return a.distance >= -b.distance ? a : negated(b);
    }
    // k = 0 is the hard operator, as the code generator emits it.
    case ir::Op::SmoothUnion: {
      if (k[at(SmoothUnion, "k")] == 0) return a.distance <= b.distance ? a : b;
      return smooth_min(a, b, k[at(SmoothUnion, "k")]);
    }
    case ir::Op::SmoothIntersect: {  // smax(a, b) = -smin(-a, -b)
      if (k[at(SmoothIntersect, "k")] == 0) return a.distance >= b.distance ? a : b;
      return negated(smooth_min(negated(a), negated(b), k[at(SmoothIntersect, "k")]));
    }
    case ir::Op::SmoothSubtract: {  // smax(a, -b) = -smin(-a, b)
      if (k[at(SmoothSubtract, "k")] == 0) return a.distance >= -b.distance ? a : negated(b);
      return negated(smooth_min(negated(a), b, k[at(SmoothSubtract, "k")]));
    }
    case ir::Op::ChamferUnion: {  // hg_sdf fOpUnionChamfer
      Value<T> v = a.distance <= b.distance ? a : b;
      v.distance = min(v.distance, (a.distance - T(k[at(ChamferUnion, "r")]) + b.distance) * T(std::sqrt(0.5)));
      return v;
    }
    case ir::Op::StairsUnion: {  // hg_sdf fOpUnionStairs, whose n = steps + 1 makes `steps` steps
      Value<T> v = a.distance <= b.distance ? a : b;
      double s = k[at(StairsUnion, "r")] / (k[at(StairsUnion, "steps")] + 1);
      T u = b.distance - T(k[at(StairsUnion, "r")]);
      v.distance = min(v.distance, T(0.5) * (u + a.distance + abs(glsl_mod(u - a.distance + T(s), 2 * s) - T(s))));
      return v;
    }
    case ir::Op::ColumnsUnion: {  // hg_sdf fOpUnionColumns, whose n = columns + 1 makes `columns` columns
      Value<T> v = a.distance <= b.distance ? a : b;
      if (!(a.distance < T(k[at(ColumnsUnion, "r")]) && b.distance < T(k[at(ColumnsUnion, "r")]))) return v;
      double r = k[at(ColumnsUnion, "r")], count = k[at(ColumnsUnion, "columns")] + 1;
      double column = r * std::sqrt(2.0) / ((count - 1) * 2 + std::sqrt(2.0));
      // (a, b) turned by 45°, moved onto the seam's diagonal, repeated along it.
      T x = (a.distance + b.distance) * T(std::sqrt(0.5)) + T(column * std::sqrt(2.0) - std::sqrt(0.5) * r);
      T y = (b.distance - a.distance) * T(std::sqrt(0.5));
      if (std::fmod(count, 2) == 1) y = y + T(column);
      y = y - T(2 * column) * floor(y / T(2 * column) + T(0.5));
      v.distance = min(min(min(sqrt(x * x + y * y) - T(column), x), a.distance), b.distance);
      return v;
    }
    case ir::Op::GrooveSubtract: {  // hg_sdf fOpGroove: b only shapes a, whose material stays
      Value<T> v = a;
      v.distance = max(a.distance, min(a.distance + T(k[at(GrooveSubtract, "depth")]), T(k[at(GrooveSubtract, "half_width")]) - abs(b.distance)));
      return v;
    }
    case ir::Op::TongueUnion: {  // hg_sdf fOpTongue
      Value<T> v = a;
      v.distance = min(a.distance, max(a.distance - T(k[at(TongueUnion, "height")]), abs(b.distance) - T(k[at(TongueUnion, "half_width")])));
      return v;
    }
    SDFC_PRIMITIVE_CASES SDFC_UNARY_CASES
      throw std::logic_error(fmt::format("reference: '{}' is not a binary operator", ir::op_name(n.op)));
  }
  ir::unhandled_op(n.op);
}

bool is_binary(ir::Op op) { return ir::operand_count(op) == 2; }

template <class T>
Value<T> eval(const ir::Module& m, ir::NodeId id, const Point<T>& p);

// A list is a left-deep chain of binary operators as long as the list (-O0
// keeps it so; 100 000 objects are allowed): walked down and folded back up
// in a loop, never with recursion as deep as the list.
template <class T>
Value<T> eval_chain(const ir::Module& m, ir::NodeId top, const Point<T>& p) {
  std::size_t length = 0;
  ir::NodeId bottom = top;
  for (; is_binary(m.node(bottom).op); ++length) bottom = m.node(bottom).operands[0];
  std::array<ir::NodeId, 64> short_spine;  // the usual chains stay off the heap
  std::vector<ir::NodeId> long_spine;
  ir::NodeId* spine = short_spine.data();
  if (length > short_spine.size()) {
    long_spine.resize(length);
    spine = long_spine.data();
  }
  ir::NodeId at = top;
  for (std::size_t i = 0; i < length; ++i, at = m.node(at).operands[0]) spine[i] = at;
  Value<T> acc = eval(m, bottom, p);
  for (std::size_t i = length; i-- > 0;) {
    const ir::Node& n = m.node(spine[i]);
    acc = combine(n, acc, eval(m, n.operands[1], p));
  }
  return acc;
}

// One evaluation, written once for double and Dual. Each call carries its own
// point, so a hash-consed subtree reached under two transforms is evaluated at
// both points; nothing is cached by node. The DAG is walked as a tree, which is
// fine for the shallow scenes the language produces.
template <class T>
Value<T> eval(const ir::Module& m, ir::NodeId id, const Point<T>& p) {
  const ir::Node& n = m.node(id);
  const auto& k = n.params;
  using enum ir::Op;
  if (ir::is_primitive(n.op)) return {primitive_distance(n, p), n.material, MaterialMix::of(m.materials[n.material])};
  if (is_binary(n.op)) return eval_chain(m, id, p);
  auto child = [&](const Point<T>& q) { return eval(m, n.operands[0], q); };
  switch (n.op) {
    case ir::Op::Round: {
      Value<T> v = child(p);
      v.distance = v.distance - T(k[at(Round, "r")]);
      return v;
    }
    case ir::Op::Onion: {
      Value<T> v = child(p);
      v.distance = abs(v.distance) - T(k[at(Onion, "t")]);
      return v;
    }
    case ir::Op::Displace: {
      Value<T> v = child(p);
      T f(k[at(Displace, "frequency")]);
      v.distance = v.distance + T(k[at(Displace, "amplitude")]) * (sin(f * p.x) * sin(f * p.y) * sin(f * p.z));
      return v;
    }
    case ir::Op::Elongate:  // the seed's q = p - clamp(p, -h, h)
      return child({p.x - clamp(p.x, T(-k[at(Elongate, "h", 0)]), T(k[at(Elongate, "h", 0)])), p.y - clamp(p.y, T(-k[at(Elongate, "h", 1)]), T(k[at(Elongate, "h", 1)])),
                    p.z - clamp(p.z, T(-k[at(Elongate, "h", 2)]), T(k[at(Elongate, "h", 2)]))});
    case ir::Op::Twist: {
      // The slice at coordinate c along `axis` is the child turned by rate·c
      // about that axis, as `rotate` turns it: the child is read at the point
      // turned back, R_axis(-rate·c) p.
      int axis = static_cast<int>(k[at(Twist, "axis")]);
      Point<T> q = p;
      const T back = -T(k[at(Twist, "rate")]) * axis_of(q, axis);
      if (axis == 0) rotate2(q.y, q.z, back);       // rotate about x: +y towards +z
      else if (axis == 1) rotate2(q.z, q.x, back);  // about y: +z towards +x
      else rotate2(q.x, q.y, back);                 // about z: +x towards +y
      return guarded(n, p, child(q));
    }
    case ir::Op::Bend: {  // the slice at x turned by rate·x about z, as twist about z: a bar curves up
      Point<T> q = p;
      rotate2(q.x, q.y, -T(k[at(Bend, "rate")]) * p.x);
      return guarded(n, p, child(q));
    }
    case ir::Op::Repeat:
      return child({repeat_axis(p.x, k[at(Repeat, "period", 0)], k[at(Repeat, "count", 0)]), repeat_axis(p.y, k[at(Repeat, "period", 1)], k[at(Repeat, "count", 1)]), repeat_axis(p.z, k[at(Repeat, "period", 2)], k[at(Repeat, "count", 2)])});
    case ir::Op::Mirror:
      return child({k[at(Mirror, "axes", 0)] != 0 ? abs(p.x) : p.x, k[at(Mirror, "axes", 1)] != 0 ? abs(p.y) : p.y, k[at(Mirror, "axes", 2)] != 0 ? abs(p.z) : p.z});
    case ir::Op::RepeatPolar: {
      int axis = static_cast<int>(k[at(RepeatPolar, "axis")]);
      Point<T> q = p;
      polar_fold(axis_of(q, plane_u(axis)), axis_of(q, plane_v(axis)), k[at(RepeatPolar, "count")]);
      return child(q);
    }
    case ir::Op::Transform: {
      const Mat3 l = ir::transform_linear(n);
      const ir::Vec3 o = ir::transform_offset(n);
      Point<T> q{l[0] * p.x + l[1] * p.y + l[2] * p.z + o.x, l[3] * p.x + l[4] * p.y + l[5] * p.z + o.y,
                 l[6] * p.x + l[7] * p.y + l[8] * p.z + o.z};
      Value<T> v = child(q);
      v.distance = v.distance * T(ir::transform_scale(n));
      return v;
    }
    SDFC_PRIMITIVE_CASES SDFC_BINARY_CASES break;
  }
  assert(false && "op without a reference evaluation");
  return {T(0), 0, {}};
}

}  // namespace

Sample evaluate(const ir::Module& module, ir::Vec3 p) {
  assert(module.root.valid());
  Point<Dual> x{Dual::variable(p.x, 0), Dual::variable(p.y, 1), Dual::variable(p.z, 2)};
  Value<Dual> v = eval(module, module.root, x);
  return {v.distance.value,
          {v.distance.grad[0], v.distance.grad[1], v.distance.grad[2]},
          v.material,
          {"", v.mix.diffuse, v.mix.specular, v.mix.shininess}};
}

double distance(const ir::Module& module, ir::Vec3 p) {
  assert(module.root.valid());
  return eval(module, module.root, Point<double>{p.x, p.y, p.z}).distance;
}

double distance_of(const ir::Module& module, ir::NodeId node, ir::Vec3 p) {
  assert(node.valid());
  return eval(module, node, Point<double>{p.x, p.y, p.z}).distance;
}

}  // namespace sdfc::reference
