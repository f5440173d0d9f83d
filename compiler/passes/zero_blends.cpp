#include "passes/zero_blends.h"

#include "ir/node_fields.h"

#include "passes/rewrite.h"

namespace sdfc::passes {

ir::Module lower_zero_blends(const ir::Module& module) {
  return rewrite(module, [](ir::Module& out, const ir::Node& node, Span origin) {
    ir::Node n = node;
    bool zero = n.params[ir::kBlendK] == 0 && n.live[ir::kBlendK] == ir::kNotLive;
    if (zero && n.op == ir::Op::SmoothUnion) n.op = ir::Op::Union;
    else if (zero && n.op == ir::Op::SmoothIntersect) n.op = ir::Op::Intersect;
    else if (zero && n.op == ir::Op::SmoothSubtract) n.op = ir::Op::Subtract;
    return out.add(n, origin);
  });
}

}  // namespace sdfc::passes
