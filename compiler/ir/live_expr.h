// Live values: expressions over the scene's `param`s that stay in the shader.
// Constant subexpressions are folded when built, so an expression here always
// reads at least one parameter. Hash-consed like the SDF nodes: the same
// expression written twice is one id.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

namespace sdfc::ir {

struct Parameter;

// How an op is written, in the DSL and in GLSL alike.
enum class ExprForm : std::uint8_t {
  Leaf,    // Constant (value) and Parameter (the push constant at `slot`)
  Infix,   // (a + b)
  Prefix,  // (-a)
  Call,    // min(a, b): the function's DSL and GLSL name
};

// THE TABLE of live-expression ops: X(Op, arity, form, DSL spelling, GLSL
// spelling, the arguments as the arity message names them). The enum, the
// arities, the spellings and the DSL's function list are generated from it;
// the switches over ExprOp have no `default:`, so a new op fails to compile
// until each evaluator (value, interval, domain check) handles it. Every
// function has GLSL's meaning (mod is x - y floor(x / y)).
#define SDFC_EXPR_OPS(X)                                                  \
  X(Constant, 0, Leaf, "", "", "")                                        \
  X(Parameter, 0, Leaf, "", "", "")                                       \
  X(Add, 2, Infix, "+", "+", "")                                          \
  X(Sub, 2, Infix, "-", "-", "")                                          \
  X(Mul, 2, Infix, "*", "*", "")                                          \
  X(Div, 2, Infix, "/", "/", "")                                          \
  X(Neg, 1, Prefix, "-", "-", "")                                         \
  X(Min, 2, Call, "min", "min", "(a, b)")                                 \
  X(Max, 2, Call, "max", "max", "(a, b)")                                 \
  X(Abs, 1, Call, "abs", "abs", "(x)")                                    \
  X(Clamp, 3, Call, "clamp", "clamp", "(x, low, high)")                   \
  X(Sqrt, 1, Call, "sqrt", "sqrt", "(x)")                                 \
  X(Sin, 1, Call, "sin", "sin", "(radians)")                              \
  X(Cos, 1, Call, "cos", "cos", "(radians)")                              \
  X(Mix, 3, Call, "mix", "mix", "(a, b, t)")                              \
  X(Floor, 1, Call, "floor", "floor", "(x)")                              \
  X(Fract, 1, Call, "fract", "fract", "(x)")                              \
  X(Mod, 2, Call, "mod", "mod", "(x, period)")                            \
  X(Sign, 1, Call, "sign", "sign", "(x)")                                 \
  X(Step, 2, Call, "step", "step", "(edge, x)")                           \
  X(Smoothstep, 3, Call, "smoothstep", "smoothstep", "(edge0, edge1, x)") \
  X(Pow, 2, Call, "pow", "pow", "(base, exponent)")                       \
  X(Exp, 1, Call, "exp", "exp", "(x)")                                    \
  X(Atan2, 2, Call, "atan2", "atan", "(y, x)")

enum class ExprOp : std::uint8_t {
#define SDFC_EXPR_ENUM(op, arity, form, spelling, glsl, arguments) op,
  SDFC_EXPR_OPS(SDFC_EXPR_ENUM)
#undef SDFC_EXPR_ENUM
};

struct ExprOpInfo {
  ExprOp op;
  int arity;
  ExprForm form;
  const char* spelling;  // in the DSL
  const char* glsl;      // in the shader
  const char* arguments;
};
inline constexpr ExprOpInfo kExprOps[] = {
#define SDFC_EXPR_INFO(op, arity, form, spelling, glsl, arguments) {ExprOp::op, arity, ExprForm::form, spelling, glsl, arguments},
    SDFC_EXPR_OPS(SDFC_EXPR_INFO)
#undef SDFC_EXPR_INFO
};
constexpr const ExprOpInfo& expr_info(ExprOp op) { return kExprOps[static_cast<std::size_t>(op)]; }

// -1 where no expression stands: the value is a plain constant.
using ExprId = std::int32_t;
constexpr ExprId kNotLive = -1;

struct Expr {
  ExprOp op = ExprOp::Constant;
  double value = 0;
  std::int32_t slot = -1;
  std::array<ExprId, 3> args{kNotLive, kNotLive, kNotLive};
  friend bool operator==(const Expr&, const Expr&) = default;
};

constexpr int expr_arity(ExprOp op) { return expr_info(op).arity; }
// A live value expands (LiveExprs::expanded_size) to at most this many nodes:
// `let`s that square each other double it each time.
constexpr std::uint64_t kMaxExpandedLiveSize = 4096;
// The DSL and GLSL name of a function (min, sqrt, ...); "" for operators.
constexpr const char* expr_function_name(ExprOp op) { return expr_info(op).form == ExprForm::Call ? expr_info(op).spelling : ""; }

struct Interval {
  double low = 0, high = 0;
  bool contains(double v) const { return low <= v && v <= high; }
};

class LiveExprs {
 public:
  ExprId add(const Expr& e);
  const Expr& at(ExprId id) const { return exprs_[static_cast<std::size_t>(id)]; }
  // Nodes of the expression written out as a tree (shared subexpressions
  // counted at each use): what its GLSL text and descriptions cost.
  std::uint64_t expanded_size(ExprId id) const { return expanded_[static_cast<std::size_t>(id)]; }
  std::size_t size() const { return exprs_.size(); }
  friend bool operator==(const LiveExprs& a, const LiveExprs& b) { return a.exprs_ == b.exprs_; }

 private:
  struct Hash {
    std::size_t operator()(const Expr& e) const;
  };
  std::vector<Expr> exprs_;  // arguments precede users
  std::vector<std::uint64_t> expanded_;  // by id, saturating
  std::unordered_map<Expr, ExprId, Hash> interned_;  // lookup only, never iterated
};

// The value with the parameters at `values` (by slot), in double precision.
double evaluate(const LiveExprs& exprs, ExprId id, std::span<const double> values);
// Every value it can take while each parameter stays in its [min, max]
// (interval arithmetic: sound, possibly wider than the true range).
Interval range(const LiveExprs& exprs, ExprId id, std::span<const Parameter> parameters);
// Readable text, parameters by name: "0.5 * height".
std::string describe(const LiveExprs& exprs, ExprId id, std::span<const Parameter> parameters);
// The first parameter slot the expression reads (for diagnostics naming it).
std::int32_t first_parameter(const LiveExprs& exprs, ExprId id);

// A number during folding: a constant, or an expression of live parameters.
struct LiveValue {
  double constant = 0;
  ExprId expr = kNotLive;
  bool live() const { return expr != kNotLive; }
};

// Builds `op(args)`, folding it to a constant when every argument is one (and
// x + 0, x * 1 to x). The arguments' count must be expr_arity(op).
LiveValue fold(LiveExprs& exprs, ExprOp op, std::span<const LiveValue> args);
LiveValue parameter_value(LiveExprs& exprs, std::int32_t slot);
// factor × v, as a node field stores it (ir::Node::live).
LiveValue scaled(LiveExprs& exprs, const LiveValue& v, double factor);

}  // namespace sdfc::ir
