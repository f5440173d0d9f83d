#include "lower/expressions.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

// `time` and `frame` are the clock's (an `animation` block binds them).
bool is_builtin_name(std::string_view name) { return name == "pi" || name == "time" || name == "frame" || find_function(name); }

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
      if (e.name == "time" || e.name == "frame") {
        diags_.error(DiagnosticCode::UnknownName, e.span,
                     fmt::format("'{}' needs an 'animation' block, e.g. 'animation {{ duration 4; fps 30 }}': the compiler checks "
                                 "every value that moves over its whole time range",
                                 e.name));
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
  // "which is 0 for some values of parameter 'k' (it ranges over [a, b])"
  auto over_range = [&](const ir::LiveValue& v, std::string_view what) {
    const ir::Interval r = range(v);
    return fmt::format("'{}', which is {} for some values of parameter '{}' (it ranges over [{}, {}])", describe(v), what,
                       parameter_name(v), r.low, r.high);
  };
  auto nonzero = [&](const ir::LiveValue& v, const ast::Expr& where, std::string_view role) {
    if (!v.live() && v.constant == 0) {
      diags_.error(DiagnosticCode::DivisionByZero, where.span, fmt::format("{} by zero", role));
      return false;
    }
    if (v.live() && range(v).contains(0)) {
      diags_.error(DiagnosticCode::DivisionByZero, where.span, fmt::format("{} by {}", role, over_range(v, "0")));
      return false;
    }
    return true;
  };
  // "square root of a negative number (-1)", or "square root of 'k - 1', which is negative for some values ..."
  auto domain_error = [&](const ast::Expr& where, const ir::LiveValue& v, std::string_view constant_text, std::string_view of,
                          std::string_view what) {
    diags_.error(DiagnosticCode::DomainError, where.span, v.live() ? fmt::format("{} {}", of, over_range(v, what))
                                                                   : fmt::format("{} ({})", constant_text, v.constant));
    return false;
  };
  switch (op) {
    case ir::ExprOp::Div: return nonzero(args[1], at.args[1], "division");
    case ir::ExprOp::Mod: return nonzero(args[1], at.args[1], "'mod'");
    case ir::ExprOp::Sqrt:
      if (range(args[0]).low < 0) return domain_error(operand, args[0], "square root of a negative number", "square root of", "negative");
      return true;
    case ir::ExprOp::Pow: {
      // GLSL's pow is undefined below 0, and at 0 for exponents <= 0.
      const ir::Interval base = range(args[0]), exponent = range(args[1]);
      if (base.low < 0) return domain_error(at.args[0], args[0], "'pow' of a negative base", "'pow' of the base", "negative");
      if (base.low == 0 && exponent.low <= 0) {
        diags_.error(DiagnosticCode::DomainError, at.span,
                     "'pow' of a base that may be 0 with an exponent that may be 0 or less (GLSL leaves it undefined)");
        return false;
      }
      return true;
    }
    case ir::ExprOp::Exp:
      if (range(args[0]).high > std::log(static_cast<double>(std::numeric_limits<float>::max())))
        return domain_error(operand, args[0], "'exp' beyond a 32-bit float (above e^88.7)", "'exp' of",
                            "above 88.7 (beyond a 32-bit float)");
      return true;
    case ir::ExprOp::Atan2: {
      const ir::Interval y = range(args[0]), x = range(args[1]);
      if (y.contains(0) && x.contains(0)) {
        diags_.error(DiagnosticCode::DomainError, at.span,
                     fmt::format("'atan2' of y and x that may both be 0 (y over [{}, {}], x over [{}, {}]): the angle is undefined there",
                                 y.low, y.high, x.low, x.high));
        return false;
      }
      return true;
    }
    case ir::ExprOp::Clamp:
      if (range(args[1]).high > range(args[2]).low) {
        diags_.error(DiagnosticCode::InconsistentValues, at.span, "'clamp' needs its low bound below its high bound");
        return false;
      }
      return true;
    case ir::ExprOp::Smoothstep:
      if (range(args[0]).high >= range(args[1]).low) {
        diags_.error(DiagnosticCode::InconsistentValues, at.span,
                     "'smoothstep' needs edge0 below edge1 for every value (GLSL leaves it undefined otherwise)");
        return false;
      }
      return true;
    case ir::ExprOp::Constant: case ir::ExprOp::Parameter: case ir::ExprOp::Add: case ir::ExprOp::Sub:
    case ir::ExprOp::Mul: case ir::ExprOp::Neg: case ir::ExprOp::Min: case ir::ExprOp::Max: case ir::ExprOp::Abs:
    case ir::ExprOp::Sin: case ir::ExprOp::Cos: case ir::ExprOp::Mix: case ir::ExprOp::Floor: case ir::ExprOp::Fract:
    case ir::ExprOp::Sign: case ir::ExprOp::Step:
      return true;
  }
  return true;
}

}  // namespace sdfc
