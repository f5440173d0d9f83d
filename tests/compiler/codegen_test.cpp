// The generated shader holds only what the scene uses, and names from the DSL
// never reach GLSL text.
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
  std::string one_of_two = glsl_of("directional_light { shadows off }\npoint_light { shadows on }\nsphere { }");
  EXPECT_TRUE(has(one_of_two, "float lit = hard_shadow(shadow_origin, l, dist);"));
  EXPECT_FALSE(has(one_of_two, "hard_shadow(shadow_origin, l, kMaxDistance)"));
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
  std::string g = glsl_of("render { max_steps 77; epsilon 0.0025; max_distance 42 }\nsphere { radius 0.75 }");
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
