#pragma once
#include "ir/ir.h"

namespace sdfc::passes {

// smooth_union/intersect/subtract with k = 0 → the exact hard operator, so the
// IR says what the code computes and later passes see plain CSG.
ir::Module lower_zero_blends(const ir::Module& module);

}  // namespace sdfc::passes
