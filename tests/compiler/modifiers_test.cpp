// Blends, alterations, distortions and repetition: lowering, checks, the
// zero-blend pass and what the code generator emits for them.
#include <gtest/gtest.h>

#include "driver/compile.h"
#include "ir/node_fields.h"
#include "ir/verifier.h"
#include "passes/zero_blends.h"
#include "scene_helpers.h"

namespace sdfc {
namespace {

using test::glsl_of;
using test::has;

using test::errors_of;
using test::module_from;



TEST(Modifiers, BlendsLowerToTheirOperators) {
  struct Case { const char* source; ir::Op op; double p0; };
  const Case cases[] = {
      {"sphere { }\nbox { blend smooth 0.5 }", ir::Op::SmoothUnion, 0.5},
      {"sphere { }\nintersect box { blend smooth 0.25 }", ir::Op::SmoothIntersect, 0.25},
      {"sphere { }\nsubtract box { blend smooth 0.125 }", ir::Op::SmoothSubtract, 0.125},
      {"sphere { }\nbox { blend chamfer 0.2 }", ir::Op::ChamferUnion, 0.2},
      {"sphere { }\nbox { blend stairs 0.3 4 }", ir::Op::StairsUnion, 0.3},
      {"sphere { }\nbox { blend columns 0.4 3 }", ir::Op::ColumnsUnion, 0.4},
      {"sphere { }\nsubtract box { blend groove 0.1 0.3 }", ir::Op::GrooveSubtract, 0.1},
      {"sphere { }\nbox { blend tongue 0.2 0.3 }", ir::Op::TongueUnion, 0.2},
  };
  for (const Case& c : cases) {
    ir::Module m = module_from(c.source);
    EXPECT_TRUE(ir::verify(m).empty()) << c.source;
    EXPECT_EQ(m.node(m.root).op, c.op) << c.source;
    EXPECT_EQ(m.node(m.root).params[ir::kBlendK], c.p0) << c.source;
  }
  EXPECT_EQ(module_from("sphere { }\nbox { blend stairs 0.3 4 }").node(ir::NodeId{2}).params[ir::kStepsCount], 4.0);
  EXPECT_EQ(module_from("sphere { }\nbox { blend columns 0.4 3 }").node(ir::NodeId{2}).params[ir::kStepsCount], 3.0);
  // Groove and tongue widths are full widths; the IR keeps the half the formula takes.
  EXPECT_EQ(module_from("sphere { }\nsubtract box { blend groove 0.1 0.3 }").node(ir::NodeId{2}).params[ir::at(ir::Op::GrooveSubtract, "half_width")],
            0.15);
  EXPECT_EQ(module_from("sphere { }\nbox { blend tongue 0.2 0.5 }").node(ir::NodeId{2}).params[ir::at(ir::Op::TongueUnion, "half_width")], 0.25);
}

TEST(Modifiers, ModifiersWrapInsideTheTransformInTheDocumentedOrder) {
  ir::Module m = module_from(
      "sphere { position 1 0 0; elongate 1 0 0; round 0.1; onion 0.2 0.05; bend 10; twist 20; displace 0.1 3; repeat 4 0 0; "
      "mirror z }");
  std::vector<ir::Op> chain;
  for (ir::NodeId id = m.root; ir::operand_count(m.node(id).op) == 1; id = m.node(id).operands[0]) chain.push_back(m.node(id).op);
  std::vector<ir::Op> want = {ir::Op::Transform, ir::Op::Mirror, ir::Op::Repeat, ir::Op::Displace, ir::Op::Twist,
                              ir::Op::Bend,      ir::Op::Onion,  ir::Op::Onion,  ir::Op::Round,    ir::Op::Elongate};
  EXPECT_EQ(chain, want);
}

TEST(Modifiers, ModifiersApplyToTheObjectWithItsChildren) {
  ir::Module m = module_from("box { round 0.1\n subtract sphere { radius 0.6 } }");
  const ir::Node& r = m.node(m.root);
  ASSERT_EQ(r.op, ir::Op::Round);
  EXPECT_EQ(m.node(r.operands[0]).op, ir::Op::Subtract);
}

TEST(Modifiers, NonUniformScaleKeepsTheSmallestScaleAsDistanceFactor) {
  ir::Module m = module_from("sphere { scale 2 1 0.5 }");
  const ir::Node& t = m.node(m.root);
  ASSERT_EQ(t.op, ir::Op::Transform);
  const auto linear = ir::transform_linear(t);
  EXPECT_EQ(linear[0], 0.5);
  EXPECT_EQ(linear[4], 1.0);
  EXPECT_EQ(linear[8], 2.0);
  EXPECT_EQ(ir::transform_scale(t), 0.5);
}

TEST(Modifiers, BadModifierValuesAreCompileErrors) {
  struct Case { const char* source; const char* message; };
  const Case cases[] = {
      {"sphere { blend smooth 1 }", "'blend' has nothing before it in the scene to blend with"},
      {"sphere { }\nsubtract box { blend chamfer 0.1 }", "'blend chamfer' works with union only"},
      {"sphere { }\nbox { blend smoth 1 }", "unknown blend style 'smoth'; did you mean 'smooth'?"},
      {"sphere { }\nbox { blend smooth -1 }", "'blend smooth radius' must not be negative (got -1)"},
      {"sphere { }\nbox { blend stairs 0.2 2.5 }", "stairs need a whole number of steps"},
      {"sphere { }\nbox { blend chamfer 0 }", "'blend chamfer radius' must be greater than 0 (got 0)"},
      {"sphere { }\nbox { blend 0.5 }", "'blend' takes a style and a radius"},
      {"box { twist 30 w }", "'twist' axis must be x, y or z"},
      {"box { mirror x x }", "'mirror' names the x axis twice"},
      {"box { mirror 1 }", "'mirror' expects the axes x, y or z"},
      {"box { repeat_count 3 0 0 }", "'repeat_count' on the x axis needs a 'repeat' period"},
      {"box { repeat 2 0 0; repeat_count 1.5 0 0 }", "'repeat_count' takes whole numbers from 0 to 1000000 (got 1.5 on the x axis"},
      {"box { repeat 0 0 2; repeat_count 0 0 1e9 }", "'repeat_count' takes whole numbers from 0 to 1000000 (got 1000000000 on the z axis"},
      {"box { repeat -1 0 0 }", "'repeat' must not be negative"},
      {"box { displace 0.1 0 }", "displacement frequency must be greater than 0"},
      {"box { displace 0.1 }", "'displace' takes an amplitude and a frequency"},
      {"box { onion 0 }", "'onion' must be greater than 0"},
      {"box { round -0.1 }", "'round' must not be negative"},
      {"box { elongate 1 -1 0 }", "'elongate' must not be negative"},
      {"box { scale 1 0 1 }", "'scale' must be greater than 0"},
      {"render { step_scale 0 }\nbox { }", "'step_scale' must be in (0, 1]"},
      {"sphere { }\nsubtract box { blend columns 0.1 2 }", "'blend columns' works with union only"},
      {"sphere { }\nbox { blend groove 0.1 0.2 }", "'blend groove' works with subtract only"},
      {"sphere { }\nintersect box { blend tongue 0.1 0.2 }", "'blend tongue' works with union only"},
      {"sphere { }\nbox { blend colums 0.1 2 }", "unknown blend style 'colums'; did you mean 'columns'?"},
      {"sphere { }\nbox { blend columns 0.2 2.5 }", "columns need a whole number of columns from 1 to 100 (got 2.5)"},
      {"sphere { }\nbox { blend columns 0.2 101 }", "columns need a whole number of columns from 1 to 100"},
      {"sphere { }\nbox { blend columns 0.2 }", "'blend columns' takes a radius and a number of columns"},
      {"sphere { }\nbox { blend columns 0 3 }", "'blend columns radius' must be greater than 0 (got 0)"},
      {"sphere { }\nsubtract box { blend groove 0.1 }", "'blend groove' takes a depth and a width"},
      {"sphere { }\nsubtract box { blend groove 0 0.2 }", "'blend groove depth' must be greater than 0 (got 0)"},
      {"sphere { }\nsubtract box { blend groove 0.1 0 }", "'blend groove width' must be greater than 0 (got 0)"},
      {"sphere { }\nbox { blend tongue 0.1 -1 }", "'blend tongue width' must be greater than 0 (got -1)"},
      {"sphere { }\nbox { blend tongue 0.1 0.2 0.3 }", "'blend tongue' takes a height and a width"},
      {"sphere { }\nbox { blend tongue x 0.2 }", "'blend tongue height' expects a number, found the unknown name 'x'"},
      {"box { repeat_polar 2.5 }", "'repeat_polar' takes a whole number of sectors from 1 to 1024 (got 2.5)"},
      {"box { repeat_polar 0 }", "'repeat_polar' takes a whole number of sectors from 1 to 1024 (got 0)"},
      {"box { repeat_polar -4 }", "'repeat_polar' takes a whole number of sectors from 1 to 1024 (got -4)"},
      {"box { repeat_polar 1025 }", "'repeat_polar' takes a whole number of sectors from 1 to 1024 (got 1025)"},
      {"box { repeat_polar 4 w }", "'repeat_polar' axis must be x, y or z, found the name 'w'"},
      {"box { repeat_polar 4 2 }", "'repeat_polar' axis must be x, y or z, found the number 2"},
      {"box { repeat_polar }", "'repeat_polar' takes a number and optionally an axis"},
      {"box { repeat_polar 4 y z }", "'repeat_polar' takes a number and optionally an axis"},
      {"box { repeat_polar y }", "'repeat_polar'"},
  };
  for (const Case& c : cases) {
    std::string text = errors_of(c.source);
    EXPECT_TRUE(has(text, c.message)) << "source: " << c.source << "\ngot:\n" << text;
  }
}

TEST(Modifiers, BadPolarRepetitionIsReportedAtTheValue) {
  EXPECT_TRUE(has(errors_of("box {\n  repeat_polar 2.5 z\n}"), "test.sdf:2:16: error: 'repeat_polar' takes a whole number"));
  EXPECT_TRUE(has(errors_of("box {\n  repeat_polar 6 up\n}"), "test.sdf:2:18: error: 'repeat_polar' axis must be x, y or z"));
}

// Polar repetition acts in the parent's frame, so the object's position
// places the copy in sector 0: it wraps the transform, not the other way.
TEST(Modifiers, PolarRepetitionWrapsTheObjectsTransform) {
  ir::Module m = module_from("sphere { position 2 0 0; repeat_polar 6; mirror x }");
  const ir::Node& r = m.node(m.root);
  ASSERT_EQ(r.op, ir::Op::RepeatPolar);
  EXPECT_EQ(r.params[ir::kPolarCount], 6.0);
  EXPECT_EQ(r.params[ir::kPolarAxis], 1.0);  // y by default
  EXPECT_EQ(m.node(r.operands[0]).op, ir::Op::Transform);
  EXPECT_EQ(m.node(m.node(r.operands[0]).operands[0]).op, ir::Op::Mirror);
  for (auto [axis, index] : {std::pair{"x", 0.0}, {"y", 1.0}, {"z", 2.0}}) {
    ir::Module a = module_from(std::string("box { repeat_polar 3 ") + axis + " }");
    EXPECT_EQ(a.node(a.root).params[ir::kPolarAxis], index) << axis;
    EXPECT_TRUE(ir::verify(a).empty());
  }
  // A live position is placed inside it too.
  ir::Module live = module_from("param x { default 2; min 1; max 3 }\nsphere { position x 0 0; repeat_polar 5 }");
  EXPECT_EQ(live.node(live.root).op, ir::Op::RepeatPolar);
  // One sector is the object itself.
  ir::Module one = module_from("sphere { position 2 0 0; repeat_polar 1 }");
  EXPECT_EQ(one.node(one.root).op, ir::Op::Transform);
}

TEST(ZeroBlends, SmoothWithZeroRadiusBecomesTheHardOperator) {
  ir::Module m = module_from("sphere { }\nbox { blend smooth 0 }\nintersect torus { blend smooth 0 }");
  ir::Module out = passes::lower_zero_blends(m);
  EXPECT_TRUE(ir::verify(out).empty());
  EXPECT_EQ(out.node(out.root).op, ir::Op::Intersect);
  EXPECT_EQ(out.node(out.node(out.root).operands[0]).op, ir::Op::Union);
  // Without the pass (-O0) the code generator still emits the exact hard op: no division by k.
  std::string g = glsl_of("sphere { }\nbox { blend smooth 0 }", false);
  EXPECT_FALSE(has(g, "smooth_min"));
  EXPECT_TRUE(has(g, "= min(d"));
}

TEST(Modifiers, OnlyTheHelpersAModifierNeedsAreEmitted) {
  std::string plain = glsl_of("sphere { }\nbox { }");
  for (const char* helper : {"smooth_min", "chamfer_union", "stairs_union", "rotate2", "repeat_axis", "mix_material"})
    EXPECT_FALSE(has(plain, helper)) << helper;
  EXPECT_TRUE(has(glsl_of("sphere { }\nbox { blend smooth 0.3 }"), "float smooth_min("));
  EXPECT_FALSE(has(glsl_of("sphere { }\nbox { blend smooth 0.3 }"), "mix_material"));  // one material: nothing to mix
  EXPECT_TRUE(has(glsl_of("material a { }\nmaterial b { }\nsphere { material a }\nbox { material b; blend smooth 0.3 }"),
                  "Material mix_material("));
  EXPECT_TRUE(has(glsl_of("box { twist 30 }"), "vec2 rotate2("));
  std::string rep = glsl_of("box { repeat 2 0 0 }");
  EXPECT_TRUE(has(rep, "repeat_axis(p.x, 2.0)"));
  EXPECT_TRUE(has(glsl_of("box { repeat 2 0 0; repeat_count 5 0 0 }"), "repeat_axis_limited(p.x, 2.0, 5.0)"));
  EXPECT_TRUE(has(glsl_of("sphere { }\nbox { blend chamfer 0.1 }"), "float chamfer_union("));
  EXPECT_FALSE(has(plain, "polar_turn"));
  for (const char* helper : {"columns_union", "groove_subtract", "tongue_union"}) EXPECT_FALSE(has(plain, helper)) << helper;
  std::string columns = glsl_of("sphere { }\nbox { blend columns 0.3 4 }");
  EXPECT_TRUE(has(columns, "float columns_union(") && has(columns, ", 0.3, 4.0)")) << columns;
  EXPECT_TRUE(has(glsl_of("sphere { }\nsubtract box { blend groove 0.1 0.3 }"), "float groove_subtract("));
  EXPECT_TRUE(has(glsl_of("sphere { }\nbox { blend tongue 0.1 0.3 }"), "float tongue_union("));
  std::string polar = glsl_of("box { position 2 0 0; repeat_polar 4 }\nsphere { position 0 2 0; repeat_polar 3 x }");
  EXPECT_TRUE(has(polar, "float polar_turn("));
  EXPECT_TRUE(has(polar, ".xz = rotate2(p")) << polar;
  EXPECT_TRUE(has(polar, ".xz, 4.0)")) << polar;
  EXPECT_TRUE(has(polar, ".yz, 3.0)")) << polar;
}

}  // namespace
}  // namespace sdfc
