#include "passes/camera_relative.h"

#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <vector>
#include <tuple>

#include <fmt/format.h>

#include "ir/node_fields.h"
#include "ir/affine.h"
#include "passes/rewrite.h"

namespace sdfc::passes {

namespace {

bool is_zero(const ir::Vec3& v) { return v.x == 0 && v.y == 0 && v.z == 0; }
double component(const ir::Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }
void set_component(ir::Vec3& v, int axis, double value) { (axis == 0 ? v.x : axis == 1 ? v.y : v.z) = value; }
double max_abs(const ir::Vec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

bool is_distance_op(ir::Op op) {
  switch (op) {
    case ir::Op::Union: case ir::Op::Intersect: case ir::Op::Subtract:
    case ir::Op::SmoothUnion: case ir::Op::SmoothIntersect: case ir::Op::SmoothSubtract:
    case ir::Op::ChamferUnion: case ir::Op::StairsUnion:
    case ir::Op::ColumnsUnion: case ir::Op::GrooveSubtract: case ir::Op::TongueUnion:
    case ir::Op::Round: case ir::Op::Onion:
      return true;
    SDFC_PRIMITIVE_CASES case ir::Op::Elongate: case ir::Op::Displace: case ir::Op::Twist: case ir::Op::Bend:
    case ir::Op::Repeat: case ir::Op::Mirror: case ir::Op::RepeatPolar: case ir::Op::Transform: return false;
  }
  ir::unhandled_op(op);
}

// Along this axis, what shift c_axis of the point the operator takes modulo
// its period (an infinite repetition), or passes unchanged to its operand.
enum class AxisShift { Above, AboveModulo, Through };
AxisShift axis_shift(const ir::Node& n, int axis) {
  const auto& k = n.params;
  switch (n.op) {
    case ir::Op::Repeat:
      if (k[ir::kRepeatPeriod + axis] == 0) return AxisShift::Through;
      return k[ir::kRepeatCount + axis] == 0 && n.live[ir::kRepeatPeriod + axis] == ir::kNotLive ? AxisShift::AboveModulo : AxisShift::Above;
    case ir::Op::Mirror: return k[ir::kMirrorAxes + axis] == 0 ? AxisShift::Through : AxisShift::Above;
    // A turn about the axis: a shift along it commutes, one across it does not.
    case ir::Op::RepeatPolar: return axis == static_cast<int>(k[ir::kPolarAxis]) ? AxisShift::Through : AxisShift::Above;
    case ir::Op::Elongate:
      return k[ir::kElongateH + axis] == 0 && n.live[ir::kElongateH + axis] == ir::kNotLive ? AxisShift::Through : AxisShift::Above;
    SDFC_PRIMITIVE_CASES SDFC_BINARY_CASES case ir::Op::Round: case ir::Op::Onion: case ir::Op::Displace:
    case ir::Op::Twist: case ir::Op::Bend: case ir::Op::Transform: return AxisShift::Above;  // twist, bend, displacement: every coordinate matters
  }
  ir::unhandled_op(n.op);
}

// The shift a (constant) transform's operand sees: q = L (p + c) + o = L p + (L c + o).
ir::Vec3 shift_through_transform(const ir::Node& n, const ir::Vec3& c) {
  Mat3 l;
  l = ir::transform_linear(n);
  ir::Vec3 lc = mat_vec(l, c);
  return plus(lc, ir::transform_offset(n));
}

// Iterative (an explicit stack): a scene of tens of thousands of objects is
// a union chain that deep before union-bvh balances it.
class Shifter {
 public:
  Shifter(const ir::Module& in, ir::Module& out, PassContext& context)
      : in_(in), out_(out), context_(context), copied_(in.nodes().size()), reduces_(in.nodes().size(), false) {
    // Operands precede users: one forward sweep copies every reachable node
    // (what ends unused is dropped by the caller's rewrite) and decides
    // which subtrees hold an infinite repetition that can reduce a shift.
    const std::vector<bool> reachable = ir::reachable_nodes(in);
    for (std::size_t i = 0; i < in.nodes().size(); ++i) {
      if (!reachable[i]) continue;
      ir::Node n = in.nodes()[i];
      bool reduces = false;
      if (n.op == ir::Op::Repeat)
        for (int axis = 0; axis < 3; ++axis) reduces |= axis_shift(n, axis) == AxisShift::AboveModulo;
      else if (n.op == ir::Op::Transform)
        reduces = !n.has_parameters() && reduces_[n.operands[0].index];
      else if (is_distance_op(n.op))
        for (int k = 0; k < ir::operand_count(n.op); ++k) reduces = reduces || reduces_[n.operands[k].index];
      reduces_[i] = reduces;
      for (int k = 0; k < ir::operand_count(n.op); ++k) n.operands[k] = copied_[n.operands[k].index];
      copied_[i] = out.add(n, in.origin(ir::NodeId{static_cast<std::uint32_t>(i)}));
    }
  }

  // A node that evaluates `root` at p + c.
  ir::NodeId shift(ir::NodeId root, ir::Vec3 c) {
    if (auto done = immediate(root, c)) return *done;
    struct Frame {
      ir::NodeId id;
      ir::Vec3 c;
      bool expanded;
    };
    std::vector<Frame> stack{{root, c, false}};
    while (!stack.empty()) {
      Frame& top = stack.back();
      if (shifted_.count(key(top.id, top.c))) {
        stack.pop_back();
      } else if (!top.expanded) {
        top.expanded = true;
        const Frame parent = top;  // push_back may move `top`
        for (const auto& [child, s] : requests(parent.id, parent.c))
          if (!immediate(child, s) && !shifted_.count(key(child, s))) stack.push_back({child, s, false});
      } else {
        const Frame done = top;
        stack.pop_back();
        shifted_.emplace(key(done.id, done.c), compute(done.id, done.c));
      }
    }
    return shifted_.at(key(root, c));
  }

 private:
  using Key = std::tuple<std::uint32_t, double, double, double>;
  static Key key(ir::NodeId id, const ir::Vec3& c) { return {id.index, c.x, c.y, c.z}; }

  // Shifts that need no traversal: none at all, or one that overflowed
  // (L c beyond double range), which stays above as it is for the
  // representability check to report at the object (and keeps NaN out of
  // the memo's ordered keys).
  std::optional<ir::NodeId> immediate(ir::NodeId id, const ir::Vec3& c) {
    if (is_zero(c)) return copied_[id.index];
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) return translate(copied_[id.index], c, in_.origin(id));
    return std::nullopt;
  }

  ir::NodeId result(ir::NodeId id, const ir::Vec3& c) {
    if (auto done = immediate(id, c)) return *done;
    return shifted_.at(key(id, c));
  }

  // Where the shift goes below `id`: its operands and their shifts.
  std::vector<std::pair<ir::NodeId, ir::Vec3>> requests(ir::NodeId id, const ir::Vec3& c) const {
    const ir::Node& n = in_.node(id);
    std::vector<std::pair<ir::NodeId, ir::Vec3>> out;
    if (ir::is_primitive(n.op)) return out;
    if (is_distance_op(n.op)) {
      for (int k = 0; k < ir::operand_count(n.op); ++k) out.emplace_back(n.operands[k], c);
    } else if (n.op == ir::Op::Transform) {
      if (!n.has_parameters() && reduces_[n.operands[0].index]) out.emplace_back(n.operands[0], shift_through_transform(n, c));
    } else {
      out.emplace_back(n.operands[0], split(n, c).first);
    }
    return out;
  }

  // A point operator's shift: (below it, above it).
  static std::pair<ir::Vec3, ir::Vec3> split(const ir::Node& n, const ir::Vec3& c) {
    ir::Vec3 below, above;
    for (int axis = 0; axis < 3; ++axis) {
      double ca = component(c, axis);
      switch (axis_shift(n, axis)) {
        case AxisShift::Through: set_component(below, axis, ca); break;
        case AxisShift::AboveModulo: set_component(above, axis, std::fmod(ca, n.params[ir::kRepeatPeriod + axis])); break;
        case AxisShift::Above: set_component(above, axis, ca); break;
      }
    }
    return {below, above};
  }

  // `id` at p + c, its operands' shifted forms already built.
  ir::NodeId compute(ir::NodeId id, const ir::Vec3& c) {
    const ir::Node& n = in_.node(id);
    const Span origin = in_.origin(id);
    if (ir::is_primitive(n.op)) return translate(copied_[id.index], along_what_matters(n, c), origin);
    ir::Node rebuilt = n;
    if (is_distance_op(n.op)) {
      // Operators of distances only: the shift moves to every operand.
      for (int k = 0; k < ir::operand_count(n.op); ++k) rebuilt.operands[k] = result(n.operands[k], c);
      return out_.add(rebuilt, origin);
    }
    if (n.op == ir::Op::Transform) {
      // A live position is a push constant, which cannot take the shift.
      if (n.has_parameters()) {
        warn_if_coarse(n, c, origin);
        return translate(copied_[id.index], c, origin);
      }
      // In double, the offset takes the shift. Where an infinite repetition
      // below can reduce it, the shift moves on down to it instead and this
      // transform keeps only its linear part.
      const ir::Vec3 inner = shift_through_transform(n, c);
      if (!reduces_[n.operands[0].index]) {
        ir::set_vec3_at(rebuilt, ir::kTransformOffset, inner);
        rebuilt.operands[0] = copied_[n.operands[0].index];
        return out_.add(rebuilt, origin);
      }
      ir::set_vec3_at(rebuilt, ir::kTransformOffset, {});
      rebuilt.operands[0] = result(n.operands[0], inner);
      if (ir::transform_linear(n) == identity3() && ir::transform_scale(n) == 1) return rebuilt.operands[0];
      return out_.add(rebuilt, origin);
    }
    // Operators that look at the point: along the axes they pass through
    // unchanged the shift moves below them; along the others it stays above,
    // reduced modulo the period for an infinite repetition.
    const auto [below, above] = split(n, c);
    rebuilt.operands[0] = result(n.operands[0], below);
    ir::NodeId inner = out_.add(rebuilt, origin);
    warn_if_coarse(n, above, origin);
    return translate(inner, above, origin);
  }

  // A shape that is the same all along some direction ignores the shift along
  // it: a plane sees only c · n, an infinite cylinder nothing along y. Less
  // shift, smaller coordinates in the shader.
  static ir::Vec3 along_what_matters(const ir::Node& n, ir::Vec3 c) {
    if (n.op == ir::Op::Plane && !n.has_parameters()) {
      const ir::Vec3 normal = ir::vec3_at(n, ir::at(ir::Op::Plane, "normal"));
      double along = c.x * normal.x + c.y * normal.y + c.z * normal.z;
      return {normal.x * along, normal.y * along, normal.z * along};
    }
    if (n.op == ir::Op::InfiniteCylinder) c.y = 0;
    return c;
  }

  // Where the shift must stay above an operator that looks at the point, the
  // operator sees coordinates about |c| large.
  void warn_if_coarse(const ir::Node& n, const ir::Vec3& c, Span origin) {
    // Coarser than epsilon: the hit tolerance's float floor there exceeds it.
    double spacing = max_abs(c) * ir::kFloatSpacing;
    if (ir::kHitSpacings * spacing <= in_.settings.epsilon) return;
    context_.diagnostics.warning(DiagnosticCode::FloatPrecisionLoss, 
        origin, fmt::format("this {} is evaluated about {:.3g} units from its own origin, where 32-bit floats are {:.3g} apart, "
                            "coarser than epsilon {:.3g}: its surface and shading will be noisy; move its contents to its "
                            "origin and place the {} with 'position'",
                            ir::op_name(n.op), max_abs(c), spacing, in_.settings.epsilon, ir::op_name(n.op)));
  }

  ir::NodeId translate(ir::NodeId inner, const ir::Vec3& c, Span origin) {
    if (is_zero(c)) return inner;
    ir::Node t;
    t.op = ir::Op::Transform;
    ir::set_transform(t, identity3(), c, 1);
    t.operands[0] = inner;
    return out_.add(t, origin);
  }

  const ir::Module& in_;
  ir::Module& out_;
  PassContext& context_;
  std::vector<ir::NodeId> copied_;  // each input node as it is, in `out_`
  std::vector<bool> reduces_;       // an infinite repetition below can reduce a shift
  std::map<Key, ir::NodeId> shifted_;
};

}  // namespace

ir::Module make_camera_relative(const ir::Module& module, PassContext& context) {
  const ir::Vec3 c = module.camera.position;
  if (is_zero(c) || !module.root.valid()) return module;
  // The shift is exact only as far as the scene file's own numbers are.
  if (double spacing = max_abs(c) * 0x1p-52; spacing > module.settings.epsilon)
    context.diagnostics.warning(DiagnosticCode::FloatPrecisionLoss, 
        {}, fmt::format("the camera is {:.3g} from the origin, where even the scene file's double-precision numbers are {:.3g} "
                        "apart, coarser than epsilon {:.3g}: positions there cannot be placed that finely; move the scene "
                        "towards the origin",
                        max_abs(c), spacing, module.settings.epsilon));
  ir::Module out = ir::copy_without_nodes(module);
  out.root = Shifter(module, out, context).shift(module.root, c);
  out.camera.position = {};
  out.camera.target = minus(module.camera.target, c);
  for (ir::Light& light : out.lights) {
    if (light.kind != ir::LightKind::Point) continue;
    light.position = minus(light.position, c);
    const double shift[3] = {c.x, c.y, c.z};
    for (int i = 0; i < 3; ++i)  // a live position: the expression minus the shift
      if (ir::ExprId& live = light.live[ir::kLightVector + i]; live != ir::kNotLive) {
        const ir::LiveValue args[2] = {{0, live}, {shift[i]}};
        live = ir::fold(out.exprs, ir::ExprOp::Sub, args).expr;
      }
  }
  out.world_origin = {module.world_origin.x + c.x, module.world_origin.y + c.y, module.world_origin.z + c.z};
  // Drop what the shift made unreachable; topological order and hash-consing.
  return rewrite(out, [](ir::Module& into, const ir::Node& node, Span origin) { return into.add(node, origin); });
}

}  // namespace sdfc::passes
