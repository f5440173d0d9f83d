#pragma once
#include "ir/ir.h"
#include "passes/pass_context.h"

namespace sdfc::passes {

// Sets render.step_scale = 1 / L(root) from the Lipschitz analysis, unless the
// user chose one; warns where a node makes the march slow or unbounded.
// Runs at every optimization level: it is semantics, not speed.
ir::Module set_step_scale(const ir::Module& module, PassContext& context);

// Used when the field cannot be bounded (a twist of an infinite shape).
constexpr double kUnboundedStepScale = 0.25;
// Bounds above this get a warning: steps this many times shorter are slow.
constexpr double kSlowLipschitz = 4;

}  // namespace sdfc::passes
