// Text for GLSL literals and comments. All numbers and every piece of user text
// that reaches GLSL go through here.
#pragma once
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "ir/ir.h"

namespace sdfc::codegen {

// Shortest text that reads back as the same 32-bit float, always with a '.' or
// exponent; while a TableCapture is alive on this thread, a read of the scene
// table instead (see below).
// Throws NonFiniteLiteral for a value whose float is infinite or NaN.
std::string float_literal(double value);
struct NonFiniteLiteral : std::logic_error {
  using std::logic_error::logic_error;
};

// While alive, float_literal(v) appends float(v) to `values` and returns
// `scene_table[base + n]` for its n-th value: the code of a scene-table leaf
// (sdf_emitter.cpp) is then the same text for every leaf of the same shape,
// whatever its numbers. Not nestable.
class TableCapture {
 public:
  TableCapture();
  ~TableCapture();
  TableCapture(const TableCapture&) = delete;
  TableCapture& operator=(const TableCapture&) = delete;
  std::vector<float> values;
};
std::string vec3_literal(const ir::Vec3& v);
std::string vec3_literal(double x, double y, double z);
// node.params[i] as GLSL: a literal, or `pc.params[slot]` times its factor
// when a live parameter drives it (see ir::Node::parameter).
std::string param_text(const ir::Node& node, int i);
// Keeps [A-Za-z0-9_] only, so DSL names can never end a comment or inject code.
std::string comment_safe(std::string_view text);

}  // namespace sdfc::codegen
