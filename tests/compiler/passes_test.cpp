#include <cmath>

#include <fmt/format.h>
#include <functional>

#include <gtest/gtest.h>

#include "ir/node_fields.h"
#include "ir/printer.h"
#include "ir/verifier.h"
#include "passes/fuse_transforms.h"
#include "passes/pipeline.h"
#include "driver/compile.h"
#include "scene_helpers.h"

namespace sdfc {
namespace {

using test::module_from;

int count(const ir::Module& m, ir::Op op) {
  int n = 0;
  for (const ir::Node& node : m.nodes()) n += node.op == op;
  return n;
}

TEST(FuseTransforms, ChainBecomesOneAffineMap) {
  ir::Module m = module_from("group {\n position 1 2 3\n rotate 0 90 0\n group { scale 2\n sphere { position 1 0 0 } } }");
  EXPECT_EQ(count(m, ir::Op::Transform), 3);
  ir::Module fused = passes::fuse_transforms(m);
  EXPECT_TRUE(ir::verify(fused).empty());
  ASSERT_EQ(count(fused, ir::Op::Transform), 1);
  const ir::Node& t = fused.node(fused.root);
  ASSERT_EQ(t.op, ir::Op::Transform);
  EXPECT_DOUBLE_EQ(ir::transform_scale(t), 2.0);
  // World point (1,2,3) + R(2*(1,0,0)): the sphere's centre must map to the local origin.
  // rotate 90 about Y maps +x to -z, so the centre is (1, 2, 3 - 2).
  double cx = 1, cy = 2, cz = 1;
  for (int row = 0; row < 3; ++row) {
    double q = t.params[row * 3] * cx + t.params[row * 3 + 1] * cy + t.params[row * 3 + 2] * cz + t.params[9 + row];
    EXPECT_NEAR(q, 0.0, 1e-12) << "row " << row;
  }
}

TEST(FuseTransforms, InverseTransformsCancelToIdentity) {
  ir::Module m = module_from("group { position 1 0 0\n sphere { position -1 0 0 } }");
  ir::Module fused = passes::fuse_transforms(m);
  EXPECT_EQ(count(fused, ir::Op::Transform), 0);
  EXPECT_EQ(fused.node(fused.root).op, ir::Op::Sphere);
}

TEST(FuseTransforms, SharedSubtreesStayShared) {
  ir::Module m = module_from("sphere { position 1 0 0 }\nunion sphere { position 1 0 0 }\nunion box { }");
  ir::Module fused = passes::fuse_transforms(m);
  EXPECT_EQ(count(fused, ir::Op::Sphere), 1);
  EXPECT_EQ(count(fused, ir::Op::Transform), 1);
}

TEST(Pipeline, VerifiesAfterEveryPassAndPrintsOnRequest) {
  ir::Module m = module_from("group { position 1 0 0\n sphere { } }");
  passes::PipelineOptions options;
  options.print_ir_after = {"lower", "fuse-transforms"};
  passes::PipelineResult r = passes::run_pipeline(m, options);
  EXPECT_TRUE(r.errors.empty());
  EXPECT_NE(r.dumps.find("; IR after lower\n"), std::string::npos);
  EXPECT_NE(r.dumps.find("; IR after fuse-transforms\n"), std::string::npos);
  EXPECT_EQ(ir::print(r.module), r.dumps.substr(r.dumps.find("; IR after fuse-transforms\n") + 27));
}

TEST(Pipeline, UnknownPassNameIsAnError) {
  passes::PipelineOptions options;
  options.print_ir_after = {"no-such-pass"};
  passes::PipelineResult r = passes::run_pipeline(module_from("sphere { }"), options);
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].find("no-such-pass"), std::string::npos);
}

TEST(Pipeline, O0RunsNoPass) {
  ir::Module m = module_from("group { position 1 0 0\n sphere { position -1 0 0 } }");
  passes::PipelineOptions options;
  options.optimize = false;
  options.camera_relative = false;  // it always runs; tested on its own
  EXPECT_EQ(ir::print(passes::run_pipeline(m, options).module), ir::print(m));
}

TEST(Pipeline, EveryPassKeepsEveryExampleVerified) {
  for (const std::string& name : test::example_names()) {
    const std::string path = std::string(SDFC_SOURCE_DIR) + "/examples/" + name + ".sdf";
    ir::Module m = module_from(test::read_file(path), path);
    for (const passes::Pass& pass : passes::pass_pipeline()) {
      passes::PassContext context;
      m = pass.run(m, context);
      auto errors = ir::verify(m);
      EXPECT_TRUE(errors.empty()) << name << " after " << pass.name << ": " << (errors.empty() ? "" : errors[0]);
    }
  }
}

}  // namespace
}  // namespace sdfc

#include "analysis/bounds.h"
#include "evaluator.h"
#include "passes/union_bvh.h"

namespace sdfc {
namespace {

std::string grid_scene(int n) {
  std::string s = "plane { position 0 -1 0 }\n";
  for (int i = 0; i < n; ++i) {
    const char* kinds[] = {"sphere { radius 0.4", "box { size 0.7", "torus { radius 0.3; tube 0.1"};
    s += fmt::format("{}; position {} 0 {} }}\n", kinds[i % 3], (i % 8) * 1.5, (i / 8) * 1.5);
  }
  return s;
}

int union_depth(const ir::Module& m, ir::NodeId id) {
  const ir::Node& n = m.node(id);
  if (n.op != ir::Op::Union) return 0;
  return 1 + std::max(union_depth(m, n.operands[0]), union_depth(m, n.operands[1]));
}

TEST(UnionBvh, BalancesAChainAndKeepsEveryDistance) {
  ir::Module m = passes::fuse_transforms(module_from(grid_scene(64)));
  ir::Module bvh = passes::build_union_bvh(m);
  EXPECT_TRUE(ir::verify(bvh).empty());
  EXPECT_EQ(union_depth(m, m.root), 64);  // left-deep as written
  EXPECT_LE(union_depth(bvh, bvh.root), 1 + 7);  // plane first, then log2(64) + 1
  for (double x = -1; x < 12; x += 0.37)
    for (double z = -1; z < 12; z += 0.41) {
      ir::Vec3 p{x, 0.2, z};
      EXPECT_EQ(reference::distance(m, p), reference::distance(bvh, p)) << x << " " << z;
    }
}

// Node ids are part of the output (IR text, goldens): the hierarchy is built
// in one fixed order, each union's first operand before its second, whatever
// order the C++ compiler evaluates arguments in. (Built unsequenced, gcc and
// clang numbered it differently: found by the clang sanitizer build's goldens.)
TEST(UnionBvh, BuildsEachFirstOperandBeforeItsSecond) {
  ir::Module bvh = passes::build_union_bvh(passes::fuse_transforms(module_from(grid_scene(64))));
  int unions = 0;
  for (std::size_t i = 0; i < bvh.nodes().size(); ++i) {
    const ir::Node& n = bvh.nodes()[i];
    if (n.op != ir::Op::Union) continue;
    ++unions;
    const ir::Node& second = bvh.node(n.operands[1]);
    if (second.op == ir::Op::Union) {
      EXPECT_LT(n.operands[0].index, n.operands[1].index) << "union %" << i;
    }
  }
  EXPECT_GT(unions, 60);
}

TEST(UnionBvh, SmallUnionsAndSmoothUnionsAreLeftAlone) {
  ir::Module small = module_from("sphere { }\nbox { position 2 0 0 }\ntorus { position 4 0 0 }");
  ir::Module small_out = passes::build_union_bvh(small);
  EXPECT_EQ(union_depth(small_out, small_out.root), 2);  // still the left-deep chain
  EXPECT_EQ(small_out.nodes().size(), small.nodes().size());
  ir::Module smooth = module_from("sphere { }\nbox { position 2 0 0; blend smooth 0.3 }\ntorus { position 4 0 0; blend smooth 0.3 }\n"
                                  "sphere { position 6 0 0; blend smooth 0.3 }\nbox { position 8 0 0; blend smooth 0.3 }");
  ir::Module smooth_out = passes::build_union_bvh(smooth);
  EXPECT_EQ(smooth_out.node(smooth_out.root).op, ir::Op::SmoothUnion);
  EXPECT_EQ(smooth_out.nodes().size(), smooth.nodes().size());
}

TEST(Bounds, SpheresEncloseEveryLeafOfTheHierarchy) {
  ir::Module bvh = passes::build_union_bvh(passes::fuse_transforms(module_from(grid_scene(16))));
  auto spheres = analysis::bounding_spheres(bvh);
  for (std::size_t i = 0; i < bvh.nodes().size(); ++i) {
    if (!spheres[i].bounded()) continue;
    // Points on the sphere's boundary, pushed outwards, are outside the shape.
    const analysis::BoundingSphere& s = spheres[i];
    ir::Module one = ir::copy_without_nodes(bvh);
    for (const ir::Node& n : bvh.nodes()) one.add(n);
    one.root = ir::NodeId{static_cast<std::uint32_t>(i)};
    for (int k = 0; k < 26; ++k) {
      ir::Vec3 d{static_cast<double>(k % 3) - 1, static_cast<double>(k / 3 % 3) - 1, static_cast<double>(k / 9) - 1};
      double l = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
      if (l == 0) continue;
      ir::Vec3 p{s.center.x + d.x / l * (s.radius + 0.01), s.center.y + d.y / l * (s.radius + 0.01), s.center.z + d.z / l * (s.radius + 0.01)};
      EXPECT_GT(reference::distance(one, p), 0) << "node %" << i;
    }
  }
}

// A ground plane makes the scene unbounded, but not the objects standing on it.
TEST(Bounds, BoundedPartExtentLeavesOutAnInfinitePlane) {
  ir::Module m = module_from("plane { normal 0 1 0 }\nsphere { radius 1; position -4 1 0 }\nbox { size 1 2 1; position 5 2 0 }\n");
  ASSERT_FALSE(analysis::bounding_spheres(m)[m.root.index].bounded());
  std::optional<analysis::BoundingSphere> extent = analysis::bounded_part_extent(m);
  ASSERT_TRUE(extent.has_value());
  ASSERT_TRUE(extent->bounded());
  // The objects' extreme points (the sphere's left and top, the box's far corners) lie inside.
  for (ir::Vec3 p : {ir::Vec3{-5, 1, 0}, ir::Vec3{-4, 2, 0}, ir::Vec3{5.5, 3, 0.5}, ir::Vec3{4.5, 1, -0.5}}) {
    const ir::Vec3 d{p.x - extent->center.x, p.y - extent->center.y, p.z - extent->center.z};
    EXPECT_LE(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), extent->radius + 1e-9);
  }
  // And it does not reach far past them: no more than the width of the pair and the box's diagonal.
  EXPECT_LT(extent->radius, 12.0);
  EXPECT_FALSE(analysis::bounded_part_extent(module_from("plane { normal 0 1 0 }\n")).has_value());
}

// A union node's sphere is fitted to the farthest operand sphere of its whole
// union tree, not to its two children's spheres (which compound at every level).
TEST(Bounds, UnionSpheresAreFittedToTheirOperandsNotToTheirChildren) {
  ir::Module bvh = passes::build_union_bvh(passes::fuse_transforms(module_from(grid_scene(64))));
  auto spheres = analysis::bounding_spheres(bvh);
  std::function<void(ir::NodeId, std::vector<std::uint32_t>&)> collect = [&](ir::NodeId id, std::vector<std::uint32_t>& out) {
    if (bvh.node(id).op == ir::Op::Union) {
      for (ir::NodeId c : bvh.node(id).operands) collect(c, out);
    } else {
      out.push_back(id.index);
    }
  };
  int tighter_than_children = 0, unions = 0;
  for (std::uint32_t i = 0; i < bvh.nodes().size(); ++i) {
    const ir::Node& n = bvh.nodes()[i];
    if (n.op != ir::Op::Union || !spheres[i].bounded()) continue;
    ++unions;
    std::vector<std::uint32_t> leaves;
    collect(ir::NodeId{i}, leaves);
    double farthest = 0;
    for (std::uint32_t leaf : leaves) {
      const ir::Vec3 d{spheres[leaf].center.x - spheres[i].center.x, spheres[leaf].center.y - spheres[i].center.y,
                       spheres[leaf].center.z - spheres[i].center.z};
      farthest = std::max(farthest, std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z) + spheres[leaf].radius);
    }
    EXPECT_NEAR(spheres[i].radius, farthest, 1e-9) << "node %" << i;
    // Some child sphere reaches outside the parent: the pairwise fit would have been larger.
    for (ir::NodeId c : n.operands) {
      const ir::Vec3 d{spheres[c.index].center.x - spheres[i].center.x, spheres[c.index].center.y - spheres[i].center.y,
                       spheres[c.index].center.z - spheres[i].center.z};
      if (std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z) + spheres[c.index].radius > spheres[i].radius + 1e-9) {
        ++tighter_than_children;
        break;
      }
    }
  }
  EXPECT_GT(unions, 60);
  EXPECT_GT(tighter_than_children, unions / 4);
}

TEST(EarlyOuts, EmittedOnlyAtO) {
  CompileOptions options;
  options.stop_after_glsl = true;
  CompileOutput o1 = compile_source("t.sdf", grid_scene(16), options);
  options.optimize = false;
  CompileOutput o0 = compile_source("t.sdf", grid_scene(16), options);
  EXPECT_NE(o1.glsl.find("if (length(p"), std::string::npos);
  EXPECT_EQ(o0.glsl.find("if (length(p"), std::string::npos);
}

}  // namespace
}  // namespace sdfc

#include "passes/simplify.h"

namespace sdfc {
namespace {

TEST(FoldConstants, IdempotentUnionsNestedRoundsAndUniformScales) {
  ir::Module m = module_from("group { round 0.1\n box { round 0.2 } }\nunion sphere { scale 2 }");
  ir::Module out = passes::fold_constants(passes::fuse_transforms(m));
  EXPECT_TRUE(ir::verify(out).empty());
  const ir::Node& r = out.node(out.root);
  ASSERT_EQ(r.op, ir::Op::Union);
  const ir::Node& rounded = out.node(r.operands[0]);
  ASSERT_EQ(rounded.op, ir::Op::Round);
  EXPECT_NEAR(rounded.params[ir::at(ir::Op::Round, "r")], 0.3, 1e-15);
  EXPECT_EQ(out.node(rounded.operands[0]).op, ir::Op::Box);
  const ir::Node& sphere = out.node(r.operands[1]);
  ASSERT_EQ(sphere.op, ir::Op::Sphere);
  EXPECT_EQ(ir::sphere_radius(sphere), 2.0);
  for (double x = -3; x < 3; x += 0.31) EXPECT_NEAR(reference::distance(m, {x, 0.2, 0.1}), reference::distance(out, {x, 0.2, 0.1}), 1e-12);
  ir::Module same = module_from("sphere { position 1 0 0 }\nunion sphere { position 1 0 0 }");
  EXPECT_EQ(passes::fold_constants(same).node(passes::fold_constants(same).root).op, ir::Op::Transform);
}

TEST(DeadSubtrees, DisjointSubtractionIsDropped) {
  ir::Module far = module_from("box { }\nsubtract sphere { radius 0.5; position 5 0 0 }");
  ir::Module near = module_from("box { }\nsubtract sphere { radius 0.5; position 0.9 0 0 }");
  EXPECT_EQ(passes::eliminate_dead_subtrees(far).node(passes::eliminate_dead_subtrees(far).root).op, ir::Op::Box);
  EXPECT_EQ(passes::eliminate_dead_subtrees(near).node(passes::eliminate_dead_subtrees(near).root).op, ir::Op::Subtract);
  for (double x = -3; x < 6; x += 0.37)
    EXPECT_EQ(reference::distance(far, {x, 0.1, 0}) <= 0, reference::distance(passes::eliminate_dead_subtrees(far), {x, 0.1, 0}) <= 0);
}

// A live position is a range, not the live field's factor (1): a cutter the
// shape reaches at some value of the parameter stays (generator seed 109).
TEST(DeadSubtrees, ALivePlacedShapeKeepsACutterItCanReach) {
  const char* scene = "param h { default 0.2; min 0; max 0.45 }\ncapsule { position h 0 1; rotate -168 -12.5 4 }\n"
                      "subtract ellipsoid { scale 2.44 }";
  ir::Module m = module_from(scene);
  EXPECT_EQ(passes::eliminate_dead_subtrees(m).node(passes::eliminate_dead_subtrees(m).root).op, ir::Op::Subtract);
  // The same shape with the cutter out of reach over the whole range is dropped.
  ir::Module away = module_from("param h { default 0.2; min 0; max 0.45 }\ncapsule { position h 0 1 }\n"
                                "subtract sphere { radius 0.3; position 0 0 -3 }");
  EXPECT_NE(passes::eliminate_dead_subtrees(away).node(passes::eliminate_dead_subtrees(away).root).op, ir::Op::Subtract);
}

}  // namespace
}  // namespace sdfc

namespace sdfc {
namespace {

// 20 000 objects are a union chain that deep before union-bvh balances it:
// the camera-relative pass and the view checks walk it without recursing.
TEST(CameraRelative, LongObjectListsCompile) {
  std::string scene = "camera { position 5 3 -10; target 5 0 5 }\nrender { max_distance 300 }\n";
  for (int i = 0; i < 20000; ++i)
    scene += "sphere { radius 0.2; position " + std::to_string(i % 100) + " 0 " + std::to_string(i / 100) + " }\n";
  CompileOptions options;
  options.stop_after_glsl = true;
  CompileOutput out = compile_source("long.sdf", scene, options);
  EXPECT_TRUE(out.ok) << out.diagnostics.substr(0, 500);
  ASSERT_TRUE(out.module);
  EXPECT_EQ(out.module->camera.position, (ir::Vec3{}));
}

}  // namespace
}  // namespace sdfc
