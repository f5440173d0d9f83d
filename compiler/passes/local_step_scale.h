#pragma once
#include "ir/ir.h"

namespace sdfc::passes {

// Per-object step reduction: where a subtree whose Lipschitz bound L > 1 (a
// twist, a displacement, a chamfer) enters a hard union, intersection or
// subtraction, its distance is divided by L there (a distance-scale-only
// transform). The result is a valid distance bound with the same surface, and
// 1-Lipschitz, so the global step stays 1 and only rays near the distorted
// object march slowly. Only where every path to the root keeps zero sets
// (hard operators, transforms, repetition, mirror, elongate, twist, bend):
// round, onion, displacement and the blends read other levels of the field,
// so below them nothing is divided; a blend is divided as a whole where it
// enters a hard operator. A user-set
// `render { step_scale }` is an override: the field is then left as it is.
ir::Module reduce_steps_locally(const ir::Module& module);

}  // namespace sdfc::passes
