// Typed, checked access to the properties of one block. Every lookup declares
// a property as known; finish() reports the rest as unknown, with a suggestion.
#pragma once
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "diag/diagnostics.h"
#include "ir/ir.h"
#include "syntax/ast.h"

namespace sdfc {

enum class Constraint { Any, Positive, NonNegative, NonZero };

// A number that is either a constant or a live parameter (by slot).
struct Scalar {
  double value = 0;  // the constant, or the parameter's default
  std::int8_t parameter = ir::kNoParameter;
};

// Writes s into node.params[i] as value × factor, or as a parameter reference
// with that factor (the factor carries unit conversions such as full → half size).
void set_param(ir::Node& node, int i, const Scalar& s, double factor = 1);

class PropertyReader {
 public:
  PropertyReader(const std::vector<ast::Property>& properties, std::string context, Diagnostics& diagnostics);

  // Makes `scalar` accept the names of these declared parameters.
  void use_parameters(const std::vector<ir::Parameter>* parameters) { parameters_ = parameters; }

  // One number, or the name of a live parameter whose whole range satisfies
  // the constraint. `fallback` when absent or wrong (after reporting).
  Scalar scalar(std::string_view name, double fallback, Constraint constraint = Constraint::Any);

  // Each returns `fallback` when the property is absent or wrong (after reporting).
  double number(std::string_view name, double fallback, Constraint constraint = Constraint::Any);
  double number_in(std::string_view name, double fallback, double low, double high, bool low_open, bool high_open);
  std::uint32_t integer_in(std::string_view name, std::uint32_t fallback, std::uint32_t low, std::uint32_t high);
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
  // The property itself, for values parsed by the caller; marks it known.
  const ast::Property* take_raw(std::string_view name) { return take(name); }

  bool has(std::string_view name) const { return find(name) != nullptr; }
  const ast::Property* find(std::string_view name) const;

  // Reports unknown and repeated properties.
  void finish();

 private:
  const ast::Property* take(std::string_view name);
  bool check_number(const ast::Value& v, std::string_view property, Constraint c);
  bool arity(const ast::Property& p, std::size_t want, std::string_view what);

  const std::vector<ast::Property>& props_;
  std::string context_;
  Diagnostics& diags_;
  std::vector<std::string> known_;
  const std::vector<ir::Parameter>* parameters_ = nullptr;
};

// The closest candidate within a small edit distance, or empty.
std::string suggest(std::string_view word, const std::vector<std::string>& candidates);
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace sdfc
