// Typed, checked access to the properties of one block. Every lookup declares
// a property as known; finish() reports the rest as unknown, with a suggestion.
#pragma once
#include <array>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "diag/diagnostics.h"
#include "ir/ir.h"
#include "lower/expressions.h"
#include "syntax/ast.h"

namespace sdfc {

enum class Constraint { Any, Positive, NonNegative, NonZero };

// A number that is either a constant or a live expression of parameters.
struct Scalar {
  double value = 0;  // the constant, or the live value at the parameters' defaults
  ir::ExprId live = ir::kNotLive;
  bool is_live() const { return live != ir::kNotLive; }
  ir::LiveValue as_live_value() const { return is_live() ? ir::LiveValue{0, live} : ir::LiveValue{value}; }
};

// Writes s into node.params[i] as value × factor, or as a live expression
// with that factor (the factor carries unit conversions such as full → half size).
void set_param(ir::Node& node, int i, const Scalar& s, double factor = 1);
// A live vector outside the SDF nodes (a colour): the values at the defaults, and the expressions.
void put_live(ir::Vec3& value, std::array<ir::ExprId, 3>& live, const std::array<Scalar, 3>& s);

class PropertyReader {
 public:
  // Values are expressions over `scope`'s names, evaluated by `evaluator`;
  // without them only plain numbers are accepted.
  PropertyReader(const std::vector<ast::Property>& properties, std::string context, Diagnostics& diagnostics,
                 const Scope* scope = nullptr, ExpressionEvaluator* evaluator = nullptr);

  // The readers below that return Scalar accept a live value (an expression
  // of `param`s) whose whole range satisfies the constraint; every other
  // reader wants a constant, and names the parameter that cannot drive it.

  // One number. `fallback` when absent or wrong (after reporting).
  Scalar scalar(std::string_view name, double fallback, Constraint constraint = Constraint::Any);
  // Three numbers (or, with `allow_single`, one for all three), each may be live.
  std::array<Scalar, 3> live_vec3(std::string_view name, ir::Vec3 fallback, Constraint constraint = Constraint::Any,
                                  bool allow_single = false);

  // Each returns `fallback` when the property is absent or wrong (after reporting).
  double number(std::string_view name, double fallback, Constraint constraint = Constraint::Any);
  double number_in(std::string_view name, double fallback, double low, double high, bool low_open, bool high_open);
  std::uint32_t integer_in(std::string_view name, std::uint32_t fallback, std::uint32_t low, std::uint32_t high);
  // One constant number that `problem` accepts (it returns "" or what is
  // wrong: "'NAME' PROBLEM (got VALUE)"); nullopt when absent or wrong.
  std::optional<double> checked_number(std::string_view name, std::string_view what,
                                       const std::function<std::string(double)>& problem);
  // Three numbers; with `allow_single`, one number n means (n, n, n).
  ir::Vec3 vec3(std::string_view name, ir::Vec3 fallback, Constraint constraint = Constraint::Any, bool allow_single = false);
  bool on_off(std::string_view name, bool fallback);
  // One of `choices` (by index); `fallback` when absent or wrong (after reporting).
  std::size_t choice(std::string_view name, std::size_t fallback, std::span<const std::string_view> choices);
  // A name value (e.g. a material); nullptr when absent or wrong.
  const ast::Value* name(std::string_view name);

  // Any number (at least one) of positive numbers; empty when absent.
  std::vector<double> positive_numbers(std::string_view name);
  // Exactly `count` numbers; empty when absent or wrong.
  std::vector<double> numbers(std::string_view name, std::size_t count, std::string_view what);
  // `name N` or `name N axis` with axis one of x, y, z.
  struct NumberAndAxis {
    double number;
    int axis;
  };
  std::optional<NumberAndAxis> number_and_axis(std::string_view name, int default_axis);
  // `name x z`: flags (1 or 0) for the axes named; zero vector when absent.
  ir::Vec3 axes(std::string_view name);
  // One value of a property the caller parses (`blend smooth 0.5`): a
  // constant satisfying the constraint, or a live value where `may_be_live`.
  std::optional<Scalar> value_of(const ast::Value& v, std::string_view property, Constraint constraint, bool may_be_live);
  // Every value a live Scalar can take.
  ir::Interval range_of(const Scalar& s) const { return evaluator_->range(s.as_live_value()); }
  // The property itself, for values parsed by the caller; marks it known.
  const ast::Property* take_raw(std::string_view name) { return take(name); }

  bool has(std::string_view name) const { return find(name) != nullptr; }
  const ast::Property* find(std::string_view name) const;

  // Reports unknown and repeated properties.
  void finish();

 private:
  // One component of a property's values, and where it was written.
  struct Component {
    ir::LiveValue value;
    Span span;
  };
  const ast::Property* take(std::string_view name);
  // Every value of p evaluated, vectors flattened; nullopt after reporting.
  std::optional<std::vector<Component>> components(const ast::Property& p);
  // p's components when there are `want` of them (1 or 3); else reports (`what`: "one number", ...).
  std::optional<std::vector<Component>> exactly(const ast::Property& p, std::size_t want, std::string_view what);
  // A constant satisfying c; reports a live value (baked properties) or a bad one.
  std::optional<double> constant(const Component& c, std::string_view property, Constraint constraint);
  // A constant or live value satisfying c over its whole range.
  std::optional<Scalar> live(const Component& c, std::string_view property, Constraint constraint);
  bool check_constant(double v, Span at, std::string_view property, Constraint c);
  bool arity(const ast::Property& p, std::size_t want, std::string_view what);

  const std::vector<ast::Property>& props_;
  std::string context_;
  Diagnostics& diags_;
  std::vector<std::string> known_;
  const Scope* scope_;
  ExpressionEvaluator* evaluator_;
};

// The closest candidate within a small edit distance, or empty.
std::string suggest(std::string_view word, const std::vector<std::string>& candidates);
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace sdfc
