#include <gtest/gtest.h>

#include "ir/node_fields.h"
#include "ir/printer.h"
#include "ir/verifier.h"
#include "scene_helpers.h"

namespace sdfc {
namespace {

ir::Module two_spheres() {
  ir::Module m;
  m.materials.push_back({"default"});
  ir::Node s;
  s.op = ir::Op::Sphere;
  s.params[ir::at(ir::Op::Sphere, "radius")] = 1;
  ir::NodeId a = m.add(s);
  ir::Node u;
  u.op = ir::Op::Union;
  u.operands = {a, a};
  m.root = m.add(u);
  return m;
}

TEST(Ir, HashConsingMergesIdenticalNodes) {
  ir::Module m;
  ir::Node s;
  s.op = ir::Op::Sphere;
  s.params[ir::at(ir::Op::Sphere, "radius")] = 2;
  ir::NodeId a = m.add(s), b = m.add(s);
  EXPECT_EQ(a, b);
  s.params[ir::at(ir::Op::Sphere, "radius")] = 3;
  EXPECT_NE(m.add(s), a);
  // -0 and +0 are the same parameter.
  ir::Node p;
  p.op = ir::Op::Plane;
  ir::set_vec3_at(p, ir::at(ir::Op::Plane, "normal"), {0.0, 1.0, -0.0});
  ir::Node q = p;
  q.params[ir::at(ir::Op::Plane, "normal", 2)] = 0.0;
  EXPECT_EQ(m.add(p), m.add(q));
  EXPECT_EQ(m.nodes().size(), 3u);
}

TEST(Ir, MaterialDistinguishesPrimitives) {
  ir::Module m;
  ir::Node s;
  s.op = ir::Op::Sphere;
  s.params[ir::at(ir::Op::Sphere, "radius")] = 1;
  ir::NodeId a = m.add(s);
  s.material = 1;
  EXPECT_NE(m.add(s), a);
}

TEST(Ir, VerifierAcceptsWellFormedModules) { EXPECT_TRUE(ir::verify(two_spheres()).empty()); }

TEST(Ir, VerifierRejectsBrokenInvariants) {
  ir::Module m = two_spheres();
  m.root = ir::NodeId{};
  EXPECT_FALSE(ir::verify(m).empty());

  ir::Module bad_material = two_spheres();
  bad_material.materials.clear();
  EXPECT_FALSE(ir::verify(bad_material).empty());

  ir::Module bad_size;
  bad_size.materials.push_back({"default"});
  ir::Node s;
  s.op = ir::Op::Sphere;
  s.params[ir::at(ir::Op::Sphere, "radius")] = -1;
  bad_size.root = bad_size.add(s);
  auto errors = ir::verify(bad_size);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("not positive"), std::string::npos);

  ir::Module bad_settings = two_spheres();
  bad_settings.settings.epsilon = 0;
  EXPECT_FALSE(ir::verify(bad_settings).empty());

  ir::Module bad_light = two_spheres();
  bad_light.lights.push_back({});
  bad_light.lights[0].direction = {0, -2, 0};
  EXPECT_FALSE(ir::verify(bad_light).empty());
}

ir::Module polar(double count, double axis) {
  ir::Module m = two_spheres();
  ir::Node n;
  n.op = ir::Op::RepeatPolar;
  n.params[ir::kPolarCount] = count;
  n.params[ir::kPolarAxis] = axis;
  n.operands[0] = m.root;
  m.root = m.add(n);
  return m;
}

TEST(Ir, VerifierChecksPolarRepetition) {
  EXPECT_TRUE(ir::verify(polar(2, 0)).empty());
  EXPECT_TRUE(ir::verify(polar(1024, 2)).empty());
  for (double count : {0.0, 1.0, 2.5, -3.0, 1025.0}) {
    auto errors = ir::verify(polar(count, 1));
    ASSERT_FALSE(errors.empty()) << count;
    EXPECT_NE(errors.back().find("whole number of sectors"), std::string::npos) << errors.back();
  }
  for (double axis : {-1.0, 3.0, 0.5}) {
    auto errors = ir::verify(polar(4, axis));
    ASSERT_FALSE(errors.empty()) << axis;
    EXPECT_NE(errors.back().find("polar repetition axis"), std::string::npos) << errors.back();
  }
  ir::Module live = polar(4, 1);
  live.parameters.push_back({"n", 4, 2, 8});
  const ir::ExprId n_live = ir::parameter_value(live.exprs, 0).expr;
  live.rebind_nodes([&](ir::Node& n) {
    if (n.op == ir::Op::RepeatPolar) n.live[ir::kPolarCount] = n_live, n.params[ir::kPolarCount] = 1;
  });
  EXPECT_FALSE(ir::verify(live).empty());
}

TEST(Ir, PolarRepetitionPrintsItsFields) {
  std::string text = ir::print(polar(6, 2));
  EXPECT_NE(text.find("%2 = repeat_polar %1 count 6 axis 2\n"), std::string::npos) << text;
}

TEST(Ir, TextFormIsStable) {
  std::string text = ir::print(two_spheres());
  EXPECT_EQ(text, ir::print(two_spheres()));
  EXPECT_NE(text.find("%0 = sphere radius 1 material #0\n%1 = union %0 %0\nroot %1\n"), std::string::npos) << text;
}

}  // namespace
}  // namespace sdfc
