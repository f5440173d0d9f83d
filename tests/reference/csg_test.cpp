// Union / intersect / subtract of two spheres parsed from text: distances and
// the GPU's material selection rules, ties included.
#include <string>

#include <gtest/gtest.h>

#include "evaluator.h"
#include "scenes.h"

namespace sdfc::reference {
namespace {

using namespace testing;

// a: radius 5 at the origin (red); b: radius 5 at (6, 0, 0) (blue).
ir::Module two_spheres(const std::string& combine) {
  return scene(R"(
    material red { diffuse 1 0 0 }
    material blue { diffuse 0 0 1 }
    sphere { radius 5; material red }
    )" + combine + R"( sphere { radius 5; position 6 0 0; material blue }
  )");
}

struct Expect {
  ir::Vec3 p;
  double distance;
  const char* material;
};

void check(const std::string& combine, ir::Op op, const std::vector<Expect>& table) {
  SCOPED_TRACE(combine);
  ir::Module m = two_spheres(combine);
  const ir::Node& root = m.node(m.root);
  ASSERT_EQ(root.op, op);
  EXPECT_EQ(m.node(root.operands[0]).material, material_index(m, "red")) << "operand a is the shape so far";
  for (const Expect& e : table) {
    Sample s = evaluate(m, e.p);
    EXPECT_DOUBLE_EQ(s.distance, e.distance) << "at " << e.p.x << " " << e.p.y << " " << e.p.z;
    EXPECT_EQ(s.material, material_index(m, e.material)) << "at " << e.p.x << " " << e.p.y << " " << e.p.z;
  }
}

// At each point (dA, dB): (-3,0,0) (-2, 4); (9,0,0) (4, -2); (3,0,0) (-2, -2);
// (3,4,0) (0, 0); (5,0,0) (0, -4); (0,0,8) (3, 5).
TEST(Csg, UnionIsMinAndTiesKeepTheShapeSoFar) {
  check("union", ir::Op::Union,
        {{{-3, 0, 0}, -2, "red"}, {{9, 0, 0}, -2, "blue"}, {{3, 0, 0}, -2, "red"},
         {{3, 4, 0}, 0, "red"}, {{5, 0, 0}, -4, "blue"}, {{0, 0, 8}, 3, "red"}});
}

TEST(Csg, IntersectIsMaxAndTiesKeepTheShapeSoFar) {
  check("intersect", ir::Op::Intersect,
        {{{-3, 0, 0}, 4, "blue"}, {{9, 0, 0}, 4, "red"}, {{3, 0, 0}, -2, "red"},
         {{3, 4, 0}, 0, "red"}, {{5, 0, 0}, 0, "red"}, {{0, 0, 8}, 5, "blue"}});
}

// max(a, -b); the carved surface (where -b wins) takes b's material.
TEST(Csg, SubtractIsMaxOfAAndMinusB) {
  check("subtract", ir::Op::Subtract,
        {{{-3, 0, 0}, -2, "red"}, {{9, 0, 0}, 4, "red"}, {{3, 0, 0}, 2, "blue"},
         {{3, 4, 0}, 0, "red"}, {{5, 0, 0}, 4, "blue"}, {{0, 0, 8}, 3, "red"}});
}

TEST(Csg, GradientComesFromTheSelectedOperand) {
  // Subtract at (3, 0, 0): -dB wins, so the gradient is -grad dB = +x.
  ir::Vec3 g = evaluate(two_spheres("subtract"), {3, 0, 0}).gradient;
  EXPECT_DOUBLE_EQ(g.x, 1);
  EXPECT_DOUBLE_EQ(g.y, 0);
  // Intersect at (0, 0, 8): b wins; grad dB = unit(-6, 0, 8).
  g = evaluate(two_spheres("intersect"), {0, 0, 8}).gradient;
  EXPECT_DOUBLE_EQ(g.x, -0.6);
  EXPECT_DOUBLE_EQ(g.z, 0.8);
}

TEST(Csg, DistanceOnlyPathAgrees) {
  for (const char* combine : {"union", "intersect", "subtract"}) {
    ir::Module m = two_spheres(combine);
    for (const ir::Vec3& p : random_points(200, 8, 3)) EXPECT_EQ(distance(m, p), evaluate(m, p).distance) << combine;
  }
}

}  // namespace
}  // namespace sdfc::reference
