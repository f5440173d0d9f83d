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
// node.params[i] as GLSL: a literal, or its live expression of `pc.params[...]`
// times its factor (see ir::Node::live), read from the LiveValuesInScope.
std::string param_text(const ir::Node& node, int i);
// A live expression as GLSL over the push constants.
std::string live_expr_text(const ir::LiveExprs& exprs, ir::ExprId id);

// While alive, param_text reads live fields' expressions from `exprs`: the
// code generator holds one around emitting a module. Not nestable.
class LiveValuesInScope {
 public:
  explicit LiveValuesInScope(const ir::LiveExprs& exprs);
  ~LiveValuesInScope();
  LiveValuesInScope(const LiveValuesInScope&) = delete;
  LiveValuesInScope& operator=(const LiveValuesInScope&) = delete;
};
// Keeps [A-Za-z0-9_] only, so DSL names can never end a comment or inject code.
std::string comment_safe(std::string_view text);

}  // namespace sdfc::codegen
