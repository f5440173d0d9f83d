#include "lower/property_reader.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

namespace sdfc {

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string describe_value(const ast::Value& v) {
  switch (v.kind) {
    case ast::Value::Kind::Number: return fmt::format("the number {}", v.number);
    case ast::Value::Kind::Name: return fmt::format("the name '{}'", v.name);
    case ast::Value::Kind::Invalid:
    case ast::Value::Kind::Expression: break;
  }
  return "an expression";
}

}  // namespace

std::string suggest(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = word.size() <= 3 ? 1 : 2;
  for (const std::string& c : candidates) {
    // Lengths further apart than the distance allowed cannot be that close:
    // skipped, so a long misspelt word costs no quadratic work.
    if ((word.size() > c.size() ? word.size() - c.size() : c.size() - word.size()) > best_distance) continue;
    std::size_t d = edit_distance(word, c);
    if (d <= best_distance && (best.empty() || d < best_distance)) best = c, best_distance = d;
  }
  return best;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  std::string s = suggest(word, candidates);
  return s.empty() ? "" : fmt::format("; did you mean '{}'?", s);
}

PropertyReader::PropertyReader(const std::vector<ast::Property>& properties, std::string context, Diagnostics& diagnostics,
                               const Scope* scope, ExpressionEvaluator* evaluator)
    : props_(properties), context_(std::move(context)), diags_(diagnostics), scope_(scope), evaluator_(evaluator) {}

const ast::Property* PropertyReader::find(std::string_view name) const {
  for (const ast::Property& p : props_)
    if (p.name == name) return &p;
  return nullptr;
}

const ast::Property* PropertyReader::take(std::string_view name) {
  known_.emplace_back(name);
  const ast::Property* p = find(name);
  if (!p) return nullptr;
  for (const ast::Value& v : p->values)
    if (v.kind == ast::Value::Kind::Invalid) return nullptr;  // reported by the lexer; use the default
  return p;
}

bool PropertyReader::arity(const ast::Property& p, std::size_t want, std::string_view what) {
  if (p.values.size() == want) return true;
  Span at = p.values.empty() ? p.name_span : Span::cover(p.values.front().span, p.values.back().span);
  // `camera { position 0 0 0 target 0 0 1 }` reads as one property: say why.
  bool swallowed_a_name = p.values.size() > want && std::any_of(p.values.begin() + static_cast<long>(want), p.values.end(),
                                                                [](const ast::Value& v) { return v.kind == ast::Value::Kind::Name; });
  diags_.error(DiagnosticCode::WrongValueCount, at, fmt::format("'{}' takes {}, but {} value{} given{}", p.name, what, p.values.size(),
                               p.values.size() == 1 ? " was" : "s were",
                               swallowed_a_name ? " (end each property with a new line or ';')" : ""));
  return false;
}

void put_live(ir::Vec3& value, std::array<ir::ExprId, 3>& live, const std::array<Scalar, 3>& s) {
  value = {s[0].value, s[1].value, s[2].value};
  for (int i = 0; i < 3; ++i) live[i] = s[i].live;
}

void set_param(ir::Node& node, int i, const Scalar& s, double factor) {
  node.live[i] = s.live;
  node.params[i] = s.is_live() ? factor : s.value * factor;
}

std::optional<std::vector<PropertyReader::Component>> PropertyReader::components(const ast::Property& p) {
  std::vector<Component> out;
  bool ok = true;
  for (const ast::Value& v : p.values) {
    if (v.kind == ast::Value::Kind::Number) {
      out.push_back({{v.number}, v.span});
      continue;
    }
    if (!evaluator_ || !scope_) {
      diags_.error(DiagnosticCode::WrongValueKind, v.span, fmt::format("'{}' expects a number, found {}", p.name, describe_value(v)));
      ok = false;
      continue;
    }
    if (v.kind == ast::Value::Kind::Name && !scope_->find(v.name) && !is_builtin_name(v.name)) {
      diags_.error(DiagnosticCode::UnknownName, v.span, fmt::format("'{}' expects a number, found the unknown name '{}'{}", p.name, v.name,
                                       did_you_mean(v.name, scope_->names())));
      ok = false;
      continue;
    }
    std::optional<Components> c = evaluator_->evaluate(v, *scope_);
    if (!c) {
      ok = false;
      continue;
    }
    for (const ir::LiveValue& x : *c) out.push_back({x, v.span});
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<std::vector<PropertyReader::Component>> PropertyReader::exactly(const ast::Property& p, std::size_t want,
                                                                               std::string_view what) {
  // Each value is at least one number: too many values are too many numbers,
  // and most likely the next property on the same line (said by arity()).
  if (p.values.size() > want) {
    arity(p, want, what);
    return std::nullopt;
  }
  std::optional<std::vector<Component>> c = components(p);
  if (!c) return std::nullopt;
  if (c->size() == want) return c;
  if (p.values.size() == 1 && c->size() == 3) {
    diags_.error(DiagnosticCode::WrongValueCount, p.values[0].span, fmt::format("'{}' takes {}, but this is a vector", p.name, what));
    return std::nullopt;
  }
  if (p.values.size() == want) {  // the count is right, but some value was a vector
    diags_.error(DiagnosticCode::WrongValueCount, Span::cover(p.values.front().span, p.values.back().span),
                 fmt::format("'{}' takes {}, but {} numbers were given (a vector counts as three)", p.name, what, c->size()));
    return std::nullopt;
  }
  arity(p, want, what);
  return std::nullopt;
}

bool PropertyReader::check_constant(double v, Span at, std::string_view property, Constraint c) {
  // Every value ends up in a 32-bit float on the GPU: keep far from its limits.
  if (std::abs(v) > ir::kMaxLength) {
    diags_.error(DiagnosticCode::ValueTooLarge, at, ir::too_large_message(property, v));
    return false;
  }
  const char* problem = nullptr;
  switch (c) {
    case Constraint::Any: break;
    case Constraint::Positive:
      if (!(v > 0)) problem = "must be greater than 0";
      else if (v < ir::kMinLength) problem = "is too small for the GPU's 32-bit floats (keep it >= 1e-30)";
      break;
    case Constraint::NonNegative: if (!(v >= 0)) problem = "must not be negative"; break;
    case Constraint::NonZero: if (v == 0) problem = "must not be 0"; break;
  }
  if (problem) {
    diags_.error(DiagnosticCode::ValueOutOfRange, at, fmt::format("'{}' {} (got {})", property, problem, v));
    return false;
  }
  return true;
}

std::optional<double> PropertyReader::constant(const Component& c, std::string_view property, Constraint constraint) {
  if (c.value.live()) {
    diags_.error(DiagnosticCode::LiveValueNotAllowed, c.span, fmt::format("parameter '{}' cannot drive '{}': this value is baked into the shader",
                                     evaluator_->parameter_name(c.value), property));
    return std::nullopt;
  }
  if (!check_constant(c.value.constant, c.span, property, constraint)) return std::nullopt;
  return c.value.constant;
}

std::optional<Scalar> PropertyReader::live(const Component& c, std::string_view property, Constraint constraint) {
  if (!c.value.live()) {
    if (!check_constant(c.value.constant, c.span, property, constraint)) return std::nullopt;
    return Scalar{c.value.constant};
  }
  // Valid for every value in range, so the shader never sees a bad one.
  const ir::Interval r = evaluator_->range(c.value);
  bool ok = std::abs(r.low) <= 1e30 && std::abs(r.high) <= 1e30;
  for (double end : {r.low, r.high}) {
    if (constraint == Constraint::Positive && !(end > 0)) ok = false;
    if (constraint == Constraint::NonNegative && !(end >= 0)) ok = false;
    if (constraint == Constraint::NonZero && r.contains(0)) ok = false;
  }
  if (!ok) {
    std::string name = evaluator_->parameter_name(c.value);
    std::string what = evaluator_->describe(c.value);
    diags_.error(DiagnosticCode::LiveValueOutOfRange, c.span, what == name ? fmt::format("parameter '{}' can take values in [{}, {}], which '{}' does not allow", name,
                                                    r.low, r.high, property)
                                      : fmt::format("'{}' can take values in [{}, {}] as parameter '{}' varies, which '{}' does not allow",
                                                    what, r.low, r.high, name, property));
    return std::nullopt;
  }
  return Scalar{evaluator_->default_value(c.value), c.value.expr};
}

std::optional<Scalar> PropertyReader::value_of(const ast::Value& v, std::string_view property, Constraint constraint,
                                               bool may_be_live) {
  ast::Property one;
  one.name = std::string(property);
  one.name_span = v.span;
  one.values = {v};
  std::optional<std::vector<Component>> c = exactly(one, 1, "one number");
  if (!c) return std::nullopt;
  if (may_be_live) return live((*c)[0], property, constraint);
  std::optional<double> k = constant((*c)[0], property, constraint);
  if (!k) return std::nullopt;
  return Scalar{*k};
}

Scalar PropertyReader::scalar(std::string_view name, double fallback, Constraint constraint) {
  const ast::Property* p = take(name);
  if (!p) return {fallback};
  auto c = exactly(*p, 1, "one number");
  if (!c) return {fallback};
  return live((*c)[0], name, constraint).value_or(Scalar{fallback});
}

std::array<Scalar, 3> PropertyReader::live_vec3(std::string_view name, ir::Vec3 fallback, Constraint constraint, bool allow_single) {
  const std::array<Scalar, 3> fallback3{Scalar{fallback.x}, Scalar{fallback.y}, Scalar{fallback.z}};
  const ast::Property* p = take(name);
  if (!p) return fallback3;
  if (p->values.size() > 3) {
    arity(*p, 3, allow_single ? "one or three numbers" : "three numbers (x y z)");
    return fallback3;
  }
  std::optional<std::vector<Component>> c = components(*p);
  if (!c) return fallback3;
  if (allow_single && c->size() == 1) c->push_back((*c)[0]), c->push_back((*c)[0]);
  if (c->size() != 3) {
    exactly(*p, 3, allow_single ? "one or three numbers" : "three numbers (x y z)");
    return fallback3;
  }
  std::array<Scalar, 3> out = fallback3;
  bool ok = true;
  for (int i = 0; i < 3; ++i) {
    std::optional<Scalar> s = live((*c)[i], name, constraint == Constraint::NonZero ? Constraint::Any : constraint);
    if (s) out[i] = *s;
    ok = ok && s;
  }
  if (!ok) return fallback3;
  // A direction: never the zero vector, for any values of its parameters.
  if (constraint == Constraint::NonZero &&
      std::all_of(out.begin(), out.end(), [&](const Scalar& s) { return range_of(s).contains(0); })) {
    const Span whole = Span::cover(p->values.front().span, p->values.back().span);
    const bool live = std::any_of(out.begin(), out.end(), [](const Scalar& s) { return s.is_live(); });
    diags_.error(live ? DiagnosticCode::LiveValueOutOfRange : DiagnosticCode::ValueOutOfRange, whole,
                 live ? fmt::format("'{}' can reach the zero vector as its parameters vary (each component can be 0)", name)
                      : fmt::format("'{}' must not be the zero vector", name));
    return fallback3;
  }
  return out;
}

double PropertyReader::number(std::string_view name, double fallback, Constraint constraint) {
  const ast::Property* p = take(name);
  if (!p) return fallback;
  auto c = exactly(*p, 1, "one number");
  if (!c) return fallback;
  return constant((*c)[0], name, constraint).value_or(fallback);
}

std::optional<double> PropertyReader::checked_number(std::string_view name, std::string_view what,
                                                    const std::function<std::string(double)>& problem) {
  const ast::Property* p = take(name);
  if (!p) return std::nullopt;
  auto c = exactly(*p, 1, what);
  if (!c) return std::nullopt;
  std::optional<double> v = constant((*c)[0], name, Constraint::Any);
  if (!v) return std::nullopt;
  if (std::string wrong = problem(*v); !wrong.empty()) {
    diags_.error(DiagnosticCode::ValueOutOfRange, (*c)[0].span, fmt::format("'{}' {} (got {})", name, wrong, *v));
    return std::nullopt;
  }
  return v;
}

double PropertyReader::number_in(std::string_view name, double fallback, double low, double high, bool low_open,
                                 bool high_open) {
  return checked_number(name, "one number", [&](double v) -> std::string {
           if ((low_open ? v > low : v >= low) && (high_open ? v < high : v <= high)) return "";
           return fmt::format("must be in {}{}, {}{}", low_open ? "(" : "[", low, high, high_open ? ")" : "]");
         }).value_or(fallback);
}

std::uint32_t PropertyReader::integer_in(std::string_view name, std::uint32_t fallback, std::uint32_t low, std::uint32_t high) {
  std::optional<double> v = checked_number(name, "one whole number", [&](double v) -> std::string {
    if (v == std::floor(v) && v >= low && v <= high) return "";
    return fmt::format("must be a whole number from {} to {}", low, high);
  });
  return v ? static_cast<std::uint32_t>(*v) : fallback;
}

ir::Vec3 PropertyReader::vec3(std::string_view name, ir::Vec3 fallback, Constraint constraint, bool allow_single) {
  const ast::Property* p = take(name);
  if (!p) return fallback;
  if (p->values.size() > 3) {
    arity(*p, 3, allow_single ? "one or three numbers" : "three numbers (x y z)");
    return fallback;
  }
  std::optional<std::vector<Component>> c = components(*p);
  if (!c) return fallback;
  Constraint per_component = constraint == Constraint::NonZero ? Constraint::Any : constraint;
  if (allow_single && c->size() == 1) {
    std::optional<double> v = constant((*c)[0], name, per_component);
    if (!v) return fallback;
    if (constraint == Constraint::NonZero && *v == 0) {
      diags_.error(DiagnosticCode::ValueOutOfRange, (*c)[0].span, fmt::format("'{}' must not be zero", name));
      return fallback;
    }
    return {*v, *v, *v};
  }
  if (c->size() != 3) {
    exactly(*p, 3, allow_single ? "one or three numbers" : "three numbers (x y z)");
    return fallback;
  }
  double xyz[3] = {};
  bool ok = true;
  for (int i = 0; i < 3; ++i) {
    std::optional<double> v = constant((*c)[i], name, per_component);
    if (v) xyz[i] = *v;
    ok = ok && v;
  }
  if (!ok) return fallback;
  ir::Vec3 out{xyz[0], xyz[1], xyz[2]};
  Span whole = Span::cover(p->values.front().span, p->values.back().span);
  if (constraint == Constraint::NonZero && out.x == 0 && out.y == 0 && out.z == 0) {
    diags_.error(DiagnosticCode::ValueOutOfRange, whole, fmt::format("'{}' must not be the zero vector", name));
    return fallback;
  }
  // Components are finite, but their length may still overflow (1e200 1e200 1e200).
  if (!std::isfinite(out.x * out.x + out.y * out.y + out.z * out.z)) {
    diags_.error(DiagnosticCode::ValueTooLarge, whole, fmt::format("'{}' is too large", name));
    return fallback;
  }
  return out;
}

std::vector<double> PropertyReader::positive_numbers(std::string_view name) {
  const ast::Property* p = take(name);
  if (!p) return {};
  if (p->values.empty()) {
    diags_.error(DiagnosticCode::WrongValueCount, p->name_span, fmt::format("'{}' takes one or more numbers", name));
    return {};
  }
  std::optional<std::vector<Component>> c = components(*p);
  if (!c) return {};
  std::vector<double> out;
  for (const Component& x : *c) {
    std::optional<double> v = constant(x, name, Constraint::Positive);
    if (!v) return {};
    out.push_back(*v);
  }
  return out;
}

std::vector<double> PropertyReader::numbers(std::string_view name, std::size_t count, std::string_view what) {
  const ast::Property* p = take(name);
  if (!p) return {};
  auto c = exactly(*p, count, what);
  if (!c) return {};
  std::vector<double> out;
  for (const Component& x : *c) {
    std::optional<double> v = constant(x, name, Constraint::Any);
    if (!v) return {};
    out.push_back(*v);
  }
  return out;
}

static int axis_index(std::string_view s) { return s == "x" ? 0 : s == "y" ? 1 : s == "z" ? 2 : -1; }

std::optional<PropertyReader::NumberAndAxis> PropertyReader::number_and_axis(std::string_view name, int default_axis) {
  const ast::Property* p = take(name);
  if (!p) return std::nullopt;
  if (p->values.empty() || p->values.size() > 2) {
    diags_.error(DiagnosticCode::WrongValueCount, p->span, fmt::format("'{}' takes a number and optionally an axis (x, y or z)", name));
    return std::nullopt;
  }
  int axis = default_axis;
  if (p->values.size() == 2) {
    const ast::Value& a = p->values[1];
    axis = a.kind == ast::Value::Kind::Name ? axis_index(a.name) : -1;
    if (axis < 0) {
      diags_.error(DiagnosticCode::InvalidChoice, a.span, fmt::format("'{}' axis must be x, y or z, found {}", name, describe_value(a)));
      return std::nullopt;
    }
  }
  ast::Property first = *p;
  first.values.resize(1);
  auto c = exactly(first, 1, "one number");
  if (!c) return std::nullopt;
  std::optional<double> v = constant((*c)[0], name, Constraint::Any);
  if (!v) return std::nullopt;
  return NumberAndAxis{*v, axis};
}

ir::Vec3 PropertyReader::axes(std::string_view name) {
  const ast::Property* p = take(name);
  if (!p) return {};
  double flags[3] = {0, 0, 0};
  if (p->values.empty()) diags_.error(DiagnosticCode::WrongValueCount, p->name_span, fmt::format("'{}' takes one or more axes: x, y, z", name));
  for (const ast::Value& v : p->values) {
    int axis = v.kind == ast::Value::Kind::Name ? axis_index(v.name) : -1;
    if (axis < 0) {
      diags_.error(DiagnosticCode::InvalidChoice, v.span, fmt::format("'{}' expects the axes x, y or z, found {}", name, describe_value(v)));
      return {};
    }
    if (flags[axis] != 0) {
      diags_.error(DiagnosticCode::InconsistentValues, v.span, fmt::format("'{}' names the {} axis twice", name, v.name));
      return {};
    }
    flags[axis] = 1;
  }
  return {flags[0], flags[1], flags[2]};
}

bool PropertyReader::on_off(std::string_view name, bool fallback) {
  const ast::Property* p = take(name);
  if (!p || !arity(*p, 1, "'on' or 'off'")) return fallback;
  const ast::Value& v = p->values[0];
  if (v.kind == ast::Value::Kind::Name && (v.name == "on" || v.name == "off")) return v.name == "on";
  diags_.error(DiagnosticCode::InvalidChoice, v.span, fmt::format("'{}' expects 'on' or 'off', found {}", name, describe_value(v)));
  return fallback;
}

std::size_t PropertyReader::choice(std::string_view name, std::size_t fallback, std::span<const std::string_view> choices) {
  const ast::Property* p = take(name);
  if (!p || !arity(*p, 1, "one name")) return fallback;
  const ast::Value& v = p->values[0];
  if (v.kind == ast::Value::Kind::Name)
    for (std::size_t i = 0; i < choices.size(); ++i)
      if (choices[i] == v.name) return i;
  diags_.error(DiagnosticCode::InvalidChoice, v.span,
               fmt::format("'{}' expects {}, found {}", name, ir::quoted_choices(choices), describe_value(v)));
  return fallback;
}

const ast::Value* PropertyReader::name(std::string_view name) {
  const ast::Property* p = take(name);
  if (!p || !arity(*p, 1, "one name")) return nullptr;
  const ast::Value& v = p->values[0];
  if (v.kind != ast::Value::Kind::Name) {
    diags_.error(DiagnosticCode::WrongValueKind, v.span, fmt::format("'{}' expects a name, found {}", name, describe_value(v)));
    return nullptr;
  }
  return &v;
}

void PropertyReader::finish() {
  for (std::size_t i = 0; i < props_.size(); ++i) {
    const ast::Property& p = props_[i];
    if (std::find(known_.begin(), known_.end(), p.name) == known_.end()) {
      diags_.error(DiagnosticCode::UnknownProperty, p.name_span, fmt::format("unknown property '{}' in {}{}", p.name, context_, did_you_mean(p.name, known_)));
      continue;
    }
    for (std::size_t j = 0; j < i; ++j)
      if (props_[j].name == p.name) {
        diags_.error(DiagnosticCode::DuplicateProperty, p.name_span, fmt::format("'{}' is set more than once in {}", p.name, context_));
        diags_.note(props_[j].name_span, "first set here");
        break;
      }
  }
}

}  // namespace sdfc
