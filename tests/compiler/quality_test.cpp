// The quality knobs: `render { }` properties, presets, command-line
// overrides, and the code each puts in the shader (only what is chosen).
#include <gtest/gtest.h>

#include "driver/compile.h"
#include "driver/quality_overrides.h"
#include "codegen/half_precision.h"
#include "ir/render_quality.h"
#include "scene_helpers.h"

namespace sdfc {
namespace {

using test::errors_of;
using test::glsl_of;
using test::has;
using test::module_from;

TEST(Quality, TheDefaultsAreTheBalancedPreset) {
  ir::RenderSettings defaults;
  ir::RenderSettings balanced;
  ir::apply_preset(balanced, ir::Quality::Balanced);
  EXPECT_EQ(defaults.epsilon, balanced.epsilon);
  EXPECT_EQ(defaults.epsilon_pixels, balanced.epsilon_pixels);
  EXPECT_EQ(defaults.max_steps, balanced.max_steps);
  EXPECT_EQ(defaults.shadow_steps, balanced.shadow_steps);
  EXPECT_EQ(defaults.omega, balanced.omega);
  EXPECT_EQ(defaults.normals, balanced.normals);
}

TEST(Quality, APresetSetsItsKnobsAndPropertiesBesideItWin) {
  ir::Module draft = module_from("render { quality draft }\nsphere { }");
  ir::QualityKnobs knobs = ir::preset_knobs(ir::Quality::Draft);
  EXPECT_EQ(draft.settings.quality, ir::Quality::Draft);
  EXPECT_EQ(draft.settings.max_steps, knobs.max_steps);
  EXPECT_EQ(draft.settings.omega, knobs.omega);
  EXPECT_EQ(draft.settings.normals, knobs.normals);
  // Order in the block does not matter: the preset comes first.
  ir::Module mixed = module_from("render { omega 1.2; quality draft; normals central }\nsphere { }");
  EXPECT_EQ(mixed.settings.omega, 1.2);
  EXPECT_EQ(mixed.settings.normals, ir::NormalEstimator::Central);
  EXPECT_EQ(mixed.settings.max_steps, knobs.max_steps);
}

TEST(Quality, EveryKnobReadsFromRender) {
  ir::Module m = module_from(
      "render { epsilon_pixels 0.5; shadow_steps 99; omega 1.4; normals tetrahedral; shadows soft; softness 4; "
      "ambient_occlusion 6; ao_distance 0.3 }\nsphere { }");
  const ir::RenderSettings& s = m.settings;
  EXPECT_EQ(s.epsilon_pixels, 0.5);
  EXPECT_EQ(s.shadow_steps, 99u);
  EXPECT_EQ(s.omega, 1.4);
  EXPECT_EQ(s.normals, ir::NormalEstimator::Tetrahedral);
  EXPECT_EQ(s.shadows, ir::ShadowKind::Soft);
  EXPECT_EQ(s.softness, 4);
  EXPECT_EQ(s.ao_samples, 6u);
  EXPECT_EQ(s.ao_distance, 0.3);
}

TEST(Quality, ShadowRaysFollowTheScenesStepCapUnlessGivenTheirOwn) {
  EXPECT_EQ(module_from("render { max_steps 77 }\nsphere { }").settings.shadow_steps, 77u);
  EXPECT_EQ(module_from("render { max_steps 77; shadow_steps 20 }\nsphere { }").settings.shadow_steps, 20u);
}

TEST(Quality, BadValuesAreErrorsAtTheValue) {
  EXPECT_TRUE(has(errors_of("render { omega 2.5 }\nsphere { }"), "test.sdf:1:16: error: 'omega' must be in [1, 2]"));
  EXPECT_TRUE(has(errors_of("render { normals sobel }\nsphere { }"),
                  "error: 'normals' expects 'central', 'forward', 'tetrahedral' or 'analytic', found"));
  EXPECT_TRUE(has(errors_of("render { quality ultra }\nsphere { }"), "error: 'quality' expects 'draft', 'balanced' or 'exact'"));
  EXPECT_TRUE(has(errors_of("render { shadows on }\nsphere { }"), "error: 'shadows' expects 'hard' or 'soft'"));
  EXPECT_TRUE(has(errors_of("render { epsilon_pixels -1 }\nsphere { }"), "error:"));
  EXPECT_TRUE(has(errors_of("render { ambient_occlusion 65 }\nsphere { }"), "error: 'ambient_occlusion' must be a whole number from 0 to 64"));
}

TEST(QualityOverrides, FlagsParseAsTheLanguageDoes) {
  QualityOverrides o;
  EXPECT_EQ(set_quality_knob(o, "normals", "tetrahedral"), "");
  EXPECT_EQ(o.get(ir::Knob::normals), static_cast<double>(ir::NormalEstimator::Tetrahedral));
  EXPECT_NE(set_quality_knob(o, "normals", "tetra"), "");  // not a name render { } takes
  EXPECT_NE(set_quality_knob(o, "omega", "3"), "");
  EXPECT_NE(set_quality_knob(o, "epsilon", "0"), "");
  EXPECT_NE(set_quality_knob(o, "max_steps", "1.5"), "");
  EXPECT_NE(set_quality_knob(o, "bogus", "1"), "");
  EXPECT_EQ(set_quality_knob(o, "max_steps", "300"), "");
  EXPECT_EQ(o.describe(), "max_steps=300 normals=tetrahedral");
}

TEST(QualityOverrides, TheCommandLineWinsOverTheFileAndThePresetComesFirst) {
  CompileOptions options;
  ASSERT_EQ(set_quality_knob(options.quality, "max_steps", "64"), "");
  ASSERT_EQ(set_quality_knob(options.quality, "quality", "exact"), "");
  CompileOutput out = compile_source("t.sdf", "render { max_steps 1000; omega 1.7 }\nsphere { }", options);
  ASSERT_TRUE(out.ok) << out.diagnostics;
  EXPECT_EQ(out.module->settings.max_steps, 64u);  // the flag, over both the preset and the file
  EXPECT_EQ(out.module->settings.omega, ir::preset_knobs(ir::Quality::Exact).omega);  // the preset, over the file
}

TEST(QualityCodegen, OnlyTheChosenNormalEstimatorIsInTheShader) {
  std::string central = glsl_of("sphere { }");
  EXPECT_TRUE(has(central, "vec3 normal_central("));
  EXPECT_FALSE(has(central, "normal_tetrahedral"));
  EXPECT_FALSE(has(central, "normal_forward"));
  std::string tetra = glsl_of("render { normals tetrahedral }\nsphere { }");
  EXPECT_TRUE(has(tetra, "vec3 scene_normal(vec3 p, float h) { return normal_tetrahedral(p, h); }"));
  EXPECT_FALSE(has(tetra, "normal_central"));
}

// Analytic normals: the scene's gradient function and only the gradients and
// operators the scene uses; a primitive without a gradient differenced alone.
TEST(QualityCodegen, AnalyticNormalsDifferentiateOnlyWhatTheSceneUses) {
  std::string exact = glsl_of("render { normals analytic }\nsphere { }\nbox { position 2 0 0; rotate 0 30 0; blend smooth 0.2 }");
  EXPECT_TRUE(has(exact, "vec4 scene_gradient(vec3 p, float h) {"));
  EXPECT_TRUE(has(exact, "vec3 scene_normal(vec3 p, float h) { return normal_analytic(p, h); }"));
  EXPECT_TRUE(has(exact, "vec4 sdg_sphere("));
  EXPECT_TRUE(has(exact, "vec4 sdg_box("));
  EXPECT_TRUE(has(exact, "vec4 smooth_min_gradient("));
  EXPECT_FALSE(has(exact, "sdg_torus"));
  EXPECT_FALSE(has(exact, "chamfer_union_gradient"));
  EXPECT_FALSE(has(exact, "float tap"));  // every primitive has its gradient: no differences
  EXPECT_FALSE(has(exact, "normal_central"));
  EXPECT_FALSE(has(exact, "normal_tetrahedral"));
  std::string differenced = glsl_of("render { normals analytic }\npyramid { }");
  EXPECT_TRUE(has(differenced, "float tap = h * 0.57735027;"));
  EXPECT_TRUE(has(differenced, "+ vec3(1.0, 1.0, 1.0) * tap, 1.0, 1.0)"));
  EXPECT_FALSE(has(glsl_of("sphere { }"), "scene_gradient"));
}

// A union of more than 128 objects is a scene table, walked as data: no
// straight-line code to differentiate. Tetrahedral normals, and a warning.
TEST(QualityCodegen, AnalyticNormalsOverASceneTableFallBackWithAWarning) {
  std::string source = "render { normals analytic }\n";
  for (int i = 0; i < 200; ++i) source += "sphere { radius 0.2; position " + std::to_string(i) + " 0 0 }\n";
  CompileOptions options;
  options.stop_after_glsl = true;
  CompileOutput out = compile_source("big.sdf", source, options);
  ASSERT_TRUE(out.ok) << out.diagnostics;
  EXPECT_TRUE(has(out.diagnostics, "big.sdf: warning: analytic normals are not derived for a union of more than 128 objects"));
  EXPECT_TRUE(has(out.glsl, "return normal_tetrahedral(p, h); }"));
  EXPECT_FALSE(has(out.glsl, "scene_gradient"));
}

TEST(HalfPrecision, RetypesTypesLiteralsAndLiveParametersOnly) {
  codegen::HalfPrecisionText t = codegen::to_half_precision(
      "float f(vec3 p0, mat3 m) { return length(p0.xy) * 1.5 + .5 + 2e-3 + pc.params[3] + float(1u); }  // float 2.0");
  // length() becomes half_length(), defined first: the largest component
  // factored out, so it does not overflow where only the squares would (seed 8319).
  EXPECT_TRUE(t.text.starts_with("// length() without overflow")) << t.text;
  EXPECT_NE(t.text.find("float16_t half_length(f16vec3 v) {"), std::string::npos) << t.text;
  EXPECT_TRUE(t.text.ends_with(
      "float16_t f(f16vec3 p0, f16mat3 m) { return half_length(p0.xy) * 1.5hf + .5hf + 2e-3hf + float16_t(pc.params[3]) + "
      "float16_t(1u); }  // float 2.0"))
      << t.text;
  EXPECT_FALSE(t.out_of_range);
  EXPECT_EQ(codegen::to_half_precision("float d = 65504.0;").out_of_range, std::nullopt);
  EXPECT_EQ(codegen::to_half_precision("float d = 65520.0 + 1e30;").out_of_range, "65520.0");
  // Identifiers that contain a type name stay as they are.
  EXPECT_EQ(codegen::to_half_precision("floaty vec3x myvec3").text, "floaty vec3x myvec3");
}

// A primitive's half formula overflows far from a small shape (seed 4729):
// where its result is not finite, the 32-bit overload (the line's own
// literals, unsuffixed) gives it, clamped into half precision's range.
TEST(HalfPrecision, APrimitiveFallsBackTo32BitsWhereItsHalfResultIsNotFinite) {
  codegen::HalfPrecisionText t = codegen::to_half_precision(
      "  float d4 = sd_pyramid(p3, 0.31, pc.params[2]);  // line 49\n  float d5 = d4 * 0.25;\n");
  EXPECT_EQ(t.text,
            "  float16_t d4 = sd_pyramid(p3, 0.31hf, float16_t(pc.params[2]));  // line 49\n"
            "  if (!(abs(d4) <= 65504.0hf)) d4 = float16_t(clamp(sd_pyramid(p3, 0.31, pc.params[2]), -65504.0, 65504.0));\n"
            "  float16_t d5 = d4 * 0.25hf;\n");
}

// precision fp16: the distance and its snippets in half precision, the
// 32-bit interface the march calls, everything else (material) in 32 bits.
TEST(QualityCodegen, HalfPrecisionDistanceBesideA32BitInterface) {
  std::string half = glsl_of("render { precision fp16 }\nparam r { default 1; min 0.5; max 2 }\nsphere { radius r }\nbox { position 2 0 0; blend smooth 0.3 }");
  EXPECT_TRUE(has(half, "#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require"));
  EXPECT_TRUE(has(half, "float16_t sd_sphere(f16vec3 p, float16_t r) {"));
  EXPECT_TRUE(has(half, "float16_t smooth_min(float16_t a, float16_t b, float16_t k) {"));
  EXPECT_TRUE(has(half, "float16_t scene_distance(f16vec3 p) {"));
  EXPECT_TRUE(has(half, "float16_t(pc.params[0])"));
  EXPECT_TRUE(has(half, "float scene_distance(vec3 p) {\n  return float(scene_distance(f16vec3(p)));\n}"));
  EXPECT_TRUE(has(half, "float sd_sphere(vec3 p, float r) {"));  // 32-bit, for scene_material and the like
  std::string full = glsl_of("sphere { }");
  EXPECT_FALSE(has(full, "float16"));
  EXPECT_FALSE(has(full, "#define SDFC_HALF_DISTANCE"));
}

// Every example through glslang, spirv-opt and spirv-val with the knobs that
// generate new code: the gradient and the half-precision distance.
TEST(QualityCodegen, EveryExampleCompilesWithAnalyticNormalsAndHalfPrecision) {
  for (const std::string& name : test::example_names()) {
    for (const char* knob : {"normals=analytic", "precision=fp16"}) {
      std::string k(knob);
      CompileOptions options;
      ASSERT_EQ(set_quality_knob(options.quality, k.substr(0, k.find('=')), k.substr(k.find('=') + 1)), "");
      CompileOutput out = compile_source(std::string(SDFC_SOURCE_DIR) + "/examples/" + name + ".sdf", test::read_file(std::string(SDFC_SOURCE_DIR) + "/examples/" + name + ".sdf"), options);
      EXPECT_TRUE(out.ok && !out.spirv.empty()) << name << " " << knob << ":\n" << out.diagnostics;
    }
  }
}

TEST(QualityCodegen, HalfPrecisionOutOfRangeIsAnError) {
  CompileOptions options;
  options.stop_after_glsl = true;
  CompileOutput out = compile_source("big.sdf", "render { precision fp16; max_distance 1e6 }\nsphere { radius 70000 }", options);
  EXPECT_FALSE(out.ok);
  EXPECT_TRUE(has(out.diagnostics, "big.sdf: error: 'precision fp16': the scene needs the value 70000.0, beyond half precision's largest (65504)"))
      << out.diagnostics;
  EXPECT_TRUE(out.glsl.empty());
}

TEST(QualityCodegen, SoftShadowsAndOcclusionOnlyWhereChosen) {
  const std::string lit = "directional_light { shadows on }\nsphere { }";
  std::string hard = glsl_of(lit);
  EXPECT_TRUE(has(hard, "lit = scene_shadow(shadow_origin, l, max_t);"));
  EXPECT_TRUE(has(hard, "float scene_shadow(vec3 ro, vec3 rd, float max_t) { return hard_shadow(ro, rd, max_t); }"));
  EXPECT_FALSE(has(hard, "soft_shadow"));
  EXPECT_FALSE(has(hard, "ambient_occlusion"));
  EXPECT_FALSE(has(hard, "occlusion_normal(p"));
  EXPECT_FALSE(has(hard, "kSoftness"));
  std::string soft = glsl_of("render { shadows soft; softness 5; ambient_occlusion 3 }\n" + lit);
  EXPECT_TRUE(has(soft, "float scene_shadow(vec3 ro, vec3 rd, float max_t) { return soft_shadow(ro, rd, max_t); }"));
  EXPECT_FALSE(has(soft, "float hard_shadow("));
  EXPECT_TRUE(has(soft, "const float kSoftness = 5.0;"));
  EXPECT_TRUE(has(soft, "const uint kAoSamples = 3u;"));
  EXPECT_TRUE(has(soft, "color *= ambient_occlusion(p, occlusion_normal(p, h, n));"));
  // Occlusion samples along the nearest surface's own normal, not the
  // differenced one, which at a concave crease is the faces' bisector.
  EXPECT_TRUE(has(soft, "vec3 occlusion_normal(vec3 p, float h, vec3 n) { return normal_analytic(p, h); }"));
  EXPECT_TRUE(has(soft, "vec4 scene_gradient("));
  EXPECT_TRUE(has(glsl_of("render { ambient_occlusion 3; normals analytic }\n" + lit),
                  "vec3 occlusion_normal(vec3 p, float h, vec3 n) { return n; }"));
  // Unlit: no light, shadow or occlusion code at all.
  std::string unlit = glsl_of("sphere { }");
  for (const char* absent : {"struct SceneLight", "phong(n", "shadow_origin", "ambient_occlusion(p", "occlusion_normal(p"})
    EXPECT_FALSE(has(unlit, absent)) << absent;
  // Without occlusion, no gradient unless the normals are analytic.
  EXPECT_FALSE(has(hard, "scene_gradient("));
}

TEST(QualityCodegen, KnobsAreBakedConstants) {
  std::string g = glsl_of("render { omega 1.25; epsilon_pixels 0.75; shadow_steps 33 }\nsphere { }");
  EXPECT_TRUE(has(g, "const float kOverRelaxation = 1.25;"));
  EXPECT_TRUE(has(g, "const float kEpsilonPixels = 0.75;"));
  EXPECT_TRUE(has(g, "const uint kShadowSteps = 33u;"));
}

}  // namespace
}  // namespace sdfc
