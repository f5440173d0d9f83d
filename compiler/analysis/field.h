// The compiler's own evaluation of a scene's distance field, in double
// precision: what the grid build prunes cells with and the view checks test
// the camera with. Transcribed from the formulas the shader runs
// (shaders/sdf, shaders/ops, the emitters' domain operations), and written
// apart from the CPU reference (reference/), which only tests, accuracy/
// and the bench link: the differential tester holds the two against each
// other, so a slip in either shows.
#pragma once
#include "ir/ir.h"

namespace sdfc::analysis {

// The distance of the whole scene (module.root) at p, in the module's coordinates.
double field_distance(const ir::Module& module, ir::Vec3 p);

// The distance of the subtree at `node` alone (a union operand, for the grid
// build). Live values count as their factor alone: callers bind parameters
// first (ir::bind_parameters) or use this only for nodes without live values.
double field_distance(const ir::Module& module, ir::NodeId node, ir::Vec3 p);

// The field's gradient by central differences of step h (not normalised).
ir::Vec3 field_gradient(const ir::Module& module, ir::Vec3 p, double h);

}  // namespace sdfc::analysis
