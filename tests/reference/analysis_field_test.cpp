// The compiler's own field evaluator (analysis/field.h: grid pruning, the
// view checks) against this reference, which it shares no code with: every
// example, after every pass, and a scene per primitive and operator, at
// seeded points, agree to double rounding.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "analysis/field.h"
#include "driver/compile.h"
#include "evaluator.h"
#include "ir/op_info.h"
#include "scenes.h"

namespace sdfc::reference {
namespace {

void expect_fields_agree(const ir::Module& m, const std::string& label, double extent) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-extent, extent);
  double worst = 0;
  for (int i = 0; i < 400; ++i) {
    const ir::Vec3 p{u(rng), u(rng), u(rng)};
    const double expected = distance(m, p), got = analysis::field_distance(m, p);
    const double tolerance = 1e-9 * (1 + std::abs(expected) + extent);
    worst = std::max(worst, std::abs(got - expected));
    EXPECT_NEAR(got, expected, tolerance) << label << " at (" << p.x << ", " << p.y << ", " << p.z << ")";
  }
  EXPECT_LT(worst, 1e-9 * (1 + extent)) << label;
}

TEST(AnalysisField, EveryExampleAfterThePassesAgreesWithTheReference) {
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SDFC_SOURCE_DIR) + "/examples")) {
    if (entry.path().extension() != ".sdf") continue;
    for (bool optimize : {false, true}) {
      CompileOptions options;
      options.optimize = optimize;
      options.stop_after_glsl = true;
      CompileOutput out = compile_file(entry.path().string(), options);
      ASSERT_TRUE(out.ok && out.module) << out.diagnostics;
      const ir::Module bound = ir::bind_parameters(*out.module, ir::default_parameter_values(*out.module));
      expect_fields_agree(bound, fmt::format("{} at -O{}", entry.path().stem().string(), optimize ? "" : "0"), 6);
    }
  }
}

TEST(AnalysisField, EveryPrimitiveAndOperatorAgreesWithTheReference) {
  const char* scenes[] = {
      "sphere { radius 0.8 }", "box { size 1 0.6 1.4 }", "round_box { size 1 0.6 1.4; rounding 0.2 }",
      "box_frame { size 1.2; thickness 0.1 }", "torus { radius 1; tube 0.3 }", "capped_torus { radius 1; tube 0.2; angle 200 }",
      "link { length 0.5; radius 0.6; tube 0.15 }", "infinite_cylinder { radius 0.5 }", "cylinder { radius 0.6; height 1.2 }",
      "rounded_cylinder { radius 0.6; height 1.2; rounding 0.1 }", "cone { radius 0.7; height 1.3 }",
      "capped_cone { height 1; bottom_radius 0.7; top_radius 0.3 }", "round_cone { height 1.2; bottom_radius 0.5; top_radius 0.2 }", "plane { normal 0.3 1 0.2 }",
      "hex_prism { radius 0.6; height 0.8 }", "tri_prism { radius 0.6; height 0.8 }", "capsule { height 1; radius 0.4 }",
      "ellipsoid { size 2 1 1.4 }", "octahedron { size 1 }", "pyramid { size 1.2; height 1 }",
      "sphere { }\nbox { position 0.8 0 0; blend smooth 0.3 }", "sphere { }\nintersect box { position 0.5 0 0; blend smooth 0.2 }",
      "sphere { }\nsubtract box { position 0.8 0 0; blend smooth 0.2 }", "box { }\nbox { position 0.7 0.6 0; blend chamfer 0.2 }",
      "box { }\nbox { position 0.7 0.6 0; blend stairs 0.3 3 }", "box { }\nbox { position 0.7 0.6 0; blend columns 0.4 4 }",
      "box { }\nsubtract sphere { position 0.5 0.5 0; blend groove 0.1 0.15 }",
      "box { }\nsphere { position 0.5 0.5 0; blend tongue 0.1 0.15 }", "box { size 1; round 0.1 }",
      "sphere { onion 0.1 }", "torus { elongate 0.4 0 0.2 }", "sphere { displace 0.1 6 }", "box { size 0.4 2 0.4; twist 60 x }",
      "box { size 0.4 2 0.4; twist 60 }", "box { size 0.4 2 0.4; twist 60 z }", "box { size 3 0.2 0.2; bend 30 }",
      "sphere { radius 0.4; repeat 2 0 3 }", "sphere { radius 0.4; repeat 2 0 0; repeat_count 3 0 0 }",
      "group { mirror x z\n sphere { radius 0.4; position 1 0 1 } }", "box { size 0.3; position 1.5 0 0; repeat_polar 6 }",
      "box { size 0.3; position 0 1.5 0; repeat_polar 5 x }", "box { size 1 0.5 0.3; position 0.2 0.1 0; rotate 20 40 60; scale 1 2 0.5 }",
  };
  for (const char* text : scenes) expect_fields_agree(testing::scene(text), text, 3);
}

}  // namespace
}  // namespace sdfc::reference
