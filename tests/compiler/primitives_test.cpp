// The primitive catalogue through the front end and the code generator: each
// keyword lowers to its op with verified defaults, the DSL's full sizes and
// degrees become the formulas' parameters, degenerate shapes are errors, and a
// scene's shader holds its own primitives' functions only. (The formulas
// themselves: tests/reference/primitive_catalogue_test.cpp.)
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "driver/compile.h"
#include "ir/op_info.h"
#include "ir/printer.h"
#include "ir/verifier.h"
#include "lower/primitives.h"
#include "scene_helpers.h"

namespace sdfc {
namespace {

using test::errors_of;
using test::module_from;

ir::Node root_of(const std::string& source) {
  ir::Module m = module_from(source);
  return m.root.valid() ? m.node(m.root) : ir::Node{};
}

TEST(Primitives, EveryPrimitiveOpHasAKeywordThatLowersWithVerifiedDefaults) {
  std::size_t primitive_ops = 0;
  for (const ir::OpInfo& info : ir::all_ops()) primitive_ops += ir::is_primitive(info.op);
  ASSERT_EQ(primitive_keywords().size(), primitive_ops);
  for (const std::string& keyword : primitive_keywords()) {
    SCOPED_TRACE(keyword);
    ir::Module m = module_from(keyword + " { }");
    ASSERT_TRUE(m.root.valid());
    EXPECT_EQ(ir::op_name(m.node(m.root).op), keyword);
    std::vector<std::string> problems = ir::verify(m);
    EXPECT_TRUE(problems.empty()) << problems.front();
  }
}

TEST(Primitives, FullSizesAndDegreesBecomeTheFormulasParameters) {
  auto params = [](const std::string& source, std::initializer_list<double> want) {
    ir::Node n = root_of(source);
    int i = 0;
    for (double w : want) EXPECT_NEAR(n.params[i++], w, 1e-15) << source << ", parameter " << i - 1;
    for (; i < ir::kMaxParams; ++i) EXPECT_EQ(n.params[i], 0) << source << ", parameter " << i;
  };
  params("round_box { size 2 1 4; rounding 0.25 }", {1, 0.5, 2, 0.25});
  params("round_box { size 0.2 }", {0.1, 0.1, 0.1, 0.02});  // the default rounding scales with the box
  params("box_frame { size 2; thickness 0.2 }", {1, 1, 1, 0.1});
  params("capped_torus { radius 2; tube 0.5; angle 180 }", {2, 0.5, 1, std::cos(std::numbers::pi / 2)});
  params("capped_torus { radius 0.4 }", {0.4, 0.1, std::sin(3 * std::numbers::pi / 4), std::cos(3 * std::numbers::pi / 4)});
  params("link { length 2; radius 1; tube 0.5 }", {1, 1, 0.5});
  params("infinite_cylinder { radius 3 }", {3});
  params("cylinder { radius 0.3; height 2 }", {0.3, 1});
  params("rounded_cylinder { radius 1; height 3; rounding 0.25 }", {0.75, 1.25, 0.25});
  params("cone { radius 2; height 3 }", {2, 3});
  params("capped_cone { height 2; bottom_radius 1; top_radius 0 }", {1, 1, 0});
  params("round_cone { height 2; bottom_radius 0.5; top_radius 0.5 }", {0.5, 0.5, -0.5, 1, 1, 0});
  params("hex_prism { radius 2; height 4 }", {std::sqrt(3.0), 2});
  params("tri_prism { radius 2; height 4 }", {1, 2});
  params("capsule { height 2; radius 0.5 }", {0.5, 0.5});
  params("capsule { height 1; radius 0.5 }", {0, 0.5});  // a sphere
  params("ellipsoid { size 2 4 6 }", {1, 2, 3});
  params("ellipsoid { size 2 }", {1, 1, 1});
  params("octahedron { size 3 }", {1.5});
  params("pyramid { size 2; height 3 }", {2, 1.5});
}

TEST(Primitives, IrTextNamesTheParameters) {
  std::string text = ir::print(module_from("capped_cone { height 2; bottom_radius 1; top_radius 0.5 }"));
  EXPECT_NE(text.find("capped_cone half_height 1 bottom_radius 1 top_radius 0.5 material #0"), std::string::npos) << text;
}

TEST(Primitives, DegenerateShapesAreErrors) {
  struct Case {
    const char* source;
    const char* message;
  };
  const Case cases[] = {
      {"round_box { size 1 0.4 1; rounding 0.3 }", "'rounding' must be in [0, 0.2] (got 0.3)"},
      {"round_box { rounding -0.1 }", "'rounding' must be in [0, 0.5] (got -0.1)"},
      {"box_frame { size 1 2 2; thickness 0.5 }", "'thickness' must be in (0, 0.5) (got 0.5)"},
      {"box_frame { thickness 0 }", "'thickness' must be in (0, 0.5) (got 0)"},
      {"capped_torus { angle 0 }", "'angle' must be in (0, 360] (got 0)"},
      {"capped_torus { angle 361 }", "'angle' must be in (0, 360] (got 361)"},
      {"capped_torus { radius 1; tube 1 }", "'tube' must be in (0, 1) (got 1)"},
      {"link { radius 0.4; tube 0.5 }", "'tube' must be in (0, 0.4) (got 0.5)"},
      {"link { length -1 }", "'length' must not be negative (got -1)"},
      {"infinite_cylinder { radius 0 }", "'radius' must be greater than 0 (got 0)"},
      {"cylinder { height -2 }", "'height' must be greater than 0 (got -2)"},
      {"rounded_cylinder { radius 0.3; height 1; rounding 0.4 }", "'rounding' must be in [0, 0.3] (got 0.4)"},
      {"rounded_cylinder { radius 1; height 0.5; rounding 0.3 }", "'rounding' must be in [0, 0.25] (got 0.3)"},
      {"cone { radius 0 }", "'radius' must be greater than 0 (got 0)"},
      {"capped_cone { bottom_radius 0; top_radius 0 }", "'top_radius' must be greater than 0 (got 0)"},
      {"capped_cone { bottom_radius -1 }", "'bottom_radius' must not be negative (got -1)"},
      {"round_cone { height 1; bottom_radius 0.5 }", "'bottom_radius' must be in (0, 0.5) (got 0.5)"},
      {"round_cone { height 2; top_radius 0 }", "'top_radius' must be in (0, 1) (got 0)"},
      {"hex_prism { radius -1 }", "'radius' must be greater than 0 (got -1)"},
      {"tri_prism { height 0 }", "'height' must be greater than 0 (got 0)"},
      {"capsule { height 1; radius 0.6 }", "'radius' must be in (0, 0.5] (got 0.6)"},
      {"ellipsoid { size 1 0 1 }", "'size' must be greater than 0 (got 0)"},
      {"octahedron { size 0 }", "'size' must be greater than 0 (got 0)"},
      {"pyramid { height -1 }", "'height' must be greater than 0 (got -1)"},
  };
  for (const Case& c : cases) {
    std::string text = errors_of(c.source);
    EXPECT_NE(text.find(std::string("error: ") + c.message), std::string::npos) << "source: " << c.source << "\ngot:\n" << text;
    EXPECT_FALSE(test::lower_text(c.source).module.has_value()) << c.source;
  }
}

TEST(Primitives, ShaderHoldsOnlyTheScenesPrimitive) {
  CompileOptions options;
  options.stop_after_glsl = true;
  for (const std::string& keyword : primitive_keywords()) {
    SCOPED_TRACE(keyword);
    CompileOutput out = compile_source("t.sdf", keyword + " { }", options);
    ASSERT_TRUE(out.ok) << out.diagnostics;
    EXPECT_NE(out.glsl.find("float sd_" + keyword + "("), std::string::npos);
    for (const std::string& other : primitive_keywords()) {
      if (other == keyword) continue;
      EXPECT_EQ(out.glsl.find("sd_" + other + "("), std::string::npos) << other;
    }
  }
}

}  // namespace
}  // namespace sdfc
