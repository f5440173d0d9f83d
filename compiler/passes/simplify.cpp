#include "passes/simplify.h"

#include "ir/node_fields.h"
#include "analysis/bounds.h"
#include "ir/affine.h"
#include "passes/rewrite.h"

namespace sdfc::passes {

namespace {

// s when the transform is q = p / s (no rotation, no translation), else 0.
double pure_uniform_scale(const ir::Node& t) {
  const Mat3 l = ir::transform_linear(t);
  const double inv = l[0], s = ir::transform_scale(t);
  const Mat3 uniform{inv, 0, 0, 0, inv, 0, 0, 0, inv};
  return l == uniform && ir::transform_offset(t) == ir::Vec3{} && inv > 0 && s * inv == 1 ? s : 0;
}

}  // namespace

ir::Module fold_constants(const ir::Module& module) {
  return rewrite(module, [](ir::Module& out, const ir::Node& node, Span origin) {
    ir::Node n = node;
    if (n.has_parameters()) return out.add(n, origin);  // live values are not constants
    switch (n.op) {
      case ir::Op::Union:
      case ir::Op::Intersect:
        if (n.operands[0] == n.operands[1]) return n.operands[0];
        break;
      case ir::Op::Round: {
        const ir::Node& inner = out.node(n.operands[0]);
        if (inner.op == ir::Op::Round && !inner.has_parameters()) {
          constexpr int r = ir::at(ir::Op::Round, "r");
          n.params[r] += inner.params[r];
          n.operands[0] = inner.operands[0];
        }
        break;
      }
      case ir::Op::Transform: {
        const ir::Node& inner = out.node(n.operands[0]);
        double s = pure_uniform_scale(n);
        if (s > 0 && !inner.has_parameters() && (inner.op == ir::Op::Sphere || inner.op == ir::Op::Box || inner.op == ir::Op::Torus)) {
          ir::Node scaled = inner;
          for (double& p : scaled.params) p *= s;  // every size parameter scales linearly
          return out.add(scaled, origin);
        }
        break;
      }
      SDFC_PRIMITIVE_CASES case ir::Op::Subtract: case ir::Op::SmoothUnion: case ir::Op::SmoothIntersect:
      case ir::Op::SmoothSubtract: case ir::Op::ChamferUnion: case ir::Op::StairsUnion:
      case ir::Op::ColumnsUnion: case ir::Op::GrooveSubtract: case ir::Op::TongueUnion: case ir::Op::Onion:
      case ir::Op::Elongate: case ir::Op::Displace: case ir::Op::Twist: case ir::Op::Bend: case ir::Op::Repeat:
      case ir::Op::Mirror: case ir::Op::RepeatPolar: break;
    }
    return out.add(n, origin);
  });
}

ir::Module eliminate_dead_subtrees(const ir::Module& module) {
  // Bounds of the nodes built so far, extended as the rebuild adds them.
  std::vector<analysis::BoundingSphere> out_spheres;
  return rewrite(module, [&](ir::Module& out, const ir::Node& node, Span origin) {
    ir::NodeId result;
    if (node.op == ir::Op::Subtract) {
      while (out_spheres.size() < out.nodes().size()) out_spheres.push_back(analysis::node_bounding_sphere(out, out.nodes()[out_spheres.size()], out_spheres));
      const auto& a = out_spheres[node.operands[0].index];
      const auto& b = out_spheres[node.operands[1].index];
      if (a.bounded() && b.bounded()) {
        ir::Vec3 d{a.center.x - b.center.x, a.center.y - b.center.y, a.center.z - b.center.z};
        if (length(d) > a.radius + b.radius) result = node.operands[0];
      }
    }
    if (!result.valid()) result = out.add(node, origin);
    return result;
  });
}

}  // namespace sdfc::passes
