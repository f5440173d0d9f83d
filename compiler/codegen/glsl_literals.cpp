#include "codegen/glsl_literals.h"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace sdfc::codegen {

namespace {
thread_local TableCapture* g_capture = nullptr;
}  // namespace

TableCapture::TableCapture() {
  if (g_capture) throw std::logic_error("internal compiler error: nested TableCapture");
  g_capture = this;
}

TableCapture::~TableCapture() { g_capture = nullptr; }

std::string float_literal(double value) {
  // The last line of defence: the checks before codegen (analysis/representable,
  // the lowering's range checks) turn such values into errors at their source.
  if (!std::isfinite(static_cast<float>(value)))
    throw NonFiniteLiteral(fmt::format("internal compiler error: the constant {} is not a finite 32-bit float; "
                                       "no shader was written. This is a bug in sdfc's range checks.", value));
  if (g_capture) {
    g_capture->values.push_back(static_cast<float>(value));
    return fmt::format("scene_table[base + {}u]", g_capture->values.size() - 1);
  }
  char buf[64];
  float f = static_cast<float>(value);
  if (f == 0.0f) f = 0.0f;  // no "-0.0" in generated code
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, f);
  std::string s(buf, end);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string vec3_literal(double x, double y, double z) {
  // A braced list is evaluated left to right (a TableCapture records x, y, z in order).
  const std::array<std::string, 3> c{float_literal(x), float_literal(y), float_literal(z)};
  return fmt::format("vec3({}, {}, {})", c[0], c[1], c[2]);
}

std::string vec3_literal(const ir::Vec3& v) { return vec3_literal(v.x, v.y, v.z); }

namespace {
thread_local const ir::LiveExprs* live_values_in_scope = nullptr;
}

LiveValuesInScope::LiveValuesInScope(const ir::LiveExprs& exprs) { live_values_in_scope = &exprs; }
LiveValuesInScope::~LiveValuesInScope() { live_values_in_scope = nullptr; }

std::string live_expr_text(const ir::LiveExprs& exprs, ir::ExprId id) {
  const ir::Expr& e = exprs.at(id);
  auto arg = [&](int k) { return live_expr_text(exprs, e.args[k]); };
  const ir::ExprOpInfo& info = ir::expr_info(e.op);
  // The DSL's operators and functions are GLSL's, with its argument order.
  switch (info.form) {
    case ir::ExprForm::Leaf:
      return e.op == ir::ExprOp::Constant ? float_literal(e.value) : fmt::format("pc.params[{}]", e.slot);
    case ir::ExprForm::Infix: return fmt::format("({} {} {})", arg(0), info.glsl, arg(1));
    case ir::ExprForm::Prefix: return fmt::format("({}{})", info.glsl, arg(0));
    case ir::ExprForm::Call: {
      std::string out = fmt::format("{}(", info.glsl);
      for (int k = 0; k < info.arity; ++k) out += (k ? ", " : "") + arg(k);
      return out + ")";
    }
  }
  return "";
}

std::string param_text(const ir::Node& node, int i) {
  ir::ExprId live = node.live[i];
  if (live == ir::kNotLive) return float_literal(node.params[i]);
  if (!live_values_in_scope) throw std::logic_error("param_text: a live field outside LiveValuesInScope");
  std::string value = live_expr_text(*live_values_in_scope, live);
  double factor = node.params[i];
  if (factor == 1) return value;
  return fmt::format("({} * {})", value, float_literal(factor));
}

std::string comment_safe(std::string_view text) {
  std::string out;
  for (char c : text)
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_') out += c;
  return out;
}

}  // namespace sdfc::codegen
