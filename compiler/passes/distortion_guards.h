#pragma once
#include "ir/ir.h"

namespace sdfc::passes {

// Records in every twist and bend the radius beyond which the distance to its
// child's bounding sphere stands in for the distorted field (0 when the child
// is unbounded), so the code generator and the CPU reference apply the same
// guard. Runs at every optimization level, before step-scale.
ir::Module set_distortion_guards(const ir::Module& module);

}  // namespace sdfc::passes
