// The Lipschitz analysis, the bounding radii it relies on, and the step-scale
// pass that turns them into the march's step factor and warnings.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "analysis/bounds.h"
#include "analysis/field.h"
#include "analysis/lipschitz.h"
#include "driver/compile.h"
#include "ir/node_fields.h"
#include "passes/pipeline.h"
#include "passes/step_scale.h"
#include "scene_helpers.h"

namespace sdfc {
namespace {

using test::module_from;

double root_bound(const std::string& source) {
  ir::Module m = module_from(source);
  return analysis::lipschitz_bounds(m).bound[m.root.index];
}

TEST(Lipschitz, ExactFieldsAndCsgHaveBoundOne) {
  EXPECT_EQ(root_bound("sphere { }\nsubtract box { }\nintersect torus { blend smooth 0.5 }"), 1.0);
  EXPECT_EQ(root_bound("sphere { scale 3; rotate 10 20 30; position 1 2 3; round 0.1; onion 0.1; repeat 3 0 3; mirror x }"), 1.0);
}

// Polar repetition turns each sector rigidly; the bound assumes the object
// fits in its sector, as for repeat (grammar/reference.md).
TEST(Lipschitz, PolarRepetitionKeepsTheObjectsBound) {
  EXPECT_EQ(root_bound("sphere { position 2 0 0; repeat_polar 6 }"), 1.0);
  EXPECT_NEAR(root_bound("sphere { position 2 0 0; displace 0.1 5; repeat_polar 6 z }"), 1.5, 1e-12);
}

TEST(Lipschitz, NonUniformScaleStaysAtOne) {
  EXPECT_NEAR(root_bound("sphere { scale 4 1 0.25 }"), 1.0, 1e-12);
}

TEST(Lipschitz, DistortionsRaiseTheBoundByTheirFormula) {
  EXPECT_NEAR(root_bound("sphere { displace 0.1 5 }"), 1.5, 1e-12);
  EXPECT_NEAR(root_bound("sphere { }\nbox { blend chamfer 0.2 }"), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(root_bound("sphere { }\nbox { blend columns 0.2 3 }"), std::sqrt(2.0), 1e-12);
  // Columns of a displaced operand (1.5) and a plain one: √(1.5² + 1).
  EXPECT_NEAR(root_bound("sphere { displace 0.1 5 }\nbox { blend columns 0.2 3 }"), std::sqrt(3.25), 1e-12);
  EXPECT_EQ(root_bound("sphere { }\nsubtract box { blend groove 0.2 0.1 }"), 1.0);
  EXPECT_EQ(root_bound("sphere { }\nbox { blend tongue 0.2 0.1 }"), 1.0);
  EXPECT_NEAR(root_bound("sphere { displace 0.1 5 }\nbox { blend tongue 0.2 0.1 }"), 1.5, 1e-12);
  // A unit box twisted 90 degrees per unit: guard radius 2·(√3/2), stretch h + √(1 + h²), h = rate·r/2.
  double rate = M_PI / 2, r = 2 * std::sqrt(3.0) / 2, h = rate * r / 2;
  EXPECT_NEAR(root_bound("box { twist 90 }"), h + std::sqrt(1 + h * h), 1e-9);
  EXPECT_NEAR(root_bound("box { bend 90 }"), h + std::sqrt(1 + h * h), 1e-9);
}

TEST(Bounds, RadiiEncloseTransformedAndModifiedShapes) {
  ir::Module m = module_from("sphere { radius 0.5; position 3 4 0; round 0.5 }");
  EXPECT_NEAR(analysis::bounding_radii(m)[m.root.index], 6.0, 1e-12);
  ir::Module rep = module_from("sphere { repeat 2 0 0 }");
  EXPECT_TRUE(std::isinf(analysis::bounding_radii(rep)[rep.root.index]));
  ir::Module limited = module_from("sphere { repeat 2 0 0; repeat_count 3 0 0 }");
  EXPECT_NEAR(analysis::bounding_radii(limited)[limited.root.index], 3.0, 1e-12);
  EXPECT_TRUE(std::isinf(analysis::bounding_radii(module_from("plane { }"))[0]));
}

// The copies of a polar repetition lie on a circle about the axis: the
// sphere is centred on the axis, level with the object's, and reaches past
// the object's far side from the axis.
TEST(Bounds, PolarRepetitionSweepsTheObjectAroundTheAxis) {
  struct Case { const char* source; analysis::BoundingSphere want; };
  const Case cases[] = {
      {"sphere { radius 0.5; position 2 0.3 0; repeat_polar 6 }", {{0, 0.3, 0}, 2.5}},
      {"sphere { radius 0.5; position 3 1 4; repeat_polar 5 x }", {{3, 0, 0}, std::sqrt(17.0) + 0.5}},
      {"sphere { radius 0.25; position 3 4 1; repeat_polar 7 z }", {{0, 0, 1}, 5.25}},
  };
  for (const Case& c : cases) {
    ir::Module m = module_from(c.source);
    analysis::BoundingSphere s = analysis::bounding_spheres(m)[m.root.index];
    EXPECT_NEAR(s.center.x, c.want.center.x, 1e-12) << c.source;
    EXPECT_NEAR(s.center.y, c.want.center.y, 1e-12) << c.source;
    EXPECT_NEAR(s.center.z, c.want.center.z, 1e-12) << c.source;
    EXPECT_NEAR(s.radius, c.want.radius, 1e-12) << c.source;
  }
  ir::Module unbounded = module_from("plane { repeat_polar 4 }");
  EXPECT_TRUE(std::isinf(analysis::bounding_radii(unbounded)[unbounded.root.index]));
}

CompileOutput compile(const std::string& source, bool optimize = true) {
  CompileOptions options;
  options.optimize = optimize;
  options.stop_after_glsl = true;
  return compile_source("t.sdf", source, options);
}

// A bend's guard comes from its child's reach; -O regroups the union below
// a `round` into a balanced tree and -O0 keeps the chain, and the guard (so
// the field beyond it) must not tell them apart (seed 5991).
TEST(Bounds, GuardsDoNotDependOnHowAUnionIsGrouped) {
  const std::string scene =
      "group { bend 25; round 0.01\n sphere { radius 0.1; position 0.7 0 0 }\n box { size 0.2; position -0.3 0.5 0 }\n"
      " cone { position 0 -0.6 0.2 }\n sphere { radius 0.05; position 0.1 0.1 0.9 }\n torus { position -0.5 -0.2 -0.4 } }";
  std::vector<double> guards;
  for (bool optimize : {true, false}) {
    CompileOutput out = compile(scene, optimize);
    ASSERT_TRUE(out.ok) << out.diagnostics;
    for (const ir::Node& n : out.module->nodes())
      if (n.op == ir::Op::Bend) guards.push_back(ir::guard(n).radius);
  }
  ASSERT_EQ(guards.size(), 2u);
  EXPECT_GT(guards[0], 0);
  EXPECT_DOUBLE_EQ(guards[0], guards[1]);
}

// The early-outs' premise, held against the compiler's own evaluator (which
// shares no formula with the floor rules): outside each node's bounding
// sphere its value is at least its floor times the distance to the sphere,
// after every pass (-O: local-step-scale's divisions, fused transforms).
// And the floors say what they should: 1 for rigid motions of exact shapes,
// below 1 under a non-uniform scale however deep, none under a blend of one.
TEST(Bounds, ValueFloorsBoundEveryNodeOutsideItsSphere) {
  const char* scenes[] = {
      "group { repeat 3.4 3.14 0; repeat_count 2 1 0; scale 0.25\n capped_cone { scale 1 0.9 1.6 } }",
      "group { scale 0.5\n box { size 1 2 0.5; scale 2 1 0.5; mirror x; position 2 0 0 } }",
      "torus { radius 1.2; tube 0.2; twist 40 }\nsphere { radius 0.4; scale 1 3 1; bend 30; position 2 0 0 }",
      "tri_prism { radius 1; height 0.3; rotate 10 20 30 }\nellipsoid { size 1 0.2 0.5; position 0 2 0 }",
      "sphere { scale 2 1 1; round 0.2 }\nbox { size 0.5; scale 1 2 1; position 3 0 0; blend smooth 0.3 }",
      "octahedron { size 1; elongate 0.5 0 0; scale 0.3 1 1; repeat_polar 5 }",
  };
  for (const char* source : scenes) {
    passes::PipelineResult r = passes::run_pipeline(module_from(source), {});
    const ir::Module& m = r.module;
    const std::vector<analysis::BoundingSphere> spheres = analysis::bounding_spheres(m);
    const std::vector<double> floors = analysis::sphere_value_floors(m);
    std::vector<ir::Vec3> dirs;
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g;
    while (dirs.size() < 400) {
      const ir::Vec3 v{g(rng), g(rng), g(rng)};
      const double l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
      if (l > 1e-6) dirs.push_back({v.x / l, v.y / l, v.z / l});
    }
    for (std::uint32_t i = 0; i < m.nodes().size(); ++i) {
      if (!spheres[i].bounded() || floors[i] == 0) continue;
      for (const ir::Vec3& u : dirs)
        for (double out : {0.01, 0.3, 2.0, 20.0}) {
          const double to_sphere = out * spheres[i].radius;
          const ir::Vec3 p{spheres[i].center.x + u.x * (spheres[i].radius + to_sphere), spheres[i].center.y + u.y * (spheres[i].radius + to_sphere),
                           spheres[i].center.z + u.z * (spheres[i].radius + to_sphere)};
          const double value = analysis::field_distance(m, ir::NodeId{i}, p);
          ASSERT_GE(value, floors[i] * to_sphere * (1 - 1e-9) - 1e-12)
              << source << "\n%" << i << " (floor " << floors[i] << ") at " << p.x << " " << p.y << " " << p.z;
        }
    }
  }
  auto root_floor = [](const std::string& source) {
    passes::PipelineResult r = passes::run_pipeline(module_from(source), {});
    return analysis::sphere_value_floors(r.module)[r.module.root.index];
  };
  EXPECT_EQ(root_floor("box { size 1 2 3; rotate 10 20 30; scale 2; position 1 2 3; mirror x; repeat 3 0 0; repeat_count 2 0 0 }"), 1.0);
  EXPECT_NEAR(root_floor("group { repeat 4 0 0; repeat_count 3 0 0; scale 0.25\n sphere { scale 1 0.9 1.6 } }"), 0.9 / 1.6, 1e-9);
  EXPECT_EQ(root_floor("group { sphere { scale 2 1 1 }\n box { position 3 0 0; blend smooth 0.2 } }"), 0.0);
  EXPECT_NEAR(root_floor("tri_prism { }"), 0.44, 1e-12);
}

TEST(StepScale, IsOneOverTheRootBoundAtEveryOptLevel) {
  for (bool optimize : {true, false}) {
    CompileOutput out = compile("sphere { displace 0.1 5 }", optimize);
    ASSERT_TRUE(out.ok) << out.diagnostics;
    EXPECT_NEAR(out.module->settings.step_scale, 1 / 1.5, 1e-12);
    EXPECT_NE(out.glsl.find("const float kStepScale = 0.6666667;"), std::string::npos);
  }
}

TEST(StepScale, TheUserOverrideWins) {
  CompileOutput out = compile("render { step_scale 0.9 }\nsphere { displace 0.1 5 }");
  EXPECT_EQ(out.module->settings.step_scale, 0.9);
  EXPECT_NE(out.ir_text.find("step_scale 0.9 (user)"), std::string::npos) << out.ir_text;
}

TEST(StepScale, WarnsAtTheNodeThatMakesTheMarchSlow) {
  CompileOutput out = compile("sphere { }\nbox {\n  size 1 3 1\n  twist 400\n}");
  ASSERT_TRUE(out.ok);
  EXPECT_NE(out.diagnostics.find("t.sdf:4:3: warning: this twist raises the distance field's Lipschitz bound to"),
            std::string::npos)
      << out.diagnostics;
  EXPECT_EQ(compile("box { twist 10 }").diagnostics, "");
}

TEST(StepScale, WarnsWhenADistortionCannotBeBounded) {
  CompileOutput out = compile("plane { twist 30 }");
  ASSERT_TRUE(out.ok);
  EXPECT_NE(out.diagnostics.find("warning: this twist acts on an unbounded shape"), std::string::npos) << out.diagnostics;
  EXPECT_EQ(out.module->settings.step_scale, passes::kUnboundedStepScale);
}

}  // namespace
}  // namespace sdfc
