#pragma once
#include "ir/ir.h"

namespace sdfc::passes {

// Regroups every chain of hard unions into a balanced bounding-volume
// hierarchy: bounded operands are split recursively at the median of their
// sphere centres along the widest axis; unbounded ones (planes, infinite
// repetition) stay at the front. With the code generator's early-outs, a
// 1000-object union then costs about log2(1000) sphere tests plus the few
// objects near the point, instead of 1000 evaluations.
ir::Module build_union_bvh(const ir::Module& module);

// Unions with fewer operands than this are left as written.
constexpr std::size_t kMinBvhLeaves = 4;

}  // namespace sdfc::passes
