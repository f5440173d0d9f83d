// Whether every number the back ends will emit is a normal, finite 32-bit
// float the shader can compute with: values that combine (a position times a
// scale, a tiny scale inverted, a shift by a far camera) can leave the range
// that each property alone was checked against. Reported as errors at the
// object that produced the value, never as an internal error from glslang.
#pragma once
#include "diag/diagnostics.h"
#include "ir/ir.h"

namespace sdfc::analysis {

// Checks the module the back ends are given (after the passes): every node
// parameter (live ones over their parameter's range) and every bounding
// sphere the early-outs test must be 0 or within [FLT_MIN, kLargestMagnitude]
// in magnitude; so must the camera's numbers.
void check_representable(const ir::Module& module, Diagnostics& diagnostics);

}  // namespace sdfc::analysis
