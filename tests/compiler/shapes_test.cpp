// Shapes: defined once, placed many times. An instance lowers to the same IR
// as the objects written out, identical bodies are one node, and misuse is an
// error at its place.
#include <gtest/gtest.h>

#include "ir/node_fields.h"
#include "ir/printer.h"
#include "scene_helpers.h"

namespace sdfc {
namespace {

using test::errors_of;
using test::has;
using test::module_from;

std::size_t count_op(const ir::Module& m, ir::Op op) {
  std::size_t n = 0;
  const std::vector<bool> reachable = ir::reachable_nodes(m);
  for (std::size_t i = 0; i < m.nodes().size(); ++i) n += reachable[i] && m.nodes()[i].op == op;
  return n;
}

TEST(Shapes, AnInstanceIsTheWrittenOutGroup) {
  const std::string materials = "material stone { diffuse 0.6 0.6 0.5 }\nmaterial gold { diffuse 1 0.8 0.2 }\n";
  const ir::Module instanced = module_from(materials +
                                           "shape pillar(height = 3) {\n"
                                           "  cylinder { radius 0.3; height height; material stone }\n"
                                           "  box { size 0.8 0.2 0.8; position 0 height / 2 0 }\n"
                                           "}\n"
                                           "pillar { position -2 0 0 }\n"
                                           "pillar { position 2 0 0; height 5; material gold }\n");
  const ir::Module written = module_from(materials +
                                         "group { position -2 0 0\n"
                                         "  group { cylinder { radius 0.3; height 3; material stone }\n"
                                         "          box { size 0.8 0.2 0.8; position 0 1.5 0 } } }\n"
                                         "group { position 2 0 0; material gold\n"
                                         "  group { cylinder { radius 0.3; height 5; material stone }\n"
                                         "          box { size 0.8 0.2 0.8; position 0 2.5 0 } } }\n");
  EXPECT_EQ(ir::print(instanced), ir::print(written));
}

TEST(Shapes, IdenticalInstancesShareOneBody) {
  std::string scene = "shape post { capsule { height 2; radius 0.2 }\n torus { radius 0.5; tube 0.1 } }\n";
  for (int i = 0; i < 50; ++i) scene += "post { position " + std::to_string(i + 1) + " 0 0 }\n";
  const ir::Module m = module_from(scene);
  EXPECT_EQ(count_op(m, ir::Op::Capsule), 1u) << "50 uses, one body";
  EXPECT_EQ(count_op(m, ir::Op::Torus), 1u);
  EXPECT_EQ(count_op(m, ir::Op::Transform), 50u);
}

TEST(Shapes, ArgumentsSeeTheSceneAndEarlierArguments) {
  const ir::Module m = module_from("let base = 2\nshape s(r = base / 4, d = r * 2) { sphere { radius r; position d 0 0 } }\ns { }\n");
  double radius = 0;
  for (const ir::Node& n : m.nodes())
    if (n.op == ir::Op::Sphere) radius = ir::sphere_radius(n);
  EXPECT_DOUBLE_EQ(radius, 0.5);
}

TEST(Shapes, ALiveArgumentStaysLive) {
  const ir::Module m = module_from("param h { default 2; min 1; max 3 }\nshape p(height) { cylinder { height height } }\np { height h * 2 }\n");
  bool live = false;
  for (const ir::Node& n : m.nodes())
    if (n.op == ir::Op::Cylinder) live = n.live[1] != ir::kNotLive;
  EXPECT_TRUE(live);
}

struct BadShape {
  const char* source;
  const char* message;
};

TEST(ShapeDiagnostics, EachNamesTheProblemAtItsPlace) {
  const BadShape cases[] = {
      {"shape p(h) { sphere { radius h } }\np { }", "test.sdf:2:1: error: shape 'p' needs a value for 'h' (it has no default)"},
      {"shape p { sphere { } }\np { hieght 2 }", "unknown property 'hieght' in 'p'"},
      {"shape p { sphere { }\n q { } }\nshape q { p { } }\np { }", "shape 'p' uses itself (shapes cannot be recursive)"},
      {"shape sphere { box { } }\nsphere { }", "'sphere' is a built-in block; choose another name for this shape"},
      {"shape p(position) { sphere { } }\np { }", "'position' cannot name an argument: it is a property of every object"},
      {"shape p { sphere { } }\nshape p { box { } }\np { }", "shape 'p' is defined more than once"},
      {"shape p { }\np { }", "shape 'p' needs at least one object inside it"},
      {"shape p(a, a) { sphere { } }\np { a 1 }", "shape 'p' has two arguments named 'a'"},
      {"group { shape p { sphere { } } }", "'shape' is allowed only at the top level of a file"},
      {"shape p { sphere { radius r } }\np { }", "'radius' expects a number, found the unknown name 'r'"},
      {"shape pillar { sphere { } }\npilar { }", "unknown block 'pilar'; did you mean 'pillar'?"},
  };
  for (const BadShape& c : cases) {
    const std::string text = errors_of(c.source);
    EXPECT_TRUE(has(text, c.message)) << "source:\n" << c.source << "\ngot:\n" << text;
  }
}

}  // namespace
}  // namespace sdfc
