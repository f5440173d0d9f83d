#pragma once
#include "ir/ir.h"
#include "passes/pass_context.h"

namespace sdfc::passes {

// Camera-relative compilation: moves the origin to the camera, in double
// precision, before any constant becomes a 32-bit literal. The shift is pushed
// down the tree: through each transform (whose offset it absorbs, so an
// object at 1e6 next to a camera at 1e6 ends with an offset of a few units
// once fuse-transforms merges the chain again), passes through
// operators that do not look at the point, is reduced modulo the period of an
// infinite repetition, and stays above what needs absolute coordinates (a
// twist, a mirror, a limited repetition at the world origin). The camera ends
// at (0, 0, 0), point lights move with the scene, Module::world_origin
// records the shift. Warns where an operator must then see coordinates so
// large that floats there are coarser than the hit epsilon.
ir::Module make_camera_relative(const ir::Module& module, PassContext& context);

}  // namespace sdfc::passes
