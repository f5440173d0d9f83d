// Expressions, lets and live expressions: parsing (whitespace separates
// values, a glued sign starts one), folding, the live remainder in the GLSL,
// interval ranges, and every new diagnostic.
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>

#include "ir/live_expr.h"
#include "ir/node_fields.h"
#include "scene_helpers.h"
#include "syntax/parser.h"

namespace sdfc {
namespace {

using test::errors_of;
using test::glsl_of;
using test::has;
using test::module_from;

ast::File parsed(const std::string& text) {
  SourceFile f("t.sdf", text);
  Diagnostics d;
  ast::File tree = parse(f, d);
  EXPECT_FALSE(d.has_errors()) << render_all(d, f);
  return tree;
}

// The radius the sphere of `sphere { radius EXPR }` gets.
double radius_of(const std::string& expr, const std::string& before = "") {
  ir::Module m = module_from(before + "sphere { radius " + expr + " }\n");
  for (const ir::Node& n : m.nodes())
    if (n.op == ir::Op::Sphere) return ir::sphere_radius(n);
  ADD_FAILURE() << "no sphere";
  return NAN;
}

TEST(ExpressionSyntax, WhitespaceSeparatesValuesAndAGluedSignStartsOne) {
  auto values = [](const std::string& v) { return parsed("sphere { position " + v + " }\n").blocks[0].properties[0].values; };
  EXPECT_EQ(values("0 -1 0").size(), 3u);
  EXPECT_EQ(values("0 h / 2 0").size(), 3u);
  EXPECT_EQ(values("0 h/2 0").size(), 3u);
  EXPECT_EQ(values("a -b c").size(), 3u);  // -b is a value of its own
  EXPECT_EQ(values("a - b c").size(), 2u);
  EXPECT_EQ(values("a-b c").size(), 2u);
  EXPECT_EQ(values("2*-1 (1 2 3) sin(x)").size(), 3u);
  EXPECT_EQ(values("0 h / 2 0")[1].kind, ast::Value::Kind::Expression);
  EXPECT_EQ(values("0 -1 0")[1].kind, ast::Value::Kind::Number);
}

TEST(ExpressionSyntax, LetsAndShapesAreTopLevelItems) {
  ast::File f = parsed("let a = 2\nlet v = 1 2 3\nshape p(h = 3, r) { sphere { } }\nsphere { }\n");
  ASSERT_EQ(f.lets.size(), 2u);
  EXPECT_EQ(f.lets[1].values.size(), 3u);
  ASSERT_EQ(f.shapes.size(), 1u);
  ASSERT_EQ(f.shapes[0].arguments.size(), 2u);
  EXPECT_EQ(f.shapes[0].arguments[0].default_values.size(), 1u);
  EXPECT_TRUE(f.shapes[0].arguments[1].default_values.empty());
  EXPECT_EQ(f.blocks.size(), 1u);
}

TEST(Expressions, FoldWithTheUsualPrecedence) {
  EXPECT_DOUBLE_EQ(radius_of("1 + 2 * 3"), 7);
  EXPECT_DOUBLE_EQ(radius_of("(1 + 2) * 3"), 9);
  EXPECT_DOUBLE_EQ(radius_of("10 / 4 / 5"), 0.5);  // left to right
  EXPECT_DOUBLE_EQ(radius_of("8 - 2 - 1"), 5);
  EXPECT_DOUBLE_EQ(radius_of("-2 * -3"), 6);
  EXPECT_DOUBLE_EQ(radius_of("--2"), 2);
  EXPECT_DOUBLE_EQ(radius_of("2 * x + 1", "let x = 1.5\n"), 4);
  EXPECT_DOUBLE_EQ(radius_of("y", "let x = 2\nlet y = x * x\n"), 4);
}

TEST(Expressions, FunctionsAndPi) {
  EXPECT_DOUBLE_EQ(radius_of("min(3, 2)"), 2);
  EXPECT_DOUBLE_EQ(radius_of("max(3, 2)"), 3);
  EXPECT_DOUBLE_EQ(radius_of("abs(-0.5)"), 0.5);
  EXPECT_DOUBLE_EQ(radius_of("clamp(5, 1, 2)"), 2);
  EXPECT_DOUBLE_EQ(radius_of("sqrt(2.25)"), 1.5);
  EXPECT_NEAR(radius_of("sin(pi / 6)"), 0.5, 1e-15);
  EXPECT_NEAR(radius_of("2 + cos(pi)"), 1, 1e-15) << "cos(pi) = -1";
  EXPECT_DOUBLE_EQ(radius_of("mix(1, 3, 0.25)"), 1.5);
  EXPECT_DOUBLE_EQ(radius_of("pi"), std::numbers::pi);
}

TEST(Expressions, VectorsAreComponentWise) {
  ir::Module m = module_from("let v = 1 2 3\nsphere { position v * 2 - (0 0 1) }\nbox { size (1 2 3) / 2 }\n");
  bool saw_offset = false, saw_box = false;
  for (const ir::Node& n : m.nodes()) {
    if (n.op == ir::Op::Transform) {
      EXPECT_EQ(ir::transform_offset(n), (ir::Vec3{-2, -4, -5}));
      saw_offset = true;
    }
    if (n.op == ir::Op::Box) {
      EXPECT_DOUBLE_EQ(ir::box_half_size(n).x, 0.25);
      EXPECT_DOUBLE_EQ(ir::box_half_size(n).z, 0.75);
      saw_box = true;
    }
  }
  EXPECT_TRUE(saw_offset && saw_box);
  // A vector let where three numbers go; one number broadcast where "1 or 3" is allowed.
  EXPECT_EQ(errors_of("let c = 1 0 0\nmaterial m { diffuse c * 0.5 }\nsphere { material m }\n").find("error"), std::string::npos);
}

TEST(Expressions, ConstantsLeaveNoTraceInTheShader) {
  const std::string glsl = glsl_of("let size = 2\nsphere { radius sqrt(size * size) / 4 + min(0.25, 1) }\n");
  EXPECT_FALSE(has(glsl, "sqrt(")) << "folded: the shader holds the number";
  EXPECT_FALSE(has(glsl, "pc.params"));
  EXPECT_TRUE(has(glsl, "0.75")) << glsl;
}

TEST(Expressions, LiveRemainderReadsThePushConstant) {
  const std::string scene = "param h { default 2; min 1; max 4 }\nlet k = 0.1 * 2\nsphere { radius k * h; position 0 h / 2 + 1 0 }\n";
  ir::Module m = module_from(scene);
  ASSERT_EQ(m.parameters.size(), 1u);
  int live_fields = 0;
  for (const ir::Node& n : m.nodes())
    for (ir::ExprId e : n.live) live_fields += e != ir::kNotLive;
  EXPECT_EQ(live_fields, 2) << "the radius and the y offset";
  const std::string glsl = glsl_of(scene);
  EXPECT_TRUE(has(glsl, "(0.2 * pc.params[0])")) << glsl;  // 0.1 * 2 folded, h left live
  EXPECT_TRUE(has(glsl, "pc.params[0] / 2.0")) << glsl;
}

// A rotated (or scaled) object's own live position: the offset after the
// matrix is an expression of the param, not the factor its params hold.
TEST(Expressions, ALivePositionUnderARotationStaysLive) {
  const std::string scene = "param h { default 0.5; min 0; max 1 }\nbox { size 1; position 0 h 0; rotate 0 0 90 }\n";
  for (const std::string& prefix : {std::string(), std::string("render { normals analytic }\n")})
    for (bool optimize : {true, false}) {
      const std::string glsl = glsl_of(prefix + scene, optimize);
      EXPECT_TRUE(has(glsl, "0.0, 0.0, 1.0) * ")) << "the rotation is a matrix\n" << glsl;
      EXPECT_TRUE(has(glsl, "+ vec3((-1.0 * pc.params[0]), 0.0, 0.0)")) << prefix << optimize << "\n" << glsl;
      EXPECT_FALSE(has(glsl, "+ vec3(1.0, 0.0, 0.0)")) << "the live field's factor, not a value";
    }
}

TEST(Expressions, SameExpressionIsOneLiveValue) {
  ir::Module m = module_from("param h { default 2; min 1; max 4 }\nsphere { radius h * 0.5 }\nbox { size h * 0.5 1 1; position 3 0 0 }\n");
  // h, 0.5 and h * 0.5: hash-consed, whichever property wrote it.
  EXPECT_EQ(m.exprs.size(), 3u);
}

TEST(LiveRange, IntervalArithmeticCoversEveryValue) {
  ir::Module m;
  m.parameters.push_back({"a", 0.5, -1, 2});
  const ir::LiveValue a = ir::parameter_value(m.exprs, 0);
  auto build = [&](ir::ExprOp op, std::vector<ir::LiveValue> args) { return ir::fold(m.exprs, op, args); };
  const ir::LiveValue square = build(ir::ExprOp::Mul, {a, a});
  const ir::LiveValue sine = build(ir::ExprOp::Sin, {build(ir::ExprOp::Mul, {a, {std::numbers::pi}})});
  const ir::LiveValue shifted = build(ir::ExprOp::Div, {{1}, build(ir::ExprOp::Add, {a, {3}})});
  for (const ir::LiveValue& v : {square, sine, shifted}) {
    const ir::Interval r = ir::range(m.exprs, v.expr, m.parameters);
    // Sampled over the parameter's range, every value lies inside.
    for (double x = -1; x <= 2; x += 1.0 / 64) {
      const double values[1] = {x};
      const double y = ir::evaluate(m.exprs, v.expr, values);
      EXPECT_GE(y, r.low - 1e-12) << ir::describe(m.exprs, v.expr, m.parameters) << " at " << x;
      EXPECT_LE(y, r.high + 1e-12) << ir::describe(m.exprs, v.expr, m.parameters) << " at " << x;
    }
  }
  // sin(pi a) for a in [-1, 2] reaches both peaks.
  const ir::Interval s = ir::range(m.exprs, sine.expr, m.parameters);
  EXPECT_DOUBLE_EQ(s.low, -1);
  EXPECT_DOUBLE_EQ(s.high, 1);
}

// Every op of the live-expression table (ir/live_expr.h), on boxes of argument
// ranges from a fixed generator: each value at sampled arguments lies in the
// interval the analyses use. A new op is covered as soon as it has a row.
TEST(LiveRange, EveryOpsIntervalHoldsItsValues) {
  std::uint64_t state = 12345;
  auto uniform = [&](double low, double high) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return low + (high - low) * static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  int ops_checked = 0;
  for (const ir::ExprOpInfo& info : ir::kExprOps) {
    if (info.form == ir::ExprForm::Leaf) continue;
    ++ops_checked;
    std::size_t values_checked = 0;
    for (int box = 0; box < 200; ++box) {
      ir::Module m;
      std::vector<ir::LiveValue> args;
      for (int k = 0; k < info.arity; ++k) {
        // Mostly wide boxes; a quarter of them points (a fixed period, fixed edges).
        const double a = uniform(-4, 4), b = box % 4 == 0 ? a : uniform(-4, 4);
        m.parameters.push_back({fmt::format("p{}", k), a, std::min(a, b), std::max(a, b)});
        args.push_back(ir::parameter_value(m.exprs, k));
      }
      const ir::LiveValue v = ir::fold(m.exprs, info.op, args);
      ASSERT_TRUE(v.live()) << info.spelling;
      const ir::Interval r = ir::range(m.exprs, v.expr, m.parameters);
      for (int sample = 0; sample < 40; ++sample) {
        std::vector<double> x;
        for (const ir::Parameter& p : m.parameters) x.push_back(sample == 0 ? p.min : sample == 1 ? p.max : uniform(p.min, p.max));
        const double y = ir::evaluate(m.exprs, v.expr, x);
        if (!std::isfinite(y)) continue;  // outside the op's domain: refused where it is written
        ++values_checked;
        const double slack = 1e-12 * (1 + std::abs(y));
        ASSERT_TRUE(y >= r.low - slack && y <= r.high + slack)
            << info.spelling << " = " << y << " outside [" << r.low << ", " << r.high << "] at "
            << ir::describe(m.exprs, v.expr, m.parameters) << " with " << fmt::format("{}", fmt::join(x, ", "));
      }
    }
    EXPECT_GT(values_checked, 1000u) << info.spelling << ": too few samples inside its domain";
  }
  EXPECT_EQ(ops_checked, static_cast<int>(std::size(ir::kExprOps)) - 2);  // all but the two leaves
}

struct BadExpression {
  const char* source;
  const char* message;
};

TEST(ExpressionDiagnostics, EachNamesTheProblemAtItsPlace) {
  const BadExpression cases[] = {
      {"let height = 2\nsphere { radius hieght }", "test.sdf:2:17: error: 'radius' expects a number, found the unknown name 'hieght'; did you mean 'height'?"},
      {"let height = 2\nsphere { radius 1 + hieght }", "test.sdf:2:21: error: unknown name 'hieght'; did you mean 'height'?"},
      {"sphere { radius sine(1) }", "test.sdf:1:17: error: unknown function 'sine'; did you mean 'sin'?"},
      {"sphere { radius clamp(1, 2) }", "'clamp' takes 3 arguments (x, low, high), but 2 were given"},
      {"sphere { radius (1 2 3) }", "'radius' takes one number, but this is a vector"},
      {"sphere { radius 1 / (2 - 2) }", "test.sdf:1:21: error: division by zero"},
      {"sphere { radius sqrt(-4) }", "square root of a negative number (-4)"},
      {"param r { default 1; min 0; max 2 }\nsphere { radius 1 / r }", "division by 'r', which is 0 for some values of parameter 'r' (it ranges over [0, 2])"},
      {"param r { default 1; min 0; max 2 }\nsphere { radius sqrt(r - 1) }", "square root of '(r - 1)', which is negative for some values of parameter 'r'"},
      {"param r { default 1; min 0.5; max 2 }\nsphere { radius r - 1 }", "'(r - 1)' can take values in [-0.5, 1] as parameter 'r' varies, which 'radius' does not allow"},
      {"param r { default 1; min 0.5; max 2 }\nsphere { rotate 0 r * 10 0 }", "parameter 'r' cannot drive 'rotate': this value is baked into the shader"},
      {"let a = 1\nlet a = 2\nsphere { }", "test.sdf:2:5: error: 'a' is already defined"},
      {"let pi = 3\nsphere { }", "'pi' is a built-in name; choose another name for this let"},
      {"let a = b\nlet b = 1\nsphere { }", "test.sdf:1:9: error: unknown name 'b'"},
      {"let v = 1 2\nsphere { }", "'let v' is 2 numbers; a let is one number or a vector of three"},
      {"sphere { let a = 1 }", "'let' is allowed only at the top level of a file"},
      {"sphere { radius (1 + 2 }", "expected a value or ')', found '}'"},
      {"sphere { radius sin }", "'sin' is a function: call it as 'sin(...)'"},
      {"sphere { radius 1e20 * 1e20 }", "'radius' value 1e+40 is too large"},
      {"sphere { radius 1 + mod(2, 0) }", "'mod' by zero"},
      {"param r { default 1; min 0; max 2 }\nsphere { radius 1 + mod(2, r) }", "'mod' by 'r', which is 0 for some values of parameter 'r'"},
      {"sphere { radius pow(-2, 0.5) }", "'pow' of a negative base (-2)"},
      {"param r { default 1; min 0; max 2 }\nsphere { radius 1 + pow(r, -1) }", "'pow' of a base that may be 0 with an exponent that may be 0 or less"},
      {"sphere { radius exp(100) }", "'exp' beyond a 32-bit float"},
      {"param r { default 1; min -1; max 1 }\nsphere { radius 4 + atan2(r, r) }", "'atan2' of y and x that may both be 0"},
      {"sphere { radius 0.5 + smoothstep(1, 1, 0.5) }", "'smoothstep' needs edge0 below edge1"},
      {"sphere { position 0 time 0 }", "test.sdf:1:21: error: 'time' needs an 'animation' block"},
      {"sphere { position 0 frame 0 }", "'frame' needs an 'animation' block"},
      {"let time = 2\nsphere { }", "'time' is a built-in name"},
      {"animation { duration 1 }\nsphere { radius 0.75 - time }", "'(0.75 - time)' can take values in [-0.25, 0.75] as parameter 'time' varies"},
      {"animation { fps 30 }\nsphere { }", "'animation' needs a 'duration' in seconds"},
      {"animation { duration 0 }\nsphere { }", "'duration'"},
      {"animation { duration 1; fps 0 }\nsphere { }", "'fps'"},
      {"animation { duration 1 }\nanimation { duration 2 }\nsphere { }", "test.sdf:2:1: error: a second 'animation' block"},
      {"animation a { duration 1 }\nsphere { }", "'animation' takes no name"},
  };
  for (const BadExpression& c : cases) {
    const std::string text = errors_of(c.source);
    EXPECT_TRUE(has(text, c.message)) << "source:\n" << c.source << "\ngot:\n" << text;
  }
}

TEST(ExpressionDiagnostics, AllErrorsOfARunInSourceOrder) {
  const std::string text = errors_of("sphere { radius 1 / 0 }\nbox { size sqrt(-1) }\ntorus { radius nope }\n");
  EXPECT_TRUE(has(text, "3 errors generated.")) << text;
  EXPECT_LT(text.find("test.sdf:1:"), text.find("test.sdf:2:"));
  EXPECT_LT(text.find("test.sdf:2:"), text.find("test.sdf:3:"));
}

}  // namespace
}  // namespace sdfc

namespace sdfc {
namespace {

TEST(Expressions, ASmoothBlendRadiusMayBeLiveAboveZero) {
  const std::string glsl = test::glsl_of("param k { default 0.3; min 0.1; max 0.6 }\nsphere { }\nbox { position 1 0 0; blend smooth k * 0.5 }\n");
  EXPECT_TRUE(test::has(glsl, "smooth_min(")) << glsl;
  EXPECT_TRUE(test::has(glsl, "(pc.params[0] * 0.5)")) << glsl;
  EXPECT_TRUE(test::has(test::errors_of("param k { default 0.3; min 0; max 0.6 }\nsphere { }\nbox { blend smooth k }\n"),
                        "a live blend radius must be greater than 0 over its whole range (it can be 0)"));
  EXPECT_TRUE(test::has(test::errors_of("param k { default 0.3; min 0.1; max 0.6 }\nsphere { }\nbox { blend chamfer k }\n"),
                        "parameter 'k' cannot drive 'blend chamfer radius'"));
}

}  // namespace
}  // namespace sdfc

#include "analysis/bounds.h"

namespace sdfc {
namespace {

// The bounding sphere of a live, scaled translation holds the shape at every
// value in range: sampled positions of the sphere lie inside it.
TEST(LiveBounds, HoldForEveryValueInRange) {
  const ir::Module m = test::module_from(
      "param x { default 0; min -2; max 3 }\nparam r { default 0.5; min 0.2; max 0.9 }\n"
      "sphere { radius r / 2; scale 2; rotate 0 40 0; position x 1 -x / 2 }\n");
  const std::vector<analysis::BoundingSphere> spheres = analysis::bounding_spheres(m);
  const analysis::BoundingSphere& root = spheres[m.root.index];
  ASSERT_TRUE(root.bounded());
  for (double x = -2; x <= 3; x += 0.25)
    for (double r : {0.2, 0.9}) {
      const ir::Module bound = ir::bind_parameters(m, {x, r});
      const analysis::BoundingSphere exact = analysis::bounding_spheres(bound)[bound.root.index];
      const double gap = std::sqrt(std::pow(exact.center.x - root.center.x, 2) + std::pow(exact.center.y - root.center.y, 2) +
                                   std::pow(exact.center.z - root.center.z, 2));
      EXPECT_LE(gap + exact.radius, root.radius * (1 + 1e-12)) << "x=" << x << " r=" << r;
    }
}

}  // namespace
}  // namespace sdfc
