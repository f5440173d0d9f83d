#include "passes/rewrite.h"

#include <vector>

namespace sdfc::passes {

namespace {

ir::Module rebuild(const ir::Module& in, const NodeRewriter& rewriter) {
  ir::Module out = ir::copy_without_nodes(in);
  if (!in.root.valid()) return out;
  // Operands precede users in the arena, so one forward sweep over the
  // reachable set visits every node after its operands: no recursion needed.
  const std::vector<bool> reachable = ir::reachable_nodes(in);
  std::vector<ir::NodeId> mapped(in.nodes().size());
  for (std::size_t i = 0; i < in.nodes().size(); ++i) {
    if (!reachable[i]) continue;
    ir::Node n = in.nodes()[i];
    for (int k = 0; k < ir::operand_count(n.op); ++k) n.operands[k] = mapped[n.operands[k].index];
    mapped[i] = rewriter(out, n, in.origin(ir::NodeId{static_cast<std::uint32_t>(i)}));
  }
  out.root = mapped[in.root.index];
  return out;
}

}  // namespace

ir::Module rewrite(const ir::Module& in, const NodeRewriter& rewriter) {
  // A rewriter may add nodes that a later replacement makes unreachable (a
  // fused transform absorbed by the next one); a second, identity rebuild drops them.
  ir::Module rewritten = rebuild(in, rewriter);
  return rebuild(rewritten, [](ir::Module& out, const ir::Node& node, Span origin) { return out.add(node, origin); });
}

}  // namespace sdfc::passes
