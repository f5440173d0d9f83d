// Warnings about the scene as the camera will see it, at the line of the
// object responsible: things that compile but cannot render well.
#pragma once
#include "diag/diagnostics.h"
#include "ir/ir.h"

namespace sdfc {

// On the module the back ends get (after the passes, camera-relative):
// - the camera inside a solid or on a surface (the field evaluated at the
//   camera by the CPU reference, live parameters at their defaults);
// - an object wholly beyond max_distance (it is never drawn);
// - a primitive whose smallest size is under 10 x epsilon (the hit test blurs it);
// - an object so far from the camera that 32-bit floats there are coarser
//   than epsilon (hits and normals resolve only that finely);
// - a plane whose horizon is in view, where the rays near it need more than
//   max_steps to reach max_distance;
// - a march that can exceed lavapipe's 65 535 loop iterations per invocation.
void check_view(const ir::Module& module, Diagnostics& diagnostics);

// Whether every primary ray certainly starts outside every solid: no live
// parameters, and the field at the camera above twice epsilon.
bool camera_certainly_outside(const ir::Module& module);

}  // namespace sdfc
