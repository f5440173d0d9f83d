#pragma once
#include "ir/ir.h"

namespace sdfc::passes {

// Algebraic folding: union(x, x) = intersect(x, x) = x; round(round(x, a), b) =
// round(x, a + b); a transform with a pure uniform scale s around the origin on a
// sphere, box or torus becomes that primitive with its sizes × s.
ir::Module fold_constants(const ir::Module& module);

// Drops work that cannot change the field: subtract(a, b) where b's bounding
// sphere does not reach a's is just a (the cut never touches it).
ir::Module eliminate_dead_subtrees(const ir::Module& module);

}  // namespace sdfc::passes
