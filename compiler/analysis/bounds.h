// Conservative extents of every node's shape: the radius of a sphere centred
// on the node's local origin that encloses it (infinity when unbounded).
#pragma once
#include <vector>

#include "ir/ir.h"

namespace sdfc::analysis {

// Indexed by NodeId::index.
std::vector<double> bounding_radii(const ir::Module& module);

}  // namespace sdfc::analysis
