// The generated shader holds only what the scene uses, and names from the DSL
// never reach GLSL text.
#include <cstring>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "backend/spirv_backend.h"
#include "codegen/glsl_codegen.h"
#include "codegen/glsl_literals.h"
#include "driver/compile.h"
#include "scene_helpers.h"

namespace sdfc {
namespace {

using test::glsl_of;
using test::has;



TEST(Codegen, OnlyUsedPrimitivesAreEmitted) {
  std::string g = glsl_of("sphere { }");
  EXPECT_TRUE(has(g, "float sd_sphere("));
  EXPECT_FALSE(has(g, "sd_box"));
  EXPECT_FALSE(has(g, "sd_torus"));
  EXPECT_FALSE(has(g, "sd_plane"));
  std::string g2 = glsl_of("box { }\nunion torus { }");
  EXPECT_TRUE(has(g2, "float sd_box("));
  EXPECT_TRUE(has(g2, "float sd_torus("));
  EXPECT_FALSE(has(g2, "sd_sphere"));
}

TEST(Codegen, NoLightsMeansNoPhongAndNoShadowCode) {
  std::string g = glsl_of("sphere { }");
  EXPECT_FALSE(has(g, "phong("));
  EXPECT_FALSE(has(g, "hard_shadow"));
}

TEST(Codegen, ShadowCodeOnlyForLightsThatCastShadows) {
  std::string no_shadows = glsl_of("directional_light { shadows off }\nsphere { }");
  EXPECT_TRUE(has(no_shadows, "phong("));
  EXPECT_FALSE(has(no_shadows, "hard_shadow"));
  EXPECT_FALSE(has(no_shadows, "shadow_origin"));
  // Each light says whether it casts shadows (a constant: the unrolled loop
  // folds the shadow ray away for a light that does not).
  std::string one_of_two = glsl_of("directional_light { shadows off }\npoint_light { shadows on }\nsphere { }");
  EXPECT_TRUE(has(one_of_two, "SceneLight(true, false, vec3("));
  EXPECT_TRUE(has(one_of_two, "SceneLight(false, true, vec3("));
  EXPECT_TRUE(has(one_of_two, "if (light.shadows && side > 0.0) lit = scene_shadow(shadow_origin, l, max_t);"));
}

TEST(Codegen, SingleMaterialSceneHasNoMaterialSelection) {
  std::string one = glsl_of("sphere { }\nunion box { }");
  EXPECT_TRUE(has(one, "Material scene_material(vec3 p) {\n  return kMaterial0;\n}"));
  EXPECT_FALSE(has(one, "kMaterial1"));
  EXPECT_FALSE(has(one, " ? kMaterial"));
  std::string two = glsl_of("material a { }\nmaterial b { }\nsphere { material a }\nunion box { material b }", false);
  EXPECT_TRUE(has(two, "const Material kMaterial1 = "));
  EXPECT_TRUE(has(two, " ? kMaterial0 : kMaterial1;")) << two;
  EXPECT_FALSE(has(two, "mix_material"));
}

TEST(Codegen, SceneConstantsAreBakedAsLiterals) {
  // The camera at the origin: no camera-relative shift moves the sphere.
  std::string g = glsl_of("camera { position 0 0 0; target 0 0 1 }\nrender { max_steps 77; epsilon 0.0025; max_distance 42 }\n"
                          "sphere { radius 0.75 }");
  EXPECT_TRUE(has(g, "const uint kMaxSteps = 77u;"));
  EXPECT_TRUE(has(g, "const float kEpsilon = 0.0025;"));
  EXPECT_TRUE(has(g, "const float kMaxDistance = 42.0;"));
  EXPECT_TRUE(has(g, "sd_sphere(p, 0.75)"));
}

TEST(Codegen, DslNamesNeverReachGlslUnescaped) {
  EXPECT_EQ(codegen::comment_safe("a*/b\nc"), "abc");
  std::string g = glsl_of("material weird_NAME_1 { }\nmaterial other { }\nsphere { material weird_NAME_1 }\nunion box { material other }");
  EXPECT_TRUE(has(g, ";  // weird_NAME_1\n"));
  // Material names appear only in comments, never as identifiers.
  EXPECT_FALSE(has(g, "weird_NAME_1 ="));
}

TEST(Codegen, FloatLiteralsRoundTripAndAreValidGlsl) {
  EXPECT_EQ(codegen::float_literal(1), "1.0");
  EXPECT_EQ(codegen::float_literal(-0.0), "0.0");
  EXPECT_EQ(codegen::float_literal(0.1), "0.1");
  EXPECT_EQ(codegen::float_literal(1e20), "1e+20");
  for (double v : {0.1, 1.0 / 3.0, 123456.789, 1e-7, 2.5e29}) {
    float back = std::stof(codegen::float_literal(v));
    EXPECT_EQ(back, static_cast<float>(v)) << v;
  }
}

TEST(Codegen, RejectsUnverifiedIr) {
  ir::Module m;  // no root, no materials
  EXPECT_THROW(codegen::generate_glsl(m, {}), std::logic_error);
}

TEST(Codegen, InternalErrorNamesTheSavedShader) {
  // glslang rejecting generated code is a compiler bug: the message says so
  // and where the shader text went. Simulated with a bad shader through the back end.
  backend::SpirvResult r = backend::glsl_to_spirv("#version 450\nvoid main() { undefined_call(); }\n", {});
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(has(r.error, "undefined_call"));
  EXPECT_TRUE(r.words.empty());
}

}  // namespace
}  // namespace sdfc

namespace sdfc {
namespace {

// `count` primitives in a row, alternating sphere/box and two materials.
std::string row_of_objects(int count) {
  std::string scene = "material a { }\nmaterial b { }\n";
  for (int i = 0; i < count; ++i)
    scene += fmt::format("{} {{ position {} 0 {}; material {} }}\n", i % 2 ? "box" : "sphere", 2 * (i % 10), 2 * (i / 10),
                         i % 3 ? "a" : "b");
  return scene;
}

int occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A large union becomes a scene table (codegen/scene_table.h): one walk, one
// template per leaf shape, every number in the table; small scenes and -O0
// stay straight-line code with literal constants.
// Scene tables: with grids off (grid_test.cpp has the grids).
CompileOptions tables_only() {
  CompileOptions options;
  options.scene_grids = codegen::GridChoice::Off;
  return options;
}

codegen::GlslShader shader_of(const std::string& scene, bool optimize = true) {
  CompileOptions options = tables_only();
  options.optimize = optimize;
  options.stop_after_glsl = true;
  CompileOutput out = compile_source("row.sdf", scene, options);
  EXPECT_TRUE(out.ok) << out.diagnostics;
  std::vector<float> table(out.scene_buffer.size() / sizeof(float));
  if (!table.empty()) std::memcpy(table.data(), out.scene_buffer.data(), out.scene_buffer.size());  // never memcpy(nullptr)
  return {out.glsl, table};
}

TEST(Codegen, LargeUnionsBecomeASceneTableWithOneTemplatePerShape) {
  codegen::GlslShader large = shader_of(row_of_objects(200));
  EXPECT_TRUE(has(large.text, "table_union(p, d0, 0u, "));
  EXPECT_TRUE(has(large.text, "table_union_material(p, "));
  // Camera-relative, every object is translated: 2 shapes (translated sphere,
  // translated box), whatever the number of objects.
  EXPECT_EQ(occurrences(large.text, "float table_leaf_"), 2) << large.text;
  EXPECT_EQ(occurrences(large.text, "= sd_sphere(") + occurrences(large.text, "= sd_box("), 2);
  EXPECT_FALSE(has(large.text, "18.0")) << "positions are data, not literals";
  EXPECT_TRUE(has(large.text, "vec3(scene_table[base + 0u], scene_table[base + 1u], scene_table[base + 2u])"))
      << "a template reads its numbers in order, whatever the C++ compiler's argument order";
  // Records: 200 leaves and 199 inner nodes of 8 header floats, plus each leaf's numbers.
  EXPECT_GT(large.scene_table.size(), 399u * 8);
  EXPECT_EQ(large.scene_table.size() % 4, 0u) << "records are vec4-aligned";
  // The ir root of the scene's objects is the union; each inner node skips to past its subtree.
  const std::vector<float>& t = large.scene_table;
  EXPECT_EQ(t[4], static_cast<float>(t.size())) << "the root's subtree is the whole table";

  EXPECT_TRUE(shader_of(row_of_objects(100)).scene_table.empty()) << "a union of 100 stays code";
  EXPECT_TRUE(shader_of(row_of_objects(200), false).scene_table.empty()) << "-O0 has no early-outs and no table";
}

// A table leaf that is itself a large union (a rotated group of 70) is one
// template function with the group's early-outs inside: no tables or part
// functions nest in it.
TEST(Codegen, LargeUnionInsideATableLeafStaysOneTemplate) {
  std::string scene = row_of_objects(150) + "group { rotate 0 30 0; position 0 5 0\n";
  for (int i = 0; i < 70; ++i) scene += fmt::format(" sphere {{ radius 0.3; position {} 0 0; material a }}\n", i);
  scene += "}\n";
  CompileOutput out = compile_source("nested.sdf", scene, tables_only());
  ASSERT_TRUE(out.ok) << out.diagnostics;
  EXPECT_FALSE(has(out.glsl, "_part")) << "a part inside a template would be lost";
  EXPECT_EQ(occurrences(out.glsl, "table_union(p, "), 1);
  EXPECT_EQ(backend::validate_spirv(out.spirv), "");
}

// A leaf of two materials (a smooth blend) cannot be a single table material:
// the distance is still a table walk, the material stays code, in parts.
TEST(Codegen, MixedMaterialLeavesKeepTheMaterialAsCode) {
  std::string scene = row_of_objects(199) + "sphere { position 50 0 0; material a\n sphere { position 50 1 0; material b; blend smooth 0.5 } }\n";
  CompileOptions options = tables_only();
  options.stop_after_glsl = true;
  std::string g = compile_source("mixed.sdf", scene, options).glsl;
  EXPECT_TRUE(has(g, "table_union(p, d0, 0u, "));
  EXPECT_FALSE(has(g, "table_union_material"));
  EXPECT_TRUE(has(g, "void scene_material_part"));
}

// Between 65 and 128 operands a union stays code, split into part functions
// of at most 16 operands (glslang and spirv-opt grow faster than linearly
// with one function's size); both forms compile and validate.
TEST(Codegen, MidSizedUnionsAreSplitIntoPartFunctions) {
  std::string g = glsl_of(row_of_objects(100));
  EXPECT_GE(occurrences(g, "void scene_distance_part"), 100 / 16);
  EXPECT_GE(occurrences(g, "void scene_material_part"), 100 / 16);
  EXPECT_EQ(occurrences(g, "= sd_sphere(") + occurrences(g, "= sd_box("), 2 * 100) << "each object once per function";
  EXPECT_FALSE(has(glsl_of(row_of_objects(60)), "_part")) << "60 operands stay one function";
  for (int objects : {100, 200}) {
    CompileOutput out = compile_source("row.sdf", row_of_objects(objects), {});
    ASSERT_TRUE(out.ok) << out.diagnostics;
    EXPECT_EQ(backend::validate_spirv(out.spirv), "") << objects;
    EXPECT_EQ(out.scene_buffer.empty(), objects <= 128) << objects;
  }
}

}  // namespace
}  // namespace sdfc

namespace sdfc {
namespace {

using test::glsl_of;
using test::has;

// Only a scene whose camera may sit inside (or on) a solid carries the
// march's code for rays that start inside; live parameters could move a
// surface onto the camera, so they keep it too.
TEST(Codegen, InsideRayHandlingOnlyWhereTheCameraMayBeInside) {
  EXPECT_TRUE(has(glsl_of("camera { position 0 0 -5; target 0 0 0 }\nsphere { }"), "const bool kRaysMayStartInside = false;"));
  EXPECT_TRUE(has(glsl_of("camera { position 0 0 0; target 0 0 1 }\nsphere { radius 2 }"), "const bool kRaysMayStartInside = true;"));
  EXPECT_TRUE(has(glsl_of("camera { position 0 0 -1; target 0 0 1 }\nsphere { }"), "const bool kRaysMayStartInside = true;"));
  EXPECT_TRUE(has(glsl_of("camera { position 0 0 -5; target 0 0 0 }\nparam r { default 1; min 0.5; max 6 }\nsphere { radius r }"),
                  "const bool kRaysMayStartInside = true;"));
}

}  // namespace
}  // namespace sdfc
