// The Dual gradient against central differences of the double evaluation, and
// unit length where the scene is an exact SDF (or a CSG of exact SDFs).
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "evaluator.h"
#include "scenes.h"

namespace sdfc::reference {
namespace {

using namespace testing;

const ir::Vec3 kAxes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

ir::Vec3 central_difference(const ir::Module& m, ir::Vec3 p, double h) {
  double g[3];
  for (int i = 0; i < 3; ++i) g[i] = (distance(m, p + h * kAxes[i]) - distance(m, p - h * kAxes[i])) / (2 * h);
  return {g[0], g[1], g[2]};
}

// No crease crosses the axis segments p ± 1e-4: one-sided slopes agree on each axis.
bool smooth_near(const ir::Module& m, ir::Vec3 p) {
  const double h = 1e-4;
  double d = distance(m, p);
  for (const ir::Vec3& e : kAxes) {
    double forward = (distance(m, p + h * e) - d) / h, backward = (d - distance(m, p - h * e)) / h;
    if (std::abs(forward - backward) > 1e-2) return false;
  }
  return true;
}

struct NamedScene {
  const char* name;
  ir::Module module;
};

std::vector<NamedScene> exact_scenes() {
  std::vector<NamedScene> s;
  s.push_back({"sphere", primitive(ir::Op::Sphere, {1.3})});
  s.push_back({"box", primitive(ir::Op::Box, {1, 0.5, 0.75})});
  s.push_back({"torus", primitive(ir::Op::Torus, {1.5, 0.4})});
  s.push_back({"plane", primitive(ir::Op::Plane, {0.6, 0, 0.8})});
  s.push_back({"transformed box", scene("box { size 2 1 1.5; position 0.3 -0.2 0.5; rotate 20 30 40; scale 1.7 }")});
  s.push_back({"transformed torus", scene("torus { radius 1; tube 0.3; rotate 90 0 0; position 0 1 0; scale 0.8 }")});
  s.push_back({"csg", scene("box { size 2; subtract sphere { radius 1.2 } } union torus { radius 1.5; tube 0.25 } "
                            "intersect sphere { radius 2.2; position 0.2 0 0 }")});
  return s;
}

TEST(Gradient, DualMatchesCentralDifferences) {
  for (const NamedScene& s : exact_scenes()) {
    SCOPED_TRACE(s.name);
    int tested = 0;
    const std::vector<ir::Vec3> points = random_points(400, 3, 7);
    for (const ir::Vec3& p : points) {
      if (!smooth_near(s.module, p)) continue;
      ++tested;
      ir::Vec3 g = evaluate(s.module, p).gradient, fd = central_difference(s.module, p, 1e-6);
      EXPECT_NEAR(g.x, fd.x, 1e-7) << "at " << p.x << " " << p.y << " " << p.z;
      EXPECT_NEAR(g.y, fd.y, 1e-7) << "at " << p.x << " " << p.y << " " << p.z;
      EXPECT_NEAR(g.z, fd.z, 1e-7) << "at " << p.x << " " << p.y << " " << p.z;
    }
    EXPECT_GT(tested, static_cast<int>(points.size() * 9 / 10)) << "the crease guard skipped too much";
  }
}

TEST(Gradient, UnitLengthForExactDistances) {
  for (const NamedScene& s : exact_scenes()) {
    SCOPED_TRACE(s.name);
    for (const ir::Vec3& p : random_points(400, 3, 11)) {
      if (!smooth_near(s.module, p)) continue;
      EXPECT_NEAR(norm(evaluate(s.module, p).gradient), 1, 1e-12) << "at " << p.x << " " << p.y << " " << p.z;
    }
  }
}

TEST(Gradient, HandComputedValues) {
  ir::Module sphere = primitive(ir::Op::Sphere, {1});
  ir::Vec3 g = evaluate(sphere, {0, 3, 4}).gradient;
  EXPECT_DOUBLE_EQ(g.x, 0);
  EXPECT_DOUBLE_EQ(g.y, 0.6);
  EXPECT_DOUBLE_EQ(g.z, 0.8);
  // Inside a box the gradient is the nearest face's normal, and finite.
  ir::Module box = primitive(ir::Op::Box, {1, 2, 3});
  g = evaluate(box, {-0.5, 0.1, 0.2}).gradient;
  EXPECT_EQ(g.x, -1);
  EXPECT_EQ(g.y, 0);
  EXPECT_EQ(g.z, 0);
  // Off a box corner: the unit vector from the corner.
  g = evaluate(box, {1 + 1, 2 + 2, -3 - 2}).gradient;
  EXPECT_DOUBLE_EQ(g.x, 1.0 / 3);
  EXPECT_DOUBLE_EQ(g.y, 2.0 / 3);
  EXPECT_DOUBLE_EQ(g.z, -2.0 / 3);
  // At a sphere's centre the gradient vanishes rather than turning NaN.
  g = evaluate(sphere, {0, 0, 0}).gradient;
  EXPECT_EQ(norm(g), 0);
}

// The AD goes through the transform's matrix: a sphere squashed by a
// non-uniform L is no longer exact, and its gradient shows exactly that.
TEST(Gradient, NonUniformTransformIsChainRuled) {
  ir::Module m = primitive(ir::Op::Sphere, {1});
  ir::Node t;
  t.op = ir::Op::Transform;
  t.params = {2, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};  // q = (2x, y, z)
  t.operands[0] = m.root;
  m.root = m.add(t);
  ir::Vec3 g = evaluate(m, {1, 0, 0}).gradient;  // q = (2, 0, 0): d = |q| - 1, dd/dx = 2
  EXPECT_DOUBLE_EQ(g.x, 2);
  EXPECT_DOUBLE_EQ(g.y, 0);
  ir::Vec3 fd = central_difference(m, {0.3, 0.4, -0.2}, 1e-6);
  ir::Vec3 ad = evaluate(m, {0.3, 0.4, -0.2}).gradient;
  EXPECT_NEAR(ad.x, fd.x, 1e-7);
  EXPECT_NEAR(ad.y, fd.y, 1e-7);
  EXPECT_NEAR(ad.z, fd.z, 1e-7);
  EXPECT_GT(std::abs(norm(ad) - 1), 0.1);
}

}  // namespace
}  // namespace sdfc::reference
