#pragma once
#include "ir/ir.h"

namespace sdfc::passes {

// transform(transform(x)) → one transform; identity transforms vanish.
// Nested groups produce such chains; each costs a mat3 multiply per SDF call.
ir::Module fuse_transforms(const ir::Module& module);

}  // namespace sdfc::passes
