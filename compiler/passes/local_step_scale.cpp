#include "passes/local_step_scale.h"

#include <cmath>
#include <vector>

#include "ir/node_fields.h"
#include "analysis/bounds.h"
#include "analysis/lipschitz.h"
#include "passes/rewrite.h"

namespace sdfc::passes {

namespace {

bool is_hard_csg(ir::Op op) { return op == ir::Op::Union || op == ir::Op::Intersect || op == ir::Op::Subtract; }

// Operators whose surface depends only on where their operands' fields are
// zero (and on which side): a distance divided below them leaves the surface
// where it was. Round, onion, displacement and the blends read other levels
// of the field, so nothing below them may be divided.
bool keeps_zero_set(ir::Op op) {
  switch (op) {
    case ir::Op::Union: case ir::Op::Intersect: case ir::Op::Subtract:
    case ir::Op::Elongate: case ir::Op::Repeat: case ir::Op::Mirror: case ir::Op::RepeatPolar:
    case ir::Op::Transform:
    case ir::Op::Twist: case ir::Op::Bend:
      return true;
    SDFC_PRIMITIVE_CASES case ir::Op::SmoothUnion: case ir::Op::SmoothIntersect: case ir::Op::SmoothSubtract:
    case ir::Op::ChamferUnion: case ir::Op::StairsUnion: case ir::Op::ColumnsUnion:
    case ir::Op::GrooveSubtract: case ir::Op::TongueUnion: case ir::Op::Round: case ir::Op::Onion:
    case ir::Op::Displace: return false;
  }
  ir::unhandled_op(op);
}

// Worth dividing by: finite and more than rounding above 1.
bool needs_reduction(double bound) { return std::isfinite(bound) && bound > 1 + 1e-9; }

ir::Node distance_scale(ir::NodeId operand, double factor) {
  ir::Node t;
  t.op = ir::Op::Transform;
  ir::set_transform(t, identity3(), {}, factor);
  t.operands[0] = operand;
  return t;
}

}  // namespace

ir::Module reduce_steps_locally(const ir::Module& module) {
  if (module.settings.set_by_user(ir::Knob::step_scale) || !module.root.valid()) return module;
  // The bound each node has once the hard operators below it are reduced:
  // those are 1, everything else follows the analysis' rule from its
  // (reduced) operands. Parameters at their extremes, as the analysis does.
  const ir::Module bound = module.parameters.empty() ? module : ir::bind_at_extremes(module);
  const std::vector<double> radii = analysis::bounding_radii(bound);
  // A hard operator may divide its operands only if every path from it to
  // the root keeps zero sets (nodes are shared: all their users must agree).
  // Users follow their operands in the arena, so one backward sweep decides.
  const std::vector<bool> reachable = ir::reachable_nodes(module);
  std::vector<bool> divisible(module.nodes().size(), true);
  for (std::size_t i = module.nodes().size(); i-- > 0;) {
    if (!reachable[i]) continue;
    const ir::Node& n = module.nodes()[i];
    const bool below_divisible = divisible[i] && keeps_zero_set(n.op);
    for (int k = 0; k < ir::operand_count(n.op); ++k)
      divisible[n.operands[k].index] = divisible[n.operands[k].index] && below_divisible;
  }
  std::vector<double> reduced(module.nodes().size(), 1);
  for (std::size_t i = 0; i < module.nodes().size(); ++i) {
    const ir::Node& n = bound.nodes()[i];
    double a = ir::is_primitive(n.op) ? 1 : reduced[n.operands[0].index];
    double b = ir::operand_count(n.op) == 2 ? reduced[n.operands[1].index] : 0;
    if (is_hard_csg(n.op) && divisible[i]) {
      // An unboundable operand stays as it is (the global step handles it).
      reduced[i] = std::isfinite(a) && std::isfinite(b) ? 1 : INFINITY;
      continue;
    }
    reduced[i] = analysis::node_lipschitz(n, a, b, ir::is_primitive(n.op) ? 0 : radii[n.operands[0].index]).bound;
  }

  // The rewrite sees operands already rebuilt; `reduced` is indexed by the
  // input's ids, so each rebuilt node is matched with its original.
  std::size_t next_input = 0;
  std::vector<std::uint32_t> reachable_order;
  for (std::uint32_t i = 0; i < module.nodes().size(); ++i)
    if (reachable[i]) reachable_order.push_back(i);
  ir::Module out = rewrite(module, [&](ir::Module& into, const ir::Node& node, Span origin) {
    // rewrite() visits the reachable nodes in input order, once each.
    const std::uint32_t input = reachable_order[next_input++];
    ir::Node n = node;
    if (is_hard_csg(n.op) && divisible[input]) {
      const ir::Node& original = module.nodes()[input];
      for (int k = 0; k < 2; ++k) {
        double l = reduced[original.operands[k].index];
        if (needs_reduction(l)) n.operands[k] = into.add(distance_scale(n.operands[k], 1 / l), into.origin(n.operands[k]));
      }
    }
    return into.add(n, origin);
  });
  return out;
}

}  // namespace sdfc::passes
