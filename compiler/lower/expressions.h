// Expressions to values: `height / 2`, `sin(a) * r`, `(1 2 3) * s`. Constant
// subexpressions fold to numbers here; what reads a live `param` becomes an
// ir::LiveExprs expression (ir/live_expr.h), checked over the parameters'
// whole ranges (a division that may meet zero, a square root of what may be
// negative) so the shader can never compute NaN from it.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "diag/diagnostics.h"
#include "ir/ir.h"
#include "syntax/ast.h"

namespace sdfc {

// A number (one component) or a vector (three).
using Components = std::vector<ir::LiveValue>;

// The names an expression may use, innermost first: a shape's arguments, then
// the scene's `let`s and `param`s. Lookups never iterate a hash map.
class Scope {
 public:
  explicit Scope(const Scope* parent = nullptr) : parent_(parent) {}
  void bind(std::string name, Components value, Span defined_at);
  const Components* find(std::string_view name) const;
  // Where `name` was bound in this scope itself (not its parents), if it was.
  std::optional<Span> defined_here(std::string_view name) const;
  std::vector<std::string> names() const;  // for "did you mean"

 private:
  struct Binding {
    std::string name;
    Components value;
    Span defined_at;
  };
  const Scope* parent_;
  std::vector<Binding> bindings_;
};

// Names no `let`, `param` or shape argument may take.
bool is_builtin_name(std::string_view name);

class ExpressionEvaluator {
 public:
  ExpressionEvaluator(ir::Module& module, Diagnostics& diagnostics) : module_(module), diags_(diagnostics) {}
  // The value's components; nullopt after reporting why not.
  std::optional<Components> evaluate(const ast::Value& value, const Scope& scope);
  // What a live value can be, for range checks and messages.
  ir::Interval range(const ir::LiveValue& v) const;
  std::string describe(const ir::LiveValue& v) const;
  // Its value with every parameter at its default.
  double default_value(const ir::LiveValue& v) const;
  // The name of the parameter a live value reads (the first, if several).
  std::string parameter_name(const ir::LiveValue& v) const;

 private:
  std::optional<Components> expr(const ast::Expr& e, const Scope& scope);
  std::optional<Components> call(const ast::Expr& e, const Scope& scope);
  std::optional<Components> apply(ir::ExprOp op, const std::vector<Components>& args, const ast::Expr& at);
  bool check_domain(ir::ExprOp op, const std::vector<ir::LiveValue>& args, const ast::Expr& at);

  ir::Module& module_;
  Diagnostics& diags_;
};

}  // namespace sdfc
