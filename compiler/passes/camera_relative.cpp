#include "passes/camera_relative.h"

#include <array>
#include <cmath>
#include <map>
#include <tuple>

#include <fmt/format.h>

#include "ir/affine.h"
#include "passes/rewrite.h"

namespace sdfc::passes {

namespace {


bool is_zero(const ir::Vec3& v) { return v.x == 0 && v.y == 0 && v.z == 0; }
double component(const ir::Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }
void set_component(ir::Vec3& v, int axis, double value) { (axis == 0 ? v.x : axis == 1 ? v.y : v.z) = value; }
double max_abs(const ir::Vec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

class Shifter {
 public:
  Shifter(const ir::Module& in, ir::Module& out, PassContext& context) : in_(in), out_(out), context_(context) {}

  // A node that evaluates `id` at p + c.
  ir::NodeId shift(ir::NodeId id, ir::Vec3 c) {
    if (is_zero(c)) return copy(id);
    // An overflowed shift (L c beyond double range) stays above as it is:
    // the representability check then reports it at the object. (And no NaN
    // enters the memo's ordered keys.)
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) return translate(copy(id), c, in_.origin(id));
    auto key = std::make_tuple(id.index, c.x, c.y, c.z);
    if (auto it = shifted_.find(key); it != shifted_.end()) return it->second;
    ir::NodeId result = compute(id, c);
    shifted_.emplace(key, result);
    return result;
  }

 private:
  ir::NodeId compute(ir::NodeId id, const ir::Vec3& c) {
    const ir::Node& n = in_.node(id);
    const Span origin = in_.origin(id);
    if (ir::is_primitive(n.op)) return translate(copy(id), along_what_matters(n, c), origin);
    ir::Node rebuilt = n;
    const auto& k = n.params;
    switch (n.op) {
      // Operators of distances only: the shift moves to every operand.
      case ir::Op::Union: case ir::Op::Intersect: case ir::Op::Subtract:
      case ir::Op::SmoothUnion: case ir::Op::SmoothIntersect: case ir::Op::SmoothSubtract:
      case ir::Op::ChamferUnion: case ir::Op::StairsUnion:
      case ir::Op::Round: case ir::Op::Onion:
        for (int i = 0; i < ir::operand_count(n.op); ++i) rebuilt.operands[i] = shift(n.operands[i], c);
        return out_.add(rebuilt, origin);
      case ir::Op::Transform: {
        // A live position is a push constant, which cannot take the shift.
        if (n.has_parameters()) {
          warn_if_coarse(n, c, origin);
          return translate(copy(id), c, origin);
        }
        // q = L (p + c) + o = L p + (L c + o), in double: the offset takes
        // the shift. Where an infinite repetition below can reduce it, the
        // shift moves on down to it instead and this transform keeps only L.
        Mat3 l;
        for (int i = 0; i < 9; ++i) l[i] = k[i];
        ir::Vec3 lc = mat_vec(l, c);
        ir::Vec3 inner{lc.x + k[9], lc.y + k[10], lc.z + k[11]};
        if (!reduces_shift(n.operands[0])) {
          rebuilt.params[9] = inner.x, rebuilt.params[10] = inner.y, rebuilt.params[11] = inner.z;
          rebuilt.operands[0] = copy(n.operands[0]);
          return out_.add(rebuilt, origin);
        }
        rebuilt.params[9] = rebuilt.params[10] = rebuilt.params[11] = 0;
        rebuilt.operands[0] = shift(n.operands[0], inner);
        if (l == identity3() && k[12] == 1) return rebuilt.operands[0];
        return out_.add(rebuilt, origin);
      }
      default: break;
    }
    // Operators that look at the point: along the axes they pass through
    // unchanged the shift moves below them; along the others it stays above,
    // reduced modulo the period for an infinite repetition.
    ir::Vec3 below, above;
    for (int axis = 0; axis < 3; ++axis) {
      double ca = component(c, axis);
      bool passes_through = false;
      switch (n.op) {
        case ir::Op::Repeat:
          passes_through = k[axis] == 0;
          if (!passes_through && k[3 + axis] == 0 && n.parameter[axis] == ir::kNoParameter) ca = std::fmod(ca, k[axis]);
          break;
        case ir::Op::Mirror: passes_through = k[axis] == 0; break;
        case ir::Op::Elongate: passes_through = k[axis] == 0 && n.parameter[axis] == ir::kNoParameter; break;
        default: break;  // twist, bend, displacement: every coordinate matters
      }
      set_component(passes_through ? below : above, axis, passes_through ? component(c, axis) : ca);
    }
    rebuilt.operands[0] = shift(n.operands[0], below);
    ir::NodeId inner = out_.add(rebuilt, origin);
    warn_if_coarse(n, above, origin);
    return translate(inner, above, origin);
  }

  // Whether an infinite repetition below (through transforms and operators
  // of distances) would take a shift modulo its period.
  bool reduces_shift(ir::NodeId id) {
    if (auto it = reduces_.find(id.index); it != reduces_.end()) return it->second;
    const ir::Node& n = in_.node(id);
    bool reduces = false;
    switch (n.op) {
      case ir::Op::Repeat:
        for (int axis = 0; axis < 3; ++axis) reduces |= n.params[axis] != 0 && n.params[3 + axis] == 0;
        break;
      case ir::Op::Transform:
        reduces = !n.has_parameters() && reduces_shift(n.operands[0]);
        break;
      case ir::Op::Union: case ir::Op::Intersect: case ir::Op::Subtract:
      case ir::Op::SmoothUnion: case ir::Op::SmoothIntersect: case ir::Op::SmoothSubtract:
      case ir::Op::ChamferUnion: case ir::Op::StairsUnion:
      case ir::Op::Round: case ir::Op::Onion:
        for (int i = 0; i < ir::operand_count(n.op); ++i) reduces |= reduces_shift(n.operands[i]);
        break;
      default: break;
    }
    reduces_.emplace(id.index, reduces);
    return reduces;
  }

  // A shape that is the same all along some direction ignores the shift along
  // it: a plane sees only c · n, an infinite cylinder nothing along y. Less
  // shift, smaller coordinates in the shader.
  static ir::Vec3 along_what_matters(const ir::Node& n, ir::Vec3 c) {
    if (n.op == ir::Op::Plane && !n.has_parameters()) {
      ir::Vec3 normal{n.params[0], n.params[1], n.params[2]};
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
    context_.diagnostics.warning(
        origin, fmt::format("this {} is evaluated about {:.3g} units from its own origin, where 32-bit floats are {:.3g} apart, "
                            "coarser than epsilon {:.3g}: its surface and shading will be noisy; move its contents to its "
                            "origin and place the {} with 'position'",
                            ir::op_name(n.op), max_abs(c), spacing, in_.settings.epsilon, ir::op_name(n.op)));
  }

  ir::NodeId translate(ir::NodeId inner, const ir::Vec3& c, Span origin) {
    if (is_zero(c)) return inner;
    ir::Node t;
    t.op = ir::Op::Transform;
    t.params[0] = t.params[4] = t.params[8] = 1;
    t.params[9] = c.x, t.params[10] = c.y, t.params[11] = c.z;
    t.params[12] = 1;
    t.operands[0] = inner;
    return out_.add(t, origin);
  }

  // The subtree as it is.
  ir::NodeId copy(ir::NodeId id) {
    if (auto it = copied_.find(id.index); it != copied_.end()) return it->second;
    ir::Node n = in_.node(id);
    for (int i = 0; i < ir::operand_count(n.op); ++i) n.operands[i] = copy(n.operands[i]);
    ir::NodeId result = out_.add(n, in_.origin(id));
    copied_.emplace(id.index, result);
    return result;
  }

  const ir::Module& in_;
  ir::Module& out_;
  PassContext& context_;
  std::map<std::tuple<std::uint32_t, double, double, double>, ir::NodeId> shifted_;
  std::map<std::uint32_t, ir::NodeId> copied_;
  std::map<std::uint32_t, bool> reduces_;
};

ir::Vec3 minus(const ir::Vec3& a, const ir::Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

}  // namespace

ir::Module make_camera_relative(const ir::Module& module, PassContext& context) {
  const ir::Vec3 c = module.camera.position;
  if (is_zero(c) || !module.root.valid()) return module;
  // The shift is exact only as far as the scene file's own numbers are.
  if (double spacing = max_abs(c) * 0x1p-52; spacing > module.settings.epsilon)
    context.diagnostics.warning(
        {}, fmt::format("the camera is {:.3g} from the origin, where even the scene file's double-precision numbers are {:.3g} "
                        "apart, coarser than epsilon {:.3g}: positions there cannot be placed that finely; move the scene "
                        "towards the origin",
                        max_abs(c), spacing, module.settings.epsilon));
  ir::Module out = ir::copy_without_nodes(module);
  out.root = Shifter(module, out, context).shift(module.root, c);
  out.camera.position = {};
  out.camera.target = minus(module.camera.target, c);
  for (ir::Light& light : out.lights)
    if (light.kind == ir::LightKind::Point) light.position = minus(light.position, c);
  out.world_origin = {module.world_origin.x + c.x, module.world_origin.y + c.y, module.world_origin.z + c.z};
  // Drop what the shift made unreachable; topological order and hash-consing.
  return rewrite(out, [](ir::Module& into, const ir::Node& node, Span origin) { return into.add(node, origin); });
}

}  // namespace sdfc::passes
