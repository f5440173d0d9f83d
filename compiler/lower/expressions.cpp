#include "lower/expressions.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "lower/property_reader.h"

namespace sdfc {

namespace {

// The functions of the language, with GLSL's meaning: the Call rows of the
// live-expression table (ir/live_expr.h).
const ir::ExprOpInfo* find_function(std::string_view name) {
  for (const ir::ExprOpInfo& f : ir::kExprOps)
    if (f.form == ir::ExprForm::Call && name == f.spelling) return &f;
  return nullptr;
}

// The functions' names, for "did you mean".
std::vector<std::string> call_names() {
  std::vector<std::string> names;
  for (const ir::ExprOpInfo& f : ir::kExprOps)
    if (f.form == ir::ExprForm::Call) names.emplace_back(f.spelling);
  return names;
}

// The names an expression may call or read without a `let`.
std::vector<std::string> function_names() {
  std::vector<std::string> names = call_names();
  names.insert(names.begin(), "pi");
  return names;
}

// The parser's '+', '-', '*' or '/': the table's infix op of that spelling.
ir::ExprOp binary_op(char op) {
  for (const ir::ExprOpInfo& f : ir::kExprOps)
    if (f.form == ir::ExprForm::Infix && f.spelling[0] == op) return f.op;
  return ir::ExprOp::Div;  // the parser makes no other
}

}  // namespace

void Scope::bind(std::string name, Components value, Span defined_at) {
  bindings_.push_back({std::move(name), std::move(value), defined_at});
}

const Components* Scope::find(std::string_view name) const {
  for (auto it = bindings_.rbegin(); it != bindings_.rend(); ++it)
    if (it->name == name) return &it->value;
  return parent_ ? parent_->find(name) : nullptr;
}

std::optional<Span> Scope::defined_here(std::string_view name) const {
  for (const Binding& b : bindings_)
    if (b.name == name) return b.defined_at;
  return std::nullopt;
}

std::vector<std::string> Scope::names() const {
  std::vector<std::string> out = parent_ ? parent_->names() : std::vector<std::string>{};
  for (const Binding& b : bindings_) out.push_back(b.name);
  return out;
}

bool is_builtin_name(std::string_view name) { return name == "pi" || find_function(name); }

ir::Interval ExpressionEvaluator::range(const ir::LiveValue& v) const {
  if (!v.live()) return {v.constant, v.constant};
  return ir::range(module_.exprs, v.expr, module_.parameters);
}

std::string ExpressionEvaluator::describe(const ir::LiveValue& v) const {
  return v.live() ? ir::describe(module_.exprs, v.expr, module_.parameters) : fmt::format("{}", v.constant);
}

double ExpressionEvaluator::default_value(const ir::LiveValue& v) const {
  if (!v.live()) return v.constant;
  std::vector<double> defaults;
  for (const ir::Parameter& p : module_.parameters) defaults.push_back(p.value);
  return ir::evaluate(module_.exprs, v.expr, defaults);
}

std::string ExpressionEvaluator::parameter_name(const ir::LiveValue& v) const {
  std::int32_t slot = v.live() ? ir::first_parameter(module_.exprs, v.expr) : -1;
  return slot >= 0 ? module_.parameters[static_cast<std::size_t>(slot)].name : "";
}

std::optional<Components> ExpressionEvaluator::evaluate(const ast::Value& value, const Scope& scope) {
  switch (value.kind) {
    case ast::Value::Kind::Invalid: return std::nullopt;  // reported by the lexer
    case ast::Value::Kind::Number: return Components{{value.number}};
    case ast::Value::Kind::Name: {
      ast::Expr e;
      e.kind = ast::Expr::Kind::Name;
      e.name = value.name;
      e.span = value.span;
      return expr(e, scope);
    }
    case ast::Value::Kind::Expression: return expr(*value.expr, scope);
  }
  return std::nullopt;
}

std::optional<Components> ExpressionEvaluator::expr(const ast::Expr& e, const Scope& scope) {
  switch (e.kind) {
    case ast::Expr::Kind::Number: return Components{{e.number}};
    case ast::Expr::Kind::Name: {
      if (e.name == "pi") return Components{{std::numbers::pi}};
      if (const Components* c = scope.find(e.name)) return *c;
      if (find_function(e.name)) {
        diags_.error(DiagnosticCode::WrongValueKind, e.span, fmt::format("'{}' is a function: call it as '{}(...)'", e.name, e.name));
        return std::nullopt;
      }
      std::vector<std::string> candidates = scope.names();
      for (const std::string& f : function_names()) candidates.push_back(f);
      diags_.error(DiagnosticCode::UnknownName, e.span, fmt::format("unknown name '{}'{}", e.name, did_you_mean(e.name, candidates)));
      return std::nullopt;
    }
    case ast::Expr::Kind::Negate: {
      std::optional<Components> a = expr(e.args[0], scope);
      if (!a) return std::nullopt;
      return apply(ir::ExprOp::Neg, {*a}, e);
    }
    case ast::Expr::Kind::Binary: {
      std::optional<Components> a = expr(e.args[0], scope);
      std::optional<Components> b = expr(e.args[1], scope);
      if (!a || !b) return std::nullopt;
      return apply(binary_op(e.op), {*a, *b}, e);
    }
    case ast::Expr::Kind::Call: return call(e, scope);
    case ast::Expr::Kind::Vector: {
      Components out;
      bool ok = true;
      for (const ast::Expr& arg : e.args) {
        std::optional<Components> c = expr(arg, scope);
        if (!c) {
          ok = false;
          continue;
        }
        if (c->size() != 1) {
          diags_.error(DiagnosticCode::WrongValueKind, arg.span, "a vector's x, y and z are numbers, not vectors");
          ok = false;
          continue;
        }
        out.push_back((*c)[0]);
      }
      if (!ok) return std::nullopt;
      return out;
    }
  }
  return std::nullopt;
}

std::optional<Components> ExpressionEvaluator::call(const ast::Expr& e, const Scope& scope) {
  const ir::ExprOpInfo* f = find_function(e.name);
  if (!f) {
    std::vector<std::string> names = call_names();
    diags_.error(DiagnosticCode::UnknownFunction, e.name_span, fmt::format("unknown function '{}'{}", e.name, did_you_mean(e.name, names)));
    return std::nullopt;
  }
  if (static_cast<int>(e.args.size()) != ir::expr_arity(f->op)) {
    diags_.error(DiagnosticCode::WrongValueCount, e.span, fmt::format("'{}' takes {} argument{} {}, but {} {} given", f->spelling, ir::expr_arity(f->op),
                                     ir::expr_arity(f->op) == 1 ? "" : "s", f->arguments, e.args.size(),
                                     e.args.size() == 1 ? "was" : "were"));
    return std::nullopt;
  }
  std::vector<Components> args;
  bool ok = true;
  for (const ast::Expr& a : e.args) {
    std::optional<Components> c = expr(a, scope);
    if (c) args.push_back(std::move(*c));
    ok = ok && c;
  }
  if (!ok) return std::nullopt;
  return apply(f->op, args, e);
}

// Component-wise; a number stands for itself in each component of a vector.
std::optional<Components> ExpressionEvaluator::apply(ir::ExprOp op, const std::vector<Components>& args, const ast::Expr& at) {
  std::size_t width = 1;
  for (const Components& a : args) width = std::max(width, a.size());
  Components out;
  for (std::size_t c = 0; c < width; ++c) {
    std::vector<ir::LiveValue> here;
    for (const Components& a : args) here.push_back(a.size() == 1 ? a[0] : a[c]);
    if (!check_domain(op, here, at)) return std::nullopt;
    ir::LiveValue v = ir::fold(module_.exprs, op, here);
    if (!v.live() && !std::isfinite(v.constant)) {
      diags_.error(DiagnosticCode::ValueTooLarge, at.span, "this expression's value is too large to compute");
      return std::nullopt;
    }
    // The shader spells a live value out in full: a chain of lets reusing
    // each other grows it exponentially, so it is bounded here.
    if (v.live() && module_.exprs.expanded_size(v.expr) > ir::kMaxExpandedLiveSize) {
      diags_.error(DiagnosticCode::LiveExpressionTooLarge, at.span, fmt::format("this live expression would be more than {} operations in the shader "
                                        "(its lets reuse each other); simplify it or make a part a constant",
                                        ir::kMaxExpandedLiveSize));
      return std::nullopt;
    }
    out.push_back(v);
  }
  return out;
}

// What would give NaN or infinity in the shader, for some value in range.
bool ExpressionEvaluator::check_domain(ir::ExprOp op, const std::vector<ir::LiveValue>& args, const ast::Expr& at) {
  const ast::Expr& operand = at.kind == ast::Expr::Kind::Call || at.kind == ast::Expr::Kind::Negate ? at.args[0]
                                                                                                     : at.args.back();
  if (op == ir::ExprOp::Div) {
    ir::Interval r = range(args[1]);
    if (!args[1].live() && args[1].constant == 0) {
      diags_.error(DiagnosticCode::DivisionByZero, at.args[1].span, "division by zero");
      return false;
    }
    if (args[1].live() && r.contains(0)) {
      diags_.error(DiagnosticCode::DivisionByZero, at.args[1].span, fmt::format("division by '{}', which is 0 for some values of parameter '{}' (it ranges over [{}, {}])",
                                                describe(args[1]), parameter_name(args[1]), r.low, r.high));
      return false;
    }
  }
  if (op == ir::ExprOp::Sqrt) {
    ir::Interval r = range(args[0]);
    if (r.low < 0) {
      if (!args[0].live()) diags_.error(DiagnosticCode::DomainError, operand.span, fmt::format("square root of a negative number ({})", r.low));
      else
        diags_.error(DiagnosticCode::DomainError, operand.span, fmt::format("square root of '{}', which is negative for some values of parameter '{}' "
                                               "(it ranges over [{}, {}])",
                                               describe(args[0]), parameter_name(args[0]), r.low, r.high));
      return false;
    }
  }
  if (op == ir::ExprOp::Clamp) {
    ir::Interval low = range(args[1]), high = range(args[2]);
    if (low.high > high.low) {
      diags_.error(DiagnosticCode::InconsistentValues, at.span, "'clamp' needs its low bound below its high bound");
      return false;
    }
  }
  return true;
}

}  // namespace sdfc
