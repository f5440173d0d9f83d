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
  return v.kind == ast::Value::Kind::Number ? fmt::format("the number {}", v.number) : fmt::format("the name '{}'", v.name);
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

PropertyReader::PropertyReader(const std::vector<ast::Property>& properties, std::string context, Diagnostics& diagnostics)
    : props_(properties), context_(std::move(context)), diags_(diagnostics) {}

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
  diags_.error(at, fmt::format("'{}' takes {}, but {} value{} given{}", p.name, what, p.values.size(),
                               p.values.size() == 1 ? " was" : "s were",
                               swallowed_a_name ? " (end each property with a new line or ';')" : ""));
  return false;
}

void set_param(ir::Node& node, int i, const Scalar& s, double factor) {
  node.parameter[i] = s.parameter;
  node.params[i] = s.parameter == ir::kNoParameter ? s.value * factor : factor;
}

Scalar PropertyReader::scalar(std::string_view name, double fallback, Constraint constraint) {
  const ast::Property* p = find(name);
  if (p && parameters_ && p->values.size() == 1 && p->values[0].kind == ast::Value::Kind::Name) {
    take(name);
    const ast::Value& v = p->values[0];
    for (std::size_t slot = 0; slot < parameters_->size(); ++slot) {
      const ir::Parameter& param = (*parameters_)[slot];
      if (param.name != v.name) continue;
      bool ok = true;
      for (double end : {param.min, param.max}) {
        if (constraint == Constraint::Positive && !(end > 0)) ok = false;
        if (constraint == Constraint::NonNegative && !(end >= 0)) ok = false;
        if (constraint == Constraint::NonZero && end == 0) ok = false;
      }
      if (!ok) {
        diags_.error(v.span, fmt::format("parameter '{}' can take values in [{}, {}], which '{}' does not allow", param.name,
                                         param.min, param.max, name));
        return {fallback};
      }
      return {param.value, static_cast<std::int8_t>(slot)};
    }
    diags_.error(v.span, fmt::format("'{}' expects a number or a parameter, found the name '{}'", name, v.name));
    return {fallback};
  }
  return {number(name, fallback, constraint)};
}

bool PropertyReader::check_number(const ast::Value& v, std::string_view property, Constraint c) {
  if (v.kind == ast::Value::Kind::Name && parameters_) {
    for (const ir::Parameter& param : *parameters_)
      if (param.name == v.name) {
        diags_.error(v.span, fmt::format("parameter '{}' cannot drive '{}': this value is baked into the shader", v.name, property));
        return false;
      }
  }
  if (v.kind != ast::Value::Kind::Number) {
    diags_.error(v.span, fmt::format("'{}' expects a number, found {}", property, describe_value(v)));
    return false;
  }
  // Every value ends up in a 32-bit float on the GPU: keep far from its limits.
  if (std::abs(v.number) > 1e30) {
    diags_.error(v.span, fmt::format("'{}' value {} is too large (the GPU computes in 32-bit floats; keep |value| <= 1e30)", property, v.number));
    return false;
  }
  const char* problem = nullptr;
  switch (c) {
    case Constraint::Any: break;
    case Constraint::Positive:
      if (!(v.number > 0)) problem = "must be greater than 0";
      else if (v.number < 1e-30) problem = "is too small for the GPU's 32-bit floats (keep it >= 1e-30)";
      break;
    case Constraint::NonNegative: if (!(v.number >= 0)) problem = "must not be negative"; break;
    case Constraint::NonZero: if (v.number == 0) problem = "must not be 0"; break;
  }
  if (problem) {
    diags_.error(v.span, fmt::format("'{}' {} (got {})", property, problem, v.number));
    return false;
  }
  return true;
}

double PropertyReader::number(std::string_view name, double fallback, Constraint constraint) {
  const ast::Property* p = take(name);
  if (!p || !arity(*p, 1, "one number") || !check_number(p->values[0], name, constraint)) return fallback;
  return p->values[0].number;
}

double PropertyReader::number_in(std::string_view name, double fallback, double low, double high, bool low_open,
                                 bool high_open) {
  const ast::Property* p = take(name);
  if (!p || !arity(*p, 1, "one number") || !check_number(p->values[0], name, Constraint::Any)) return fallback;
  double v = p->values[0].number;
  bool ok = (low_open ? v > low : v >= low) && (high_open ? v < high : v <= high);
  if (!ok) {
    diags_.error(p->values[0].span, fmt::format("'{}' must be in {}{}, {}{} (got {})", name, low_open ? "(" : "[", low, high,
                                                high_open ? ")" : "]", v));
    return fallback;
  }
  return v;
}

std::uint32_t PropertyReader::integer_in(std::string_view name, std::uint32_t fallback, std::uint32_t low, std::uint32_t high) {
  const ast::Property* p = take(name);
  if (!p || !arity(*p, 1, "one whole number") || !check_number(p->values[0], name, Constraint::Any)) return fallback;
  double v = p->values[0].number;
  if (v != std::floor(v) || v < low || v > high) {
    diags_.error(p->values[0].span, fmt::format("'{}' must be a whole number from {} to {} (got {})", name, low, high, v));
    return fallback;
  }
  return static_cast<std::uint32_t>(v);
}

ir::Vec3 PropertyReader::vec3(std::string_view name, ir::Vec3 fallback, Constraint constraint, bool allow_single) {
  const ast::Property* p = take(name);
  if (!p) return fallback;
  if (allow_single && p->values.size() == 1) {
    if (!check_number(p->values[0], name, constraint == Constraint::NonZero ? Constraint::Any : constraint)) return fallback;
    double v = p->values[0].number;
    if (constraint == Constraint::NonZero && v == 0) {
      diags_.error(p->values[0].span, fmt::format("'{}' must not be zero", name));
      return fallback;
    }
    return {v, v, v};
  }
  if (!arity(*p, 3, allow_single ? "one or three numbers" : "three numbers (x y z)")) return fallback;
  Constraint per_component = constraint == Constraint::NonZero ? Constraint::Any : constraint;
  bool ok = true;
  for (const ast::Value& v : p->values) ok = check_number(v, name, per_component) && ok;
  if (!ok) return fallback;
  ir::Vec3 out{p->values[0].number, p->values[1].number, p->values[2].number};
  if (constraint == Constraint::NonZero && out.x == 0 && out.y == 0 && out.z == 0) {
    diags_.error(Span::cover(p->values.front().span, p->values.back().span), fmt::format("'{}' must not be the zero vector", name));
    return fallback;
  }
  // Components are finite, but their length may still overflow (1e200 1e200 1e200).
  if (!std::isfinite(out.x * out.x + out.y * out.y + out.z * out.z)) {
    diags_.error(Span::cover(p->values.front().span, p->values.back().span), fmt::format("'{}' is too large", name));
    return fallback;
  }
  return out;
}

std::vector<double> PropertyReader::positive_numbers(std::string_view name) {
  const ast::Property* p = take(name);
  if (!p) return {};
  if (p->values.empty()) {
    diags_.error(p->name_span, fmt::format("'{}' takes one or more numbers", name));
    return {};
  }
  std::vector<double> out;
  for (const ast::Value& v : p->values) {
    if (!check_number(v, name, Constraint::Positive)) return {};
    out.push_back(v.number);
  }
  return out;
}

std::vector<double> PropertyReader::numbers(std::string_view name, std::size_t count, std::string_view what) {
  const ast::Property* p = take(name);
  if (!p || !arity(*p, count, what)) return {};
  std::vector<double> out;
  for (const ast::Value& v : p->values) {
    if (!check_number(v, name, Constraint::Any)) return {};
    out.push_back(v.number);
  }
  return out;
}

static int axis_index(std::string_view s) { return s == "x" ? 0 : s == "y" ? 1 : s == "z" ? 2 : -1; }

std::optional<PropertyReader::NumberAndAxis> PropertyReader::number_and_axis(std::string_view name, int default_axis) {
  const ast::Property* p = take(name);
  if (!p) return std::nullopt;
  if (p->values.empty() || p->values.size() > 2) {
    diags_.error(p->span, fmt::format("'{}' takes a number and optionally an axis (x, y or z)", name));
    return std::nullopt;
  }
  if (!check_number(p->values[0], name, Constraint::Any)) return std::nullopt;
  int axis = default_axis;
  if (p->values.size() == 2) {
    const ast::Value& a = p->values[1];
    axis = a.kind == ast::Value::Kind::Name ? axis_index(a.name) : -1;
    if (axis < 0) {
      diags_.error(a.span, fmt::format("'{}' axis must be x, y or z, found {}", name, describe_value(a)));
      return std::nullopt;
    }
  }
  return NumberAndAxis{p->values[0].number, axis};
}

ir::Vec3 PropertyReader::axes(std::string_view name) {
  const ast::Property* p = take(name);
  if (!p) return {};
  double flags[3] = {0, 0, 0};
  if (p->values.empty()) diags_.error(p->name_span, fmt::format("'{}' takes one or more axes: x, y, z", name));
  for (const ast::Value& v : p->values) {
    int axis = v.kind == ast::Value::Kind::Name ? axis_index(v.name) : -1;
    if (axis < 0) {
      diags_.error(v.span, fmt::format("'{}' expects the axes x, y or z, found {}", name, describe_value(v)));
      return {};
    }
    if (flags[axis] != 0) {
      diags_.error(v.span, fmt::format("'{}' names the {} axis twice", name, v.name));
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
  diags_.error(v.span, fmt::format("'{}' expects 'on' or 'off', found {}", name, describe_value(v)));
  return fallback;
}

std::size_t PropertyReader::choice(std::string_view name, std::size_t fallback, std::span<const std::string_view> choices) {
  const ast::Property* p = take(name);
  if (!p || !arity(*p, 1, "one name")) return fallback;
  const ast::Value& v = p->values[0];
  if (v.kind == ast::Value::Kind::Name)
    for (std::size_t i = 0; i < choices.size(); ++i)
      if (choices[i] == v.name) return i;
  std::string list;
  for (std::size_t i = 0; i < choices.size(); ++i) list += fmt::format("{}'{}'", i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ", choices[i]);
  diags_.error(v.span, fmt::format("'{}' expects {}, found {}", name, list, describe_value(v)));
  return fallback;
}

const ast::Value* PropertyReader::name(std::string_view name) {
  const ast::Property* p = take(name);
  if (!p || !arity(*p, 1, "one name")) return nullptr;
  const ast::Value& v = p->values[0];
  if (v.kind != ast::Value::Kind::Name) {
    diags_.error(v.span, fmt::format("'{}' expects a name, found {}", name, describe_value(v)));
    return nullptr;
  }
  return &v;
}

void PropertyReader::finish() {
  for (std::size_t i = 0; i < props_.size(); ++i) {
    const ast::Property& p = props_[i];
    if (std::find(known_.begin(), known_.end(), p.name) == known_.end()) {
      diags_.error(p.name_span, fmt::format("unknown property '{}' in {}{}", p.name, context_, did_you_mean(p.name, known_)));
      continue;
    }
    for (std::size_t j = 0; j < i; ++j)
      if (props_[j].name == p.name) {
        diags_.error(p.name_span, fmt::format("'{}' is set more than once in {}", p.name, context_));
        diags_.note(props_[j].name_span, "first set here");
        break;
      }
  }
}

}  // namespace sdfc
