#include <gtest/gtest.h>

#include <map>

#include "ir/node_fields.h"
#include "ir/printer.h"
#include "ir/verifier.h"
#include "scene_helpers.h"

namespace sdfc {
namespace {

using test::module_from;

const ir::Node& root(const ir::Module& m) { return m.node(m.root); }

TEST(Lower, DefaultsAreDocumentedValues) {
  ir::Module m = module_from("sphere { }");
  EXPECT_TRUE(ir::verify(m).empty());
  EXPECT_EQ(root(m).op, ir::Op::Sphere);
  EXPECT_EQ(ir::sphere_radius(root(m)), 1.0);
  EXPECT_EQ(m.settings.max_steps, 512u);
  EXPECT_EQ(m.settings.epsilon, 0.001);
  EXPECT_EQ(m.settings.max_distance, 100.0);
  EXPECT_EQ(m.camera.fov_degrees, 60.0);
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].name, "default");
}

TEST(Lower, BoxSizeIsFullSizeAndSingleNumberMeansCube) {
  ir::Module m = module_from("box { size 2 }");
  EXPECT_EQ(ir::box_half_size(root(m)), (ir::Vec3{1, 1, 1}));
  ir::Module m2 = module_from("box { size 2 4 6 }");
  EXPECT_EQ(ir::box_half_size(root(m2)), (ir::Vec3{1, 2, 3}));
}

// The seed's parent–child rule: children join their parent first, in order,
// then the result joins the parent's siblings.
TEST(Lower, ChildrenCombineWithTheirParentFirst) {
  ir::Module a = module_from("box { union torus { } }\nsubtract sphere { }");
  const ir::Node& ra = root(a);
  ASSERT_EQ(ra.op, ir::Op::Subtract);
  EXPECT_EQ(a.node(ra.operands[0]).op, ir::Op::Union);
  EXPECT_EQ(a.node(ra.operands[1]).op, ir::Op::Sphere);

  ir::Module b = module_from("box { subtract sphere { } }\nunion torus { }");
  const ir::Node& rb = root(b);
  ASSERT_EQ(rb.op, ir::Op::Union);
  EXPECT_EQ(b.node(rb.operands[0]).op, ir::Op::Subtract);
  EXPECT_EQ(b.node(rb.operands[1]).op, ir::Op::Torus);
}

TEST(Lower, SiblingsFoldLeftInSourceOrder) {
  ir::Module m = module_from("sphere { }\nsubtract box { }\nunion torus { }");
  const ir::Node& r = root(m);
  ASSERT_EQ(r.op, ir::Op::Union);
  const ir::Node& inner = m.node(r.operands[0]);
  EXPECT_EQ(inner.op, ir::Op::Subtract);
  EXPECT_EQ(m.node(inner.operands[0]).op, ir::Op::Sphere);
}

TEST(Lower, ParentTransformAppliesToChildren) {
  ir::Module m = module_from("group {\n position 1 2 3\n sphere { position 1 0 0 }\n}");
  // transform(+1,2,3) of transform(+1,0,0) of sphere, before fusion.
  const ir::Node& outer = root(m);
  ASSERT_EQ(outer.op, ir::Op::Transform);
  EXPECT_EQ(ir::transform_offset(outer), (ir::Vec3{-1, -2, -3}));
  const ir::Node& inner = m.node(outer.operands[0]);
  ASSERT_EQ(inner.op, ir::Op::Transform);
  EXPECT_EQ(ir::transform_offset(inner).x, -1.0);
}

TEST(Lower, ScaleStoresInverseMapAndDistanceFactor) {
  ir::Module m = module_from("sphere { scale 2 }");
  const ir::Node& t = root(m);
  ASSERT_EQ(t.op, ir::Op::Transform);
  EXPECT_EQ(ir::transform_linear(t)[0], 0.5);
  EXPECT_EQ(ir::transform_scale(t), 2.0);
}

TEST(Lower, MaterialsAreInheritedAndOnlyUsedOnesKept) {
  ir::Module m = module_from(
      "material red { diffuse 1 0 0 }\nmaterial unused { }\nmaterial blue { diffuse 0 0 1 }\n"
      "box { material red\n sphere { }\n torus { material blue } }");
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.materials[0].name, "red");
  EXPECT_EQ(m.materials[1].name, "blue");
  std::map<ir::Op, std::uint32_t> by_op;
  for (const ir::Node& n : m.nodes())
    if (ir::is_primitive(n.op)) by_op[n.op] = n.material;
  EXPECT_EQ(by_op.at(ir::Op::Box), 0u);
  EXPECT_EQ(by_op.at(ir::Op::Sphere), 0u);  // inherited from the box
  EXPECT_EQ(by_op.at(ir::Op::Torus), 1u);
}

TEST(Lower, LightsAndCamera) {
  ir::Module m = module_from(
      "camera { position 1 2 3; target 0 0 0; fov 45 }\n"
      "directional_light { direction 0 -2 0; shadows off }\n"
      "point_light { position 0 4 0; color 1 0.5 0; intensity 2 }\nsphere { }");
  ASSERT_EQ(m.lights.size(), 2u);
  EXPECT_EQ(m.lights[0].direction, (ir::Vec3{0, -1, 0}));
  EXPECT_FALSE(m.lights[0].shadows);
  EXPECT_EQ(m.lights[1].kind, ir::LightKind::Point);
  EXPECT_TRUE(m.lights[1].shadows);
  EXPECT_EQ(m.lights[1].intensity, 2.0);
  EXPECT_EQ(m.camera.fov_degrees, 45.0);
}

TEST(Lower, IdenticalObjectsShareOneNode) {
  ir::Module m = module_from("sphere { radius 0.5 }\nunion sphere { radius 0.5 }");
  const ir::Node& r = root(m);
  EXPECT_EQ(r.operands[0], r.operands[1]);
  EXPECT_EQ(m.nodes().size(), 2u);
}

}  // namespace
}  // namespace sdfc
