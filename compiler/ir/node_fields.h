// Named access to a node's fields: Node::params stays one flat array (what
// hash-consing compares), and the offsets come from the op table at compile
// time (ir/op_info.h, field_offset), so a layout change is one table row.
#pragma once
#include "ir/affine.h"
#include "ir/op_info.h"

namespace sdfc::ir {

inline Vec3 vec3_at(const Node& n, int offset) { return {n.params[offset], n.params[offset + 1], n.params[offset + 2]}; }

// The index in Node::params of `op`'s field `name` (and `component` within a
// vector field), by the op table's names (op_info.h): formulas read their
// op's fields through this, so reordering a field table moves every reader,
// and a wrong name or component does not compile.
consteval int at(Op op, std::string_view name, int component = 0) {
  int offset = 0;
  for (const ParamField& f : op_info(op).params) {
    if (f.name == name) {
      if (component < 0 || component >= f.width) throw "no such component";  // not a constant expression
      return offset + component;
    }
    offset += f.width;
  }
  throw "no such field";
}
inline void set_vec3_at(Node& n, int at, const Vec3& v) {
  n.params[at] = v.x, n.params[at + 1] = v.y, n.params[at + 2] = v.z;
}

// Transform: operands[0] at L p + o, its distance times s.
inline constexpr int kTransformLinear = field_offset(Op::Transform, "linear");
inline constexpr int kTransformOffset = field_offset(Op::Transform, "offset");
inline constexpr int kTransformScale = field_offset(Op::Transform, "distance_scale");
inline Mat3 transform_linear(const Node& n) {
  Mat3 l;
  for (int i = 0; i < 9; ++i) l[i] = n.params[kTransformLinear + i];
  return l;
}
inline Vec3 transform_offset(const Node& n) { return vec3_at(n, kTransformOffset); }
inline double transform_scale(const Node& n) { return n.params[kTransformScale]; }
inline void set_transform(Node& n, const Mat3& linear, const Vec3& offset, double scale) {
  for (int i = 0; i < 9; ++i) n.params[kTransformLinear + i] = linear[i];
  set_vec3_at(n, kTransformOffset, offset);
  n.params[kTransformScale] = scale;
}

// Twist and bend: how fast they turn, and their guard.
inline constexpr int kTwistRate = field_offset(Op::Twist, "rate");
inline constexpr int kTwistAxis = field_offset(Op::Twist, "axis");
inline constexpr int kBendRate = field_offset(Op::Bend, "rate");
inline constexpr int guard_offset(Op op) {
  return op == Op::Twist ? field_offset(Op::Twist, "guard_radius") : field_offset(Op::Bend, "guard_radius");
}
inline int twist_axis(const Node& n) { return static_cast<int>(n.params[kTwistAxis]); }

// Beyond `radius` from the origin a twist or bend answers with the distance
// to the child's bounding sphere, |p| - sphere_radius, which reaches
// `radius - sphere_radius` there (analysis::distortion_guard_radius: the
// guard is twice the child's reach). radius 0: no guard.
struct DistortionGuard {
  double radius = 0;
  double sphere_radius = 0;
  bool active() const { return radius > 0; }
  // The stand-in's value where it takes over: answer with it when above this.
  double threshold() const { return radius - sphere_radius; }
};
inline constexpr double kGuardPerReach = 2;  // guard radius / the child's reach
inline DistortionGuard guard(const Node& n) {
  const double r = n.params[guard_offset(n.op)];
  return {r, r / kGuardPerReach};
}
inline void set_guard(Node& n, double radius) { n.params[guard_offset(n.op)] = radius; }

// A blend's k, a chamfer's or a stairs' r: the first field of every binary op that has one.
inline constexpr int kBlendK = field_offset(Op::SmoothUnion, "k");
static_assert(kBlendK == field_offset(Op::StairsUnion, "r") && kBlendK == field_offset(Op::ChamferUnion, "r") &&
              kBlendK == field_offset(Op::ColumnsUnion, "r"));
inline constexpr int kStepsCount = field_offset(Op::StairsUnion, "steps");
static_assert(kStepsCount == field_offset(Op::ColumnsUnion, "columns"));

// Primitives the passes and back ends read by name.
inline Vec3 box_half_size(const Node& n) { return vec3_at(n, field_offset(Op::Box, "half_size")); }
inline double sphere_radius(const Node& n) { return n.params[field_offset(Op::Sphere, "radius")]; }

// Repeat, mirror, polar repetition, elongation.
inline constexpr int kRepeatPeriod = field_offset(Op::Repeat, "period");
inline constexpr int kRepeatCount = field_offset(Op::Repeat, "count");
inline constexpr int kMirrorAxes = field_offset(Op::Mirror, "axes");
inline constexpr int kPolarCount = field_offset(Op::RepeatPolar, "count");
inline constexpr int kPolarAxis = field_offset(Op::RepeatPolar, "axis");
inline constexpr int kElongateH = field_offset(Op::Elongate, "h");

}  // namespace sdfc::ir
