// The GLSL call and snippet for each primitive.
#pragma once
#include <string>
#include <string_view>

#include "ir/ir.h"

namespace sdfc::codegen {

// e.g. "sd_sphere(p3, 1.5)".
std::string primitive_call(const ir::Node& node, std::string_view point);
// The same arguments to the primitive's gradient, e.g. "sdg_sphere(p3, 1.5)":
// a vec4 of the distance and its gradient (shaders/gradients/).
std::string gradient_call(const ir::Node& node, std::string_view point);
// The shaders/ file defining the function primitive_call() uses.
const char* primitive_snippet(ir::Op op);
// The shaders/gradients/ file defining the primitive's gradient_call(), or
// nullptr for a primitive without an analytic gradient.
const char* gradient_snippet(ir::Op op);

}  // namespace sdfc::codegen
