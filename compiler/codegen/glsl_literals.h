// Text for GLSL literals and comments. All numbers and every piece of user text
// that reaches GLSL go through here.
#pragma once
#include <string>
#include <string_view>

#include "ir/ir.h"

namespace sdfc::codegen {

// Shortest text that reads back as the same 32-bit float, always with a '.' or exponent.
std::string float_literal(double value);
std::string vec3_literal(const ir::Vec3& v);
std::string vec3_literal(double x, double y, double z);
// node.params[i] as GLSL: a literal, or `pc.params[slot]` times its factor
// when a live parameter drives it (see ir::Node::parameter).
std::string param_text(const ir::Node& node, int i);
// Keeps [A-Za-z0-9_] only, so DSL names can never end a comment or inject code.
std::string comment_safe(std::string_view text);

}  // namespace sdfc::codegen
