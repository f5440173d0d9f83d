// Each quality knob rendered on the GPU (lavapipe, validated) against the CPU
// double-precision reference of the same look (reference/shading.h, traced
// with a tiny epsilon), through the sweep's own metrics (accuracy/). The
// tolerances are the errors a user would call right for that setting; a
// broken knob (a flipped normal, a shadow that never lands, a relaxed march
// that skips a surface) breaks them by orders of magnitude. Also the
// knobs' promises that are counts, not times: over-relaxation takes fewer
// march steps, the 4-tap normals fewer evaluations.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "driver/compile.h"
#include "driver/quality_overrides.h"
#include "interface.h"
#include "render_comparison.h"
#include "render_stats.h"
#include "render_support.h"
#include "shading.h"
#include "image_output.h"
#include "spirv_file.h"

namespace sdfc {
namespace {

constexpr std::uint32_t kWidth = 96, kHeight = 72;
constexpr double kReferenceEpsilon = 1e-6;

// The seed's figure 3 (plane, sphere, rotated box, a shadowing light) and a
// smooth blend for the normals.
const char* kScene = R"(
camera { position 0 2.5 -6; target 0 0.5 0; fov 50 }
directional_light { direction -0.6 -1 0.4; shadows on }
plane { }
sphere { radius 1; position -1.2 1 0 }
box { size 1.4; position 1.3 0.7 0.5; rotate 0 30 0 }
sphere { radius 0.6; position 0.2 0.4 -1.2; blend smooth 0.4 }
)";

// The stated tolerances of a setting (see MatchesTheReference).
struct Tolerance {
  double mismatch_percent = 0.5, depth_p99 = 1.0, normal_mean_degrees = 1.0, visible_percent = 1.5;
};
// A pixel-relative epsilon stops rays that pass within that fraction of a
// pixel of an edge (silhouettes grow by it) and stops short along grazing
// rays (the depth error along the ray is epsilon / sin of the angle): it is
// judged by the picture, not the depth.
constexpr Tolerance kPixelRelative{1.0, 1e9, 2.0, 3.0};
constexpr Tolerance kDraft{1.5, 1e9, 3.0, 5.0};
// Half-precision distances resolve about 1/1000 of the distance from the
// camera (tolerances.glsl's half spacing), and hit within 16 such spacings:
// silhouettes and shadow edges move by that. Judged by the picture.
constexpr Tolerance kHalf{3.0, 1e9, 6.0, 15.0};

struct Knobs {
  std::string label;
  std::vector<std::pair<std::string, std::string>> values;
  Tolerance tolerance = {};
};

void PrintTo(const Knobs& knobs, std::ostream* os) { *os << knobs.label; }

QualityOverrides overrides_of(const Knobs& knobs) {
  QualityOverrides o;
  for (const auto& [name, value] : knobs.values) EXPECT_EQ(set_quality_knob(o, name, value), "") << name;
  return o;
}

struct Measured {
  accuracy::ErrorReport error;
  rt::RenderStats stats;
};

Measured measure(const Knobs& knobs) {
  CompileOptions options;
  options.quality = overrides_of(knobs);
  CompileOutput out = compile_source("scene.sdf", kScene, options);
  options.instrument_evaluations = true;
  CompileOutput counted = compile_source("scene.sdf", kScene, options);
  if (!out.ok || !counted.ok) {
    ADD_FAILURE() << out.diagnostics;
    return {};
  }
  const rt::Frame shaded = test::render(out, iface::kViewShaded, kWidth, kHeight);
  const rt::Frame normals = test::render(out, iface::kViewNormal, kWidth, kHeight);
  const rt::Frame steps = test::render(out, iface::kViewSteps, kWidth, kHeight);
  const rt::Frame evaluations = test::render(counted, iface::kViewShaded, kWidth, kHeight);
  reference::ShadedImage ref =
      reference::shade(*out.module, kWidth, kHeight, 0, reference::TraceOptions::exact(kReferenceEpsilon));
  EXPECT_EQ(ref.trace.exhausted, 0u) << "the reference must converge";
  Measured m;
  m.error = accuracy::compare(accuracy::from_frames(shaded, &normals), accuracy::from_reference(ref),
                              reference::pixel_angle(*out.module, kHeight));
  m.stats = rt::render_stats(shaded, &steps, &evaluations);
  const accuracy::ErrorReport& e = m.error;
  std::printf("%-36s mismatch %zu px, depth p99 %.3f px (max %.1f), normal mean %.3f deg p99 %.2f, PSNR %.1f dB, visible %zu px; "
              "steps %.2f, evaluations %.1f\n",
              knobs.label.c_str(), e.hit_mismatches, e.depth_p99, e.depth_max, e.normal_mean_degrees, e.normal_p99_degrees,
              e.psnr_db, e.visible_pixels, m.stats.steps_mean, m.stats.evaluations_mean);
  return m;
}

class QualityKnob : public testing::TestWithParam<Knobs> {};

// Stated tolerances (Tolerance's defaults): hit/miss differs on at most 0.5 %
// of pixels (silhouette pixels); depth within 1 pixel footprint at p99;
// normals within 1 degree on average; at most 1.5 % of pixels visibly
// different (> 8/255), which the shadow and silhouette edges of a 96x72 image
// take; no ray out of steps. Looser for a pixel-relative epsilon and draft.
TEST_P(QualityKnob, MatchesTheReference) {
  Measured m = measure(GetParam());
  const Tolerance& t = GetParam().tolerance;
  EXPECT_LE(m.error.hit_mismatch_percent, t.mismatch_percent);
  EXPECT_LE(m.error.depth_p99, t.depth_p99);
  EXPECT_LE(m.error.normal_mean_degrees, t.normal_mean_degrees);
  EXPECT_LE(m.error.visible_percent, t.visible_percent);
  EXPECT_EQ(m.stats.exhausted_primary, 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Knobs, QualityKnob,
    testing::Values(Knobs{"defaults", {}}, Knobs{"epsilon_pixels", {{"epsilon", "1e-5"}, {"epsilon_pixels", "0.25"}}, kPixelRelative},
                    Knobs{"omega", {{"omega", "1.5"}}}, Knobs{"forward", {{"normals", "forward"}}},
                    Knobs{"tetrahedral", {{"normals", "tetrahedral"}}}, Knobs{"analytic", {{"normals", "analytic"}}},
                    Knobs{"soft_shadows", {{"shadows", "soft"}, {"softness", "8"}}},
                    Knobs{"ambient_occlusion", {{"ambient_occlusion", "5"}, {"ao_distance", "0.4"}}},
                    Knobs{"draft", {{"quality", "draft"}}, kDraft}, Knobs{"exact", {{"quality", "exact"}}},
                    Knobs{"shadow_steps", {{"shadow_steps", "64"}}}, Knobs{"fp16", {{"precision", "fp16"}}, kHalf},
                    Knobs{"fp16_analytic", {{"precision", "fp16"}, {"normals", "analytic"}}, kHalf}),
    [](const testing::TestParamInfo<Knobs>& info) { return info.param.label; });

TEST(QualityKnobCounts, OverRelaxationTakesFewerStepsAndMissesNothing) {
  Measured plain = measure({"omega 1", {{"omega", "1"}}});
  Measured relaxed = measure({"omega 1.5", {{"omega", "1.5"}}});
  EXPECT_LT(relaxed.stats.steps_mean, 0.9 * plain.stats.steps_mean);
  EXPECT_LE(relaxed.error.hit_mismatches, plain.error.hit_mismatches);
}

TEST(QualityKnobCounts, FourTapNormalsEvaluateLess) {
  Measured central = measure({"central", {{"normals", "central"}}});
  Measured tetrahedral = measure({"tetrahedral", {{"normals", "tetrahedral"}}});
  Measured forward = measure({"forward", {{"normals", "forward"}}});
  // Two taps fewer per hit pixel, each a whole-scene evaluation (5 primitives).
  EXPECT_LT(tetrahedral.stats.evaluations_mean, central.stats.evaluations_mean - 1.0);
  EXPECT_LT(forward.stats.evaluations_mean, central.stats.evaluations_mean - 1.0);
  // One evaluation of the scene, with its gradient: fewer than four.
  Measured analytic = measure({"analytic", {{"normals", "analytic"}}});
  EXPECT_LT(analytic.stats.evaluations_mean, tetrahedral.stats.evaluations_mean - 1.0);
}

// The runtime enables shaderFloat16 where the device has it (lavapipe does)
// and refuses a half-precision shader where it does not: the SPIR-V says
// which it is.
TEST(QualityKnobPrecision, HalfPrecisionDeclaresFloat16AndRendersFinitePixels) {
  CompileOptions options;
  CompileOutput full = compile_source("scene.sdf", kScene, options);
  ASSERT_EQ(set_quality_knob(options.quality, "precision", "fp16"), "");
  CompileOutput half = compile_source("scene.sdf", kScene, options);
  ASSERT_TRUE(full.ok && half.ok) << full.diagnostics << half.diagnostics;
  EXPECT_FALSE(rt::declares_capability(full.spirv, rt::kCapabilityFloat16));
  EXPECT_TRUE(rt::declares_capability(half.spirv, rt::kCapabilityFloat16));
  if (!test::context().supports_float16()) GTEST_SKIP() << "this device has no shaderFloat16";
  for (std::uint32_t view : {iface::kViewShaded, iface::kViewNormal}) {
    const rt::Frame frame = test::render(half, view, kWidth, kHeight);
    EXPECT_EQ(rt::count_non_finite(frame), 0u);
  }
}

// A shadow ray leaves the surface clear of the hit tolerance. In half
// precision the normal's step is 16 hit tolerances, and starting twice that
// out lifted a floor point 14 units from the camera over the unit box beside
// it: the box's shadow drew as a dash. Tolerance: the pixels the shadow
// darkens (by more than 0.05 in some channel against the same scene without
// shadows) in half precision are at least 80 % as many as in 32 bits.
TEST(QualityKnobPrecision, HalfPrecisionShadowsFallWhereFullPrecisionOnesDo) {
  if (!test::context().supports_float16()) GTEST_SKIP() << "this device has no shaderFloat16";
  auto scene = [](const char* shadows) {
    return fmt::format("camera {{ position 0 2 -14; target 0 0 0; fov 20 }}\npoint_light {{ position 3 6 -4; shadows {} }}\n"
                       "plane {{ normal 0 1 0; position 0 -1 0 }}\nbox {{ size 1; position 1 0 0 }}\n",
                       shadows);
  };
  auto shadowed_pixels = [&](const char* precision) {
    CompileOptions options;
    EXPECT_EQ(set_quality_knob(options.quality, "precision", precision), "");
    CompileOutput lit = compile_source("scene.sdf", scene("on"), options);
    CompileOutput unshadowed = compile_source("scene.sdf", scene("off"), options);
    EXPECT_TRUE(lit.ok && unshadowed.ok) << lit.diagnostics << unshadowed.diagnostics;
    const rt::Frame a = test::render(lit, iface::kViewShaded, 160, 100);
    const rt::Frame b = test::render(unshadowed, iface::kViewShaded, 160, 100);
    std::size_t count = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4)
      count += b.pixels[i] - a.pixels[i] > 0.05f || b.pixels[i + 1] - a.pixels[i + 1] > 0.05f || b.pixels[i + 2] - a.pixels[i + 2] > 0.05f;
    return count;
  };
  const std::size_t full = shadowed_pixels("fp32"), half = shadowed_pixels("fp16");
  EXPECT_GT(full, 100u);
  EXPECT_GE(double(half), 0.8 * double(full)) << half << " shadowed pixels in fp16, " << full << " in fp32";
}

TEST(QualityKnobCounts, PixelRelativeEpsilonStopsSoonerThanATinyAbsoluteOne) {
  Measured tiny = measure({"epsilon 1e-5", {{"epsilon", "1e-5"}}});
  Measured relative = measure({"epsilon_pixels 0.5", {{"epsilon", "1e-5"}, {"epsilon_pixels", "0.5"}}});
  EXPECT_LT(relative.stats.steps_mean, tiny.stats.steps_mean);
}

TEST(QualityKnobCounts, AmbientOcclusionDarkensTheCrevices) {
  // The same scene with and without occlusion: shading can only lose light.
  CompileOptions options;
  CompileOutput plain = compile_source("scene.sdf", kScene, options);
  ASSERT_EQ(set_quality_knob(options.quality, "ambient_occlusion", "5"), "");
  CompileOutput occluded = compile_source("scene.sdf", kScene, options);
  const rt::Frame a = test::render(plain, iface::kViewShaded, kWidth, kHeight);
  const rt::Frame b = test::render(occluded, iface::kViewShaded, kWidth, kHeight);
  std::size_t darker = 0, brighter = 0;
  for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
    float la = a.pixels[i] + a.pixels[i + 1] + a.pixels[i + 2], lb = b.pixels[i] + b.pixels[i + 1] + b.pixels[i + 2];
    darker += lb < la - 1e-4f;
    brighter += lb > la + 1e-4f;
  }
  EXPECT_GT(darker, 100u);
  EXPECT_EQ(brighter, 0u);
}

}  // namespace
}  // namespace sdfc

namespace sdfc {
namespace {

// The interpreter reads the same knobs from its scene buffer and splices the
// same GLSL (normals/, lighting/, march.glsl): its picture must be the
// specialized shader's. Tolerance: at most 0.5 % of pixels differ by more
// than 2/255 in some channel (the two shaders round differently).
TEST(QualityKnobInterpreter, RendersTheKnobsAsTheSpecializedShaderDoes) {
  const std::vector<std::pair<std::string, std::string>> knobs = {
      {"omega", "1.5"}, {"normals", "tetrahedral"}, {"shadows", "soft"}, {"ambient_occlusion", "4"},
      {"epsilon_pixels", "0.25"}, {"shadow_steps", "100"}};
  CompileOptions options;
  for (const auto& [name, value] : knobs) ASSERT_EQ(set_quality_knob(options.quality, name, value), "");
  CompileOutput specialized = compile_source("scene.sdf", kScene, options);
  options.backend = Backend::Interpret;
  CompileOutput interpreted = compile_source("scene.sdf", kScene, options);
  ASSERT_TRUE(specialized.ok && interpreted.ok) << specialized.diagnostics << interpreted.diagnostics;
  for (std::uint32_t view : {iface::kViewShaded, iface::kViewNormal}) {
    const rt::Frame a = test::render(specialized, view, kWidth, kHeight);
    const rt::Frame b = test::render(interpreted, view, kWidth, kHeight);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
      bool differs = false;
      for (int c = 0; c < 3; ++c) differs |= std::abs(a.pixels[i + c] - b.pixels[i + c]) > 2.0f / 255;
      differing += differs;
    }
    std::printf("view %u: %zu of %zu pixels differ by > 2/255\n", view, differing, a.pixels.size() / 4);
    EXPECT_LE(differing, a.pixels.size() / 4 / 200);
  }
}

}  // namespace
}  // namespace sdfc
