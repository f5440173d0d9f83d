#include "ir/live_expr.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "ir/ir.h"

namespace sdfc::ir {

static_assert([] {
  for (std::size_t i = 0; i < std::size(kExprOps); ++i)
    if (static_cast<std::size_t>(kExprOps[i].op) != i) return false;
  return true;
}(), "kExprOps is in enum order");

std::size_t LiveExprs::Hash::operator()(const Expr& e) const {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
  mix(static_cast<std::uint64_t>(e.op));
  mix(std::bit_cast<std::uint64_t>(e.value));
  mix(static_cast<std::uint64_t>(e.slot + 1));
  for (ExprId a : e.args) mix(static_cast<std::uint64_t>(a + 1));
  return static_cast<std::size_t>(h);
}

ExprId LiveExprs::add(const Expr& e) {
  Expr canonical = e;
  if (canonical.value == 0.0) canonical.value = 0.0;  // -0 and 0 alike
  if (auto it = interned_.find(canonical); it != interned_.end()) return it->second;
  ExprId id = static_cast<ExprId>(exprs_.size());
  std::uint64_t size = 1;
  for (int k = 0; k < expr_arity(canonical.op); ++k) size = std::min<std::uint64_t>(size + expanded_size(canonical.args[k]), 1ull << 62);
  exprs_.push_back(canonical);
  expanded_.push_back(size);
  interned_.emplace(canonical, id);
  return id;
}

namespace {

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

double apply(ExprOp op, const double* a) {
  switch (op) {
    case ExprOp::Add: return a[0] + a[1];
    case ExprOp::Sub: return a[0] - a[1];
    case ExprOp::Mul: return a[0] * a[1];
    case ExprOp::Div: return a[0] / a[1];
    case ExprOp::Neg: return -a[0];
    case ExprOp::Min: return std::min(a[0], a[1]);
    case ExprOp::Max: return std::max(a[0], a[1]);
    case ExprOp::Abs: return std::abs(a[0]);
    case ExprOp::Clamp: return std::min(std::max(a[0], a[1]), a[2]);
    case ExprOp::Sqrt: return std::sqrt(a[0]);
    case ExprOp::Sin: return std::sin(a[0]);
    case ExprOp::Cos: return std::cos(a[0]);
    case ExprOp::Mix: return a[0] + (a[1] - a[0]) * a[2];
    case ExprOp::Floor: return std::floor(a[0]);
    case ExprOp::Fract: return a[0] - std::floor(a[0]);
    case ExprOp::Mod: return a[0] - a[1] * std::floor(a[0] / a[1]);
    case ExprOp::Sign: return a[0] > 0 ? 1 : a[0] < 0 ? -1 : 0;
    case ExprOp::Step: return a[1] < a[0] ? 0 : 1;
    case ExprOp::Smoothstep: return smoothstep(a[0], a[1], a[2]);
    case ExprOp::Pow: return std::pow(a[0], a[1]);
    case ExprOp::Exp: return std::exp(a[0]);
    case ExprOp::Atan2: return std::atan2(a[0], a[1]);
    case ExprOp::Constant:
    case ExprOp::Parameter: break;  // leaves: their callers read them
  }
  return NAN;
}

Interval hull(std::initializer_list<double> v) { return {std::min(v), std::max(v)}; }

// sin over [x.low, x.high]: its ends, and ±1 where a peak lies inside.
Interval sine_range(Interval x) {
  if (!(x.high - x.low < 2 * std::numbers::pi)) return {-1, 1};
  Interval r = hull({std::sin(x.low), std::sin(x.high)});
  const double pi = std::numbers::pi;
  for (double k = std::ceil((x.low - pi / 2) / pi); k * pi + pi / 2 <= x.high; ++k) {
    double peak = std::fmod(std::abs(k), 2) == 0 ? 1 : -1;
    r.low = std::min(r.low, peak), r.high = std::max(r.high, peak);
  }
  return r;
}

// mod(x, y) = x - y floor(x / y): within [0, y) for y > 0, (y, 0] for y < 0;
// a fixed period that x does not cross a multiple of shifts x's interval.
Interval modulo_range(Interval x, Interval y) {
  if (y.low == y.high && y.low != 0) {
    const double k = std::floor(x.low / y.low);
    if (std::floor(x.high / y.low) == k) {
      Interval r{x.low - k * y.low, x.high - k * y.low};
      return r.low <= r.high ? r : Interval{r.high, r.low};
    }
  }
  if (y.low > 0) return {0, y.high};
  if (y.high < 0) return {y.low, 0};
  return {-INFINITY, INFINITY};  // a period that may be 0 (refused where it is written)
}

// atan2(y, x) over a box without the origin: the angle is continuous unless
// the box meets the negative x axis (the branch cut at ±pi); elsewhere a
// convex region's extreme angles, seen from outside it, are at its corners.
Interval angle_range(Interval y, Interval x) {
  const double pi = std::numbers::pi;
  if (x.low < 0 && y.low <= 0 && y.high >= 0) return {-pi, pi};
  return hull({std::atan2(y.low, x.low), std::atan2(y.low, x.high), std::atan2(y.high, x.low), std::atan2(y.high, x.high)});
}

Interval apply(ExprOp op, const Interval* a) {
  switch (op) {
    case ExprOp::Add: return {a[0].low + a[1].low, a[0].high + a[1].high};
    case ExprOp::Sub: return {a[0].low - a[1].high, a[0].high - a[1].low};
    case ExprOp::Mul:
      return hull({a[0].low * a[1].low, a[0].low * a[1].high, a[0].high * a[1].low, a[0].high * a[1].high});
    case ExprOp::Div:
      if (a[1].contains(0)) return {-INFINITY, INFINITY};
      return hull({a[0].low / a[1].low, a[0].low / a[1].high, a[0].high / a[1].low, a[0].high / a[1].high});
    case ExprOp::Neg: return {-a[0].high, -a[0].low};
    case ExprOp::Min: return {std::min(a[0].low, a[1].low), std::min(a[0].high, a[1].high)};
    case ExprOp::Max: return {std::max(a[0].low, a[1].low), std::max(a[0].high, a[1].high)};
    case ExprOp::Abs:
      if (a[0].contains(0)) return {0, std::max(-a[0].low, a[0].high)};
      return hull({std::abs(a[0].low), std::abs(a[0].high)});
    case ExprOp::Clamp:
      return {std::min(std::max(a[0].low, a[1].low), a[2].low), std::min(std::max(a[0].high, a[1].high), a[2].high)};
    case ExprOp::Sqrt: return {std::sqrt(std::max(a[0].low, 0.0)), std::sqrt(std::max(a[0].high, 0.0))};
    case ExprOp::Sin: return sine_range(a[0]);
    case ExprOp::Cos: return sine_range({a[0].low + std::numbers::pi / 2, a[0].high + std::numbers::pi / 2});
    case ExprOp::Mix: {
      Interval span{a[1].low - a[0].high, a[1].high - a[0].low};
      Interval t = hull({span.low * a[2].low, span.low * a[2].high, span.high * a[2].low, span.high * a[2].high});
      return {a[0].low + t.low, a[0].high + t.high};
    }
    case ExprOp::Floor: return {std::floor(a[0].low), std::floor(a[0].high)};
    case ExprOp::Fract: {
      const double whole = std::floor(a[0].low);
      if (std::floor(a[0].high) != whole) return {0, 1};
      return {a[0].low - whole, a[0].high - whole};
    }
    case ExprOp::Mod: return modulo_range(a[0], a[1]);
    case ExprOp::Sign: return {a[0].low > 0 ? 1.0 : a[0].low < 0 ? -1.0 : 0.0, a[0].high > 0 ? 1.0 : a[0].high < 0 ? -1.0 : 0.0};
    case ExprOp::Step:
      if (a[1].low >= a[0].high) return {1, 1};
      if (a[1].high < a[0].low) return {0, 0};
      return {0, 1};
    case ExprOp::Smoothstep:
      // Rising in x for fixed edges; with moving edges, anywhere in [0, 1].
      if (a[0].low != a[0].high || a[1].low != a[1].high) return {0, 1};
      return {smoothstep(a[0].low, a[1].low, a[2].low), smoothstep(a[0].low, a[1].low, a[2].high)};
    case ExprOp::Pow:
      // For base >= 0 (a negative base is refused where it is written),
      // base^e = exp(e ln base), and e ln base is bilinear in (e, ln base):
      // its extremes are at the box's corners.
      if (a[0].low < 0) return {-INFINITY, INFINITY};
      return hull({std::pow(a[0].low, a[1].low), std::pow(a[0].low, a[1].high), std::pow(a[0].high, a[1].low),
                   std::pow(a[0].high, a[1].high)});
    case ExprOp::Exp: return {std::exp(a[0].low), std::exp(a[0].high)};
    case ExprOp::Atan2: return angle_range(a[0], a[1]);
    case ExprOp::Constant:
    case ExprOp::Parameter: break;  // leaves: their callers read them
  }
  return {-INFINITY, INFINITY};
}

}  // namespace

// Arguments precede users in the arena, so one forward sweep up to `id` evaluates it.
double evaluate(const LiveExprs& exprs, ExprId id, std::span<const double> values) {
  std::vector<double> v(static_cast<std::size_t>(id) + 1);
  for (ExprId i = 0; i <= id; ++i) {
    const Expr& e = exprs.at(i);
    if (e.op == ExprOp::Constant) v[i] = e.value;
    else if (e.op == ExprOp::Parameter) v[i] = values[static_cast<std::size_t>(e.slot)];
    else {
      double a[3] = {};
      for (int k = 0; k < expr_arity(e.op); ++k) a[k] = v[static_cast<std::size_t>(e.args[k])];
      v[i] = apply(e.op, a);
    }
  }
  return v[static_cast<std::size_t>(id)];
}

Interval range(const LiveExprs& exprs, ExprId id, std::span<const Parameter> parameters) {
  std::vector<Interval> v(static_cast<std::size_t>(id) + 1);
  for (ExprId i = 0; i <= id; ++i) {
    const Expr& e = exprs.at(i);
    if (e.op == ExprOp::Constant) v[i] = {e.value, e.value};
    else if (e.op == ExprOp::Parameter) v[i] = {parameters[e.slot].min, parameters[e.slot].max};
    else {
      Interval a[3] = {};
      for (int k = 0; k < expr_arity(e.op); ++k) a[k] = v[static_cast<std::size_t>(e.args[k])];
      v[i] = apply(e.op, a);
    }
  }
  return v[static_cast<std::size_t>(id)];
}

std::string describe(const LiveExprs& exprs, ExprId id, std::span<const Parameter> parameters) {
  const Expr& e = exprs.at(id);
  auto arg = [&](int k) { return describe(exprs, e.args[k], parameters); };
  const ExprOpInfo& info = expr_info(e.op);
  switch (info.form) {
    case ExprForm::Leaf:
      if (e.op == ExprOp::Constant) return fmt::format("{}", e.value);
      return static_cast<std::size_t>(e.slot) < parameters.size() ? parameters[e.slot].name : fmt::format("param#{}", e.slot);
    case ExprForm::Infix: return fmt::format("({} {} {})", arg(0), info.spelling, arg(1));
    case ExprForm::Prefix: return fmt::format("{}({})", info.spelling, arg(0));
    case ExprForm::Call: {
      std::string out = fmt::format("{}(", info.spelling);
      for (int k = 0; k < info.arity; ++k) out += (k ? ", " : "") + arg(k);
      return out + ")";
    }
  }
  return "";
}

std::int32_t first_parameter(const LiveExprs& exprs, ExprId id) {
  const Expr& e = exprs.at(id);
  if (e.op == ExprOp::Parameter) return e.slot;
  for (int k = 0; k < expr_arity(e.op); ++k)
    if (std::int32_t s = first_parameter(exprs, e.args[k]); s >= 0) return s;
  return -1;
}

LiveValue fold(LiveExprs& exprs, ExprOp op, std::span<const LiveValue> args) {
  bool constant = std::all_of(args.begin(), args.end(), [](const LiveValue& a) { return !a.live(); });
  if (constant) {
    double a[3] = {};
    for (std::size_t k = 0; k < args.size(); ++k) a[k] = args[k].constant;
    return {apply(op, a)};
  }
  // The identities that leave the other side as it is.
  auto is = [&](std::size_t k, double c) { return !args[k].live() && args[k].constant == c; };
  if ((op == ExprOp::Add && is(1, 0)) || (op == ExprOp::Sub && is(1, 0)) || (op == ExprOp::Mul && is(1, 1)) ||
      (op == ExprOp::Div && is(1, 1)))
    return args[0];
  if ((op == ExprOp::Add && is(0, 0)) || (op == ExprOp::Mul && is(0, 1))) return args[1];
  // Live values are finite over their ranges (the lowering checks divisions
  // and roots), so a product with 0 is 0.
  if (op == ExprOp::Mul && (is(0, 0) || is(1, 0))) return {0};
  if (op == ExprOp::Sub && is(0, 0)) {
    const LiveValue negated[1] = {args[1]};
    return fold(exprs, ExprOp::Neg, negated);
  }
  Expr e;
  e.op = op;
  for (std::size_t k = 0; k < args.size(); ++k)
    e.args[k] = args[k].live() ? args[k].expr : exprs.add(Expr{ExprOp::Constant, args[k].constant});
  return {0, exprs.add(e)};
}

LiveValue parameter_value(LiveExprs& exprs, std::int32_t slot) {
  Expr e;
  e.op = ExprOp::Parameter;
  e.slot = slot;
  return {0, exprs.add(e)};
}

LiveValue scaled(LiveExprs& exprs, const LiveValue& v, double factor) {
  const LiveValue args[2] = {v, {factor}};
  return fold(exprs, ExprOp::Mul, args);
}

}  // namespace sdfc::ir
