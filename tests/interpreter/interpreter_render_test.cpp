// The interpreter's render (the generic shader + the scene buffer) against the
// specialized shader's, on lavapipe with the validation layer: every example,
// and one small scene per primitive and per operator, together using every
// opcode (checked below). Tolerances in interpreter_support.h.
#include <algorithm>
#include <iostream>
#include <set>

#include <gtest/gtest.h>

#include "backend/interpreter/scene_encoding.h"
#include "interface.h"
#include "interpreter_layout.h"
#include "interpreter_support.h"
#include "render_support.h"

namespace sdfc {
namespace {

using namespace test;
constexpr std::uint32_t kSize = 64;

struct Scene {
  const char* name;
  const char* objects;  // the camera, two lights and the materials red and blue are added
};

// One per primitive; most are turned so that their transform is a full affine map.
const Scene kPrimitives[] = {
    {"sphere", "sphere { radius 0.8; position 0.1 0 0 }"},
    {"box", "box { size 1.2; rotate 20 30 0 }"},
    {"round_box", "round_box { size 1.2; rounding 0.2; rotate 20 30 0 }"},
    {"box_frame", "box_frame { size 1.4; thickness 0.15; rotate 20 30 0 }"},
    {"torus", "torus { radius 0.8; tube 0.25; rotate -30 0 0 }"},
    {"capped_torus", "capped_torus { radius 0.8; tube 0.2; angle 240; rotate -60 0 0 }"},
    {"link", "link { length 1; radius 0.5; tube 0.15; rotate 0 30 0 }"},
    {"infinite_cylinder", "infinite_cylinder { radius 0.4; rotate 0 0 70 }"},
    {"cylinder", "cylinder { radius 0.6; height 1.4; rotate 20 0 0 }"},
    {"rounded_cylinder", "rounded_cylinder { radius 0.6; height 1.4; rounding 0.15; rotate 20 0 0 }"},
    {"cone", "cone { radius 0.7; height 1.4; position 0 -0.7 0 }"},
    {"capped_cone", "capped_cone { height 1.4; bottom_radius 0.7; top_radius 0.3; rotate 20 0 0 }"},
    {"round_cone", "round_cone { height 1.6; bottom_radius 0.5; top_radius 0.25; rotate 0 0 20 }"},
    {"plane", "plane { normal 0.2 1 -0.3; position 0 -0.5 0 }"},
    {"hex_prism", "hex_prism { radius 0.7; height 1; rotate 30 20 0 }"},
    {"tri_prism", "tri_prism { radius 0.8; height 1; rotate 30 20 0 }"},
    {"capsule", "capsule { radius 0.35; height 1.6; rotate 0 0 30 }"},
    {"ellipsoid", "ellipsoid { size 1.6 0.8 1.2; rotate 0 30 0 }"},
    {"octahedron", "octahedron { size 1.6; rotate 0 20 10 }"},
    {"pyramid", "pyramid { size 1.2; height 1.2; position 0 -0.6 0; rotate 0 20 0 }"},
};

// One per operator, with two materials where the operator chooses or blends them.
const Scene kOperators[] = {
    {"union", "sphere { radius 0.7; position -0.4 0 0; material red }\nsphere { radius 0.7; position 0.4 0.2 0; material blue }"},
    {"intersect", "box { size 1.2; material red }\nintersect sphere { radius 0.8; material blue }"},
    {"subtract", "box { size 1.2; material red }\nsubtract sphere { radius 0.75; position 0.3 0.3 -0.3; material blue }"},
    {"smooth_union",
     "box { size 1.2; material red }\nsphere { radius 0.7; position 0.6 0.5 -0.5; blend smooth 0.5; material blue }"},
    {"smooth_intersect",
     "box { size 1.2; material red }\nintersect sphere { radius 0.8; position 0.3 0.3 -0.3; blend smooth 0.3; material blue }"},
    {"smooth_subtract",
     "box { size 1.2; material red }\nsubtract sphere { radius 0.7; position 0.5 0.5 -0.5; blend smooth 0.3; material blue }"},
    {"smooth_zero", "box { size 1.2; material red }\nsphere { radius 0.7; position 0.6 0.5 -0.5; blend smooth 0; material blue }"},
    {"chamfer_union", "box { size 1.2; material red }\nbox { size 1; position 0.7 0.6 0; blend chamfer 0.2; material blue }"},
    {"stairs_union", "box { size 1.2; material red }\nbox { size 1; position 0.7 0.6 0; blend stairs 0.3 3; material blue }"},
    {"columns_union", "box { size 1.2; material red }\nbox { size 1; position 0.7 0.6 0; blend columns 0.4 4; material blue }"},
    {"groove_subtract",
     "box { size 1.2; material red }\nsubtract sphere { radius 0.8; position 0.3 0.3 -0.3; blend groove 0.1 0.15; material blue }"},
    {"tongue_union",
     "box { size 1.2; material red }\nsphere { radius 0.8; position 0.3 0.3 -0.3; blend tongue 0.1 0.15; material blue }"},
    {"round", "box { size 1.2; round 0.15; rotate 0 30 0\n sphere { radius 0.3; position 0.7 0.7 -0.7; material blue } }"},
    {"onion", "sphere { radius 1; onion 0.1 0.03\n subtract box { size 1.2; position 0 0 -0.8 } }"},
    {"elongate", "torus { radius 0.5; tube 0.15; elongate 0.4 0 0.1; rotate -60 0 0 }"},
    {"displace", "sphere { radius 1; displace 0.08 8 }"},
    {"twist_x", "box { size 2 0.7 0.7; twist 60 x }"},
    {"twist_y", "box { size 0.7 2 0.7; twist 60; material blue\n sphere { radius 0.3; position 0.35 0 0; material red } }"},
    {"twist_z", "box { size 0.7 0.7 2; twist 60 z; rotate 0 40 0 }"},
    {"twist_unbounded", "plane { twist 20 z; position 0 -0.8 0 }\nsphere { radius 0.5 }"},
    {"bend", "box { size 2.6 0.5 0.8; bend 35 }"},
    {"repeat_infinite", "sphere { radius 0.3; repeat 1 0 1 }"},
    {"repeat_limited", "box { size 0.3; repeat 0.6 0.6 0; repeat_count 3 3 0; material blue }"},
    {"mirror", "group { mirror x\n sphere { radius 0.5; position 0.8 0 0; material blue } }\nbox { size 0.5; material red }"},
    {"repeat_polar",
     "group { repeat_polar 5\n box { size 0.4; position 1 0 0; rotate 0 20 0; material blue }\n sphere { radius 0.25; position 1 "
     "0.4 0; material red } }"},
    {"repeat_polar_z", "torus { radius 0.3; tube 0.08; position 1 0 0; rotate 90 0 0; repeat_polar 7 z }"},
    {"transformed_group",
     "group { rotate 10 30 0; scale 1.2 0.8 1\n box { size 1 0.6 1; material red }\n sphere { radius 0.4; position 0 0.4 0; "
     "material blue } }"},
    {"translated_group",
     "group { position 0.2 -0.2 0.1\n box { size 1; material red }\n subtract sphere { radius 0.5; position -0.3 0.3 -0.3 } }"},
    {"nested_modifiers",
     "group { twist 30\n box { size 0.8 1.6 0.8; round 0.1\n subtract sphere { radius 0.55; blend smooth 0.1; material blue } } }"},
    {"early_outs",
     "sphere { radius 0.3; position -1 0 0; material red }\nbox { size 0.4; position -0.3 0.2 0; rotate 0 30 0 }\n"
     "torus { radius 0.3; tube 0.1; position 0.4 0 0; material blue }\ngroup { position 1 0.3 0\n sphere { radius 0.25 }\n "
     "box { size 0.3; position 0 -0.4 0; material blue } }\nplane { position 0 -1 0; material red }"},
};

std::string with_camera(const char* objects) {
  return std::string("camera { position 0 1.5 -4; target 0 0 0; fov 55 }\nrender { max_steps 160 }\n"
                     "material red { diffuse 0.9 0.2 0.15; specular 0.6; shininess 48 }\n"
                     "material blue { diffuse 0.2 0.35 0.9; specular 0.3; shininess 12 }\n"
                     "directional_light { direction -0.4 -1 0.5; shadows on }\n"
                     "point_light { position 2 3 -2; color 0.5 0.6 1; intensity 0.6; shadows off }\n") +
         objects + "\n";
}

void PrintTo(const Scene& s, std::ostream* os) { *os << s.name; }

// Renders `source` both ways at -O (and distance view), and checks them against each other.
void check_scene(const std::string& label, const std::string& source, bool optimize = true) {
  CompileOutput specialized = compile(source, optimize);
  CompileOutput interpreted = compile_interpreted(source, optimize);
  ASSERT_TRUE(specialized.ok && interpreted.ok) << specialized.diagnostics << interpreted.diagnostics;
  std::uint64_t bound = lavapipe_loop_bound(interpreted);
  std::cout << "[ " << label << " ] " << program_opcodes(interpreted.scene_buffer).size()
            << " instructions; loop iterations per invocation at most " << bound << "\n";
  if (bound > kLavapipeLoopLimit)
    std::cout << "[ " << label << " ] note: the bound exceeds lavapipe's " << kLavapipeLoopLimit
              << " loop iterations; a ray that used every step would be cut short\n";
  rt::Frame interp = render_interpreted(interpreted, iface::kViewShaded, kSize, kSize);
  rt::Frame spec = render(specialized, iface::kViewShaded, kSize, kSize);
  expect_frames_agree(label, interp, spec);
  std::size_t hits = 0;
  for (std::size_t i = 0; i < std::size_t{kSize} * kSize; ++i) hits += spec.pixels[4 * i + 3] >= 0;
  EXPECT_GT(hits, std::size_t{kSize} * kSize / 20) << label << ": the shape should be in view";

  // The distance view marches identically and writes no colour.
  rt::Frame distance = render_interpreted(interpreted, iface::kViewDistance, kSize, kSize);
  std::size_t same_t = 0, coloured = 0;
  for (std::size_t i = 0; i < std::size_t{kSize} * kSize; ++i) {
    same_t += distance.pixels[4 * i + 3] == interp.pixels[4 * i + 3];
    coloured += distance.pixels[4 * i] != 0 || distance.pixels[4 * i + 1] != 0 || distance.pixels[4 * i + 2] != 0;
  }
  EXPECT_EQ(same_t, std::size_t{kSize} * kSize) << label;
  EXPECT_EQ(coloured, 0u) << label;
  EXPECT_TRUE(context().validation_messages().empty())
      << "validation layer: " << (context().validation_messages().empty() ? "" : context().validation_messages().front());
}

class ExampleInterpreted : public ::testing::TestWithParam<std::string> {};

TEST_P(ExampleInterpreted, MatchesTheSpecializedShader) {
  check_scene(GetParam(), read(std::string(SDFC_SOURCE_DIR) + "/examples/" + GetParam() + ".sdf"));
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleInterpreted, ::testing::ValuesIn(examples()),
                         [](const auto& info) { return info.param; });

class PrimitiveInterpreted : public ::testing::TestWithParam<Scene> {};

TEST_P(PrimitiveInterpreted, MatchesTheSpecializedShader) { check_scene(GetParam().name, with_camera(GetParam().objects)); }

INSTANTIATE_TEST_SUITE_P(Primitives, PrimitiveInterpreted, ::testing::ValuesIn(kPrimitives),
                         [](const auto& info) { return std::string(info.param.name); });

class OperatorInterpreted : public ::testing::TestWithParam<Scene> {};

TEST_P(OperatorInterpreted, MatchesTheSpecializedShader) { check_scene(GetParam().name, with_camera(GetParam().objects)); }

INSTANTIATE_TEST_SUITE_P(Operators, OperatorInterpreted, ::testing::ValuesIn(kOperators),
                         [](const auto& info) { return std::string(info.param.name); });

// Without the IR passes (no union hierarchy, no early-outs) the two agree too.
TEST(Interpreted, MatchesTheSpecializedShaderAtO0) {
  check_scene("showcase -O0", read(std::string(SDFC_SOURCE_DIR) + "/examples/showcase.sdf"), false);
  check_scene("early_outs -O0", with_camera(kOperators[std::size(kOperators) - 1].objects), false);
}

// The scenes above run every instruction the shader has, every primitive
// with and without a fused transform, and every operator.
TEST(Interpreted, TestScenesUseEveryOpcode) {
  std::set<std::string> used;
  auto add = [&](const std::string& source, bool optimize) {
    CompileOutput out = compile_interpreted(source, optimize);
    for (const std::string& name : program_opcodes(out.scene_buffer)) {
      used.insert(name);
      used.insert(name.substr(0, name.find(':')));  // the opcode, whether or not a transform is fused into it
    }
  };
  for (const std::string& name : examples()) add(read(std::string(SDFC_SOURCE_DIR) + "/examples/" + name + ".sdf"), true);
  for (const Scene& s : kPrimitives) add(with_camera(s.objects), true);
  for (const Scene& s : kOperators) add(with_camera(s.objects), true);
  add(read(std::string(SDFC_SOURCE_DIR) + "/examples/showcase.sdf"), false);
  add(with_camera(kOperators[std::size(kOperators) - 1].objects), false);
  std::vector<std::string> missing;
  for (std::uint32_t op = 0; op < interp::kOpCount; ++op)
    if (!used.count(interp::opcode_name(op))) missing.push_back(interp::opcode_name(op));
  for (const char* fused : {"sphere:translated", "box:affine"})
    if (!used.count(fused)) missing.push_back(fused);
  std::string list;
  for (const std::string& m : missing) list += " " + m;
  EXPECT_TRUE(missing.empty()) << "no test scene uses:" << list;
}

// The instrumented builds count the same primitive evaluations: the program
// evaluates what the specialized code evaluates, and the early-outs skip the
// same operands.
TEST(Interpreted, InstrumentedCountsMatchTheSpecializedShader) {
  std::string scene = with_camera(kOperators[std::size(kOperators) - 1].objects);
  for (bool optimize : {false, true}) {
    SCOPED_TRACE(optimize ? "-O" : "-O0");
    CompileOptions options;
    options.instrument_evaluations = true;
    options.optimize = optimize;
    CompileOutput spec = compile_source("t.sdf", scene, options);
    CompileOutput interp = compile_interpreted(scene, optimize, true);
    ASSERT_TRUE(spec.ok) << spec.diagnostics;
    rt::Frame fs = render(spec, iface::kViewDistance, 48, 48);
    rt::Frame fi = render_interpreted(interp, iface::kViewDistance, 48, 48);
    std::size_t equal = 0, counted = 0;
    for (std::size_t i = 0; i < 48 * 48; ++i) {
      equal += fs.pixels[4 * i] == fi.pixels[4 * i];
      counted += fi.pixels[4 * i] > 0;
    }
    EXPECT_EQ(counted, 48u * 48u);
    EXPECT_GE(equal, 48u * 48u * 99 / 100) << equal << " of " << 48 * 48 << " pixels count the same evaluations";
  }
}

// The generic shader is the same whatever the scene.
TEST(Interpreted, ShaderDoesNotDependOnTheScene) {
  CompileOutput a = compile_interpreted(with_camera(kPrimitives[0].objects));
  CompileOutput b = compile_interpreted(read(std::string(SDFC_SOURCE_DIR) + "/examples/showcase.sdf"));
  EXPECT_EQ(a.spirv, b.spirv);
  EXPECT_EQ(a.glsl, b.glsl);
  EXPECT_NE(a.scene_buffer, b.scene_buffer);
}

}  // namespace
}  // namespace sdfc
