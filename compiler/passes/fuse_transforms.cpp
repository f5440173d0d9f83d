#include "passes/fuse_transforms.h"

#include "ir/affine.h"
#include "passes/rewrite.h"

namespace sdfc::passes {

namespace {

bool is_identity(const ir::Node& t) {
  static const Mat3 kIdentity = identity3();
  for (int i = 0; i < 9; ++i)
    if (t.params[i] != kIdentity[i]) return false;
  return t.params[9] == 0 && t.params[10] == 0 && t.params[11] == 0 && t.params[12] == 1;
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
      Mat3 la, lb;
      for (int i = 0; i < 9; ++i) la[i] = node.params[i], lb[i] = inner.params[i];
      Mat3 l = multiply(lb, la);
      ir::Vec3 o = mat_vec(lb, {node.params[9], node.params[10], node.params[11]});
      for (int i = 0; i < 9; ++i) fused.params[i] = l[i];
      fused.params[9] = o.x + inner.params[9];
      fused.params[10] = o.y + inner.params[10];
      fused.params[11] = o.z + inner.params[11];
      fused.params[12] = node.params[12] * inner.params[12];
      fused.operands[0] = inner.operands[0];
    }
    if (!fused.has_parameters() && is_identity(fused)) return fused.operands[0];
    return out.add(fused, origin);
  });
}

}  // namespace sdfc::passes
