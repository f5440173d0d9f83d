// The common shape of an IR → IR pass: rebuild the reachable DAG bottom-up into
// a fresh module, letting the pass replace each node. The result holds only
// reachable nodes, topologically ordered and hash-consed.
#pragma once
#include <functional>

#include "ir/ir.h"

namespace sdfc::passes {

// Called with the node as it is in the new module (operands already rewritten);
// returns the id of its replacement in `out` (e.g. out.add(node)).
using NodeRewriter = std::function<ir::NodeId(ir::Module& out, const ir::Node& node, Span origin)>;

ir::Module rewrite(const ir::Module& in, const NodeRewriter& rewriter);

}  // namespace sdfc::passes
