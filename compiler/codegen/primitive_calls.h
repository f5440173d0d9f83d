// The GLSL call and snippet for each primitive.
#pragma once
#include <string>
#include <string_view>

#include "ir/ir.h"

namespace sdfc::codegen {

// e.g. "sd_sphere(p3, 1.5)".
std::string primitive_call(const ir::Node& node, std::string_view point);
// The shaders/ file defining the function primitive_call() uses.
const char* primitive_snippet(ir::Op op);

}  // namespace sdfc::codegen
