#include "passes/fuse_transforms.h"

#include "ir/affine.h"
#include "ir/node_fields.h"
#include "passes/rewrite.h"

namespace sdfc::passes {

namespace {

bool is_identity(const ir::Node& t) {
  return ir::transform_linear(t) == identity3() && ir::transform_offset(t) == ir::Vec3{} && ir::transform_scale(t) == 1;
}

}  // namespace

ir::Module fuse_transforms(const ir::Module& module) {
  return rewrite(module, [](ir::Module& out, const ir::Node& node, Span origin) {
    if (node.op != ir::Op::Transform) return out.add(node, origin);
    ir::Node fused = node;
    const ir::Node& inner = out.node(node.operands[0]);
    // A live (parameter-driven) offset stays its own transform.
    if (inner.op == ir::Op::Transform && !node.has_parameters() && !inner.has_parameters()) {
      // outer maps p → q = La p + oa; inner maps q → Lb q + ob.
      const Mat3 la = ir::transform_linear(node), lb = ir::transform_linear(inner);
      ir::set_transform(fused, multiply(lb, la), plus(mat_vec(lb, ir::transform_offset(node)), ir::transform_offset(inner)),
                        ir::transform_scale(node) * ir::transform_scale(inner));
      fused.operands[0] = inner.operands[0];
    }
    if (!fused.has_parameters() && is_identity(fused)) return fused.operands[0];
    return out.add(fused, origin);
  });
}

}  // namespace sdfc::passes
