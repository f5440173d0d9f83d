// Transforms from the language (position, rotate, scale) against the analytic
// primitive placed that way, and the seed's parent–child nesting rule.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "evaluator.h"
#include "passes/fuse_transforms.h"
#include "scenes.h"

namespace sdfc::reference {
namespace {

using namespace testing;

template <class Reference>
void expect_matches(const ir::Module& m, ir::Vec3 centre, double extent, Reference reference) {
  for (const ir::Vec3& offset : random_points(400, extent, 5)) {
    ir::Vec3 p = centre + offset;
    EXPECT_NEAR(distance(m, p), reference(p), 1e-12) << "at " << p.x << " " << p.y << " " << p.z;
  }
}

TEST(Transform, TranslatedScaledSphere) {
  ir::Module m = scene("sphere { radius 0.7; position 1 2 3; scale 1.5 }");
  const ir::Vec3 c{1, 2, 3};
  expect_matches(m, c, 3, [&](ir::Vec3 p) { return norm(p - c) - 1.05; });
}

TEST(Transform, UniformlyScaledBoxStaysExact) {
  ir::Module m = scene("box { size 1 2 0.5; scale 3; position 0 -1 0 }");
  expect_matches(m, {0, -1, 0}, 5, [](ir::Vec3 p) { return box_distance(p - ir::Vec3{0, -1, 0}, {1.5, 3, 0.75}); });
}

// 90° about Y swaps the box's x and z extents.
TEST(Transform, BoxRotated90AboutY) {
  ir::Module m = scene("box { size 2 1 0.5; rotate 0 90 0; position 1 0 -1 }");
  const ir::Vec3 c{1, 0, -1};
  expect_matches(m, c, 3, [&](ir::Vec3 p) { return box_distance(p - c, {0.25, 0.5, 1}); });
}

// world = position + Ry(30°) local, with Ry taking +x to (cos, 0, -sin): a long
// thin box's +x tip lands there.
TEST(Transform, BoxRotated30AboutY) {
  ir::Module m = scene("box { size 2 0.2 0.2; rotate 0 30 0; position 0.5 1 0 }");
  const ir::Vec3 c{0.5, 1, 0};
  const double a = std::numbers::pi / 6, cs = std::cos(a), sn = std::sin(a);
  auto to_local = [&](ir::Vec3 p) {  // Ry(-30°) (p - c)
    ir::Vec3 d = p - c;
    return ir::Vec3{cs * d.x - sn * d.z, d.y, sn * d.x + cs * d.z};
  };
  expect_matches(m, c, 3, [&](ir::Vec3 p) { return box_distance(to_local(p), {1, 0.1, 0.1}); });
  EXPECT_NEAR(distance(m, c + ir::Vec3{cs, 0, -sn}), 0, 1e-12);
  EXPECT_NEAR(distance(m, c + ir::Vec3{cs + 0.5 * cs, 0, -sn - 0.5 * sn}), 0.5, 1e-12);
  EXPECT_GT(distance(m, c + ir::Vec3{cs, 0, sn}), 0.4);  // the other handedness misses it
}

// 90° about X takes the XZ ring into the XY plane: a torus around the z axis.
TEST(Transform, TorusRotated90AboutX) {
  ir::Module m = scene("torus { radius 1.5; tube 0.3; rotate 90 0 0; position 0 0 2 }");
  const ir::Vec3 c{0, 0, 2};
  expect_matches(m, c, 3, [&](ir::Vec3 p) {
    ir::Vec3 d = p - c;
    return std::hypot(std::hypot(d.x, d.y) - 1.5, d.z) - 0.3;
  });
}

// Children join their parent first, in the parent's frame; the result then
// joins the parent's siblings. At (1.5, 0, 0): box 0.5, sphere 0.3, torus -0.25.
TEST(Transform, NestingDecidesWhatJoinsWhat) {
  // (box - sphere) ∪ torus = min(max(0.5, -0.3), -0.25)
  ir::Module a = scene("box { size 2; subtract sphere { radius 1.2 } } union torus { radius 1.5; tube 0.25 }");
  // box - (sphere ∪ torus) = max(0.5, -min(0.3, -0.25))
  ir::Module b = scene("box { size 2 } subtract sphere { radius 1.2; union torus { radius 1.5; tube 0.25 } }");
  EXPECT_DOUBLE_EQ(distance(a, {1.5, 0, 0}), -0.25);
  EXPECT_DOUBLE_EQ(distance(b, {1.5, 0, 0}), 0.5);
}

// A child moves with its parent: at (3, 0, 0) the nested sphere hollows the
// box (box -1, sphere -1.2 → 1.2); as a sibling it sits at the origin (box -1,
// sphere 1.8 → -1).
TEST(Transform, ChildrenAreInTheParentsFrame) {
  ir::Module nested = scene("box { size 2; position 3 0 0; subtract sphere { radius 1.2 } }");
  ir::Module sibling = scene("box { size 2; position 3 0 0 } subtract sphere { radius 1.2 }");
  EXPECT_DOUBLE_EQ(distance(nested, {3, 0, 0}), 1.2);
  EXPECT_DOUBLE_EQ(distance(sibling, {3, 0, 0}), -1);
  // The parent's scale applies to the child too: local (1.1, 0, 0) → max(0.1, 0.1) * 2.
  ir::Module scaled = scene("box { size 2; scale 2; subtract sphere { radius 1.2 } }");
  EXPECT_NEAR(distance(scaled, {2.2, 0, 0}), 0.2, 1e-12);
}

// One hash-consed subtree under two transforms is evaluated at each point.
TEST(Transform, SharedSubtreeUnderDifferentTransforms) {
  ir::Module m = scene(R"(
    group { position -3 0 0; box { size 2; subtract sphere { radius 1.2 } } }
    group { position 3 0 0; rotate 0 0 90; box { size 2; subtract sphere { radius 1.2 } } }
  )");
  // box, sphere, subtract, two transforms, union: the subtract is shared.
  ASSERT_EQ(m.nodes().size(), 6u);
  ir::Module local = scene("box { size 2; subtract sphere { radius 1.2 } }");
  for (const ir::Vec3& l : random_points(300, 0.85, 9)) {
    double want = distance(local, l);
    EXPECT_NEAR(distance(m, ir::Vec3{-3, 0, 0} + l), want, 1e-12);
    // Rz(90) takes local (x, y, z) to (-y, x, z).
    EXPECT_NEAR(distance(m, ir::Vec3{3 - l.y, l.x, l.z}), want, 1e-12);
  }
}

// Fusing nested transforms (the optimizer's only pass) must not move anything.
TEST(Transform, FusedTransformsKeepTheDistance) {
  ir::Module m = scene(R"(
    group { position 1 0 0; rotate 0 30 0; scale 1.5
      group { position 0 1 0; rotate 20 0 10; scale 0.5; box { size 1 2 0.5; rotate 0 0 45 } }
    }
    torus { radius 1; tube 0.2; rotate 90 0 0 }
  )");
  ir::Module fused = passes::fuse_transforms(m);
  EXPECT_LT(fused.nodes().size(), m.nodes().size());
  for (const ir::Vec3& p : random_points(300, 3, 13)) EXPECT_NEAR(distance(fused, p), distance(m, p), 1e-12);
}

}  // namespace
}  // namespace sdfc::reference
