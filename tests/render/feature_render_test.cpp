// One small scene per modeling feature, rendered on the GPU and traced by the
// CPU reference (tolerances in render_support.h), plus checks of what a
// feature must do to the picture.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "evaluator.h"
#include "image_output.h"
#include "interface.h"
#include "ir/camera_rays.h"
#include "render_support.h"

namespace sdfc {
namespace {

using namespace test;
constexpr std::uint32_t kSize = 64;

struct Feature {
  const char* name;
  const char* scene;  // objects only; camera and light are added
};

const Feature kFeatures[] = {
    {"smooth_union", "box { size 1.2 }\nsphere { radius 0.7; position 0.6 0.5 -0.5; blend smooth 0.5 }"},
    {"smooth_intersect", "box { size 1.2 }\nintersect sphere { radius 0.8; position 0.3 0.3 -0.3; blend smooth 0.3 }"},
    {"smooth_subtract", "box { size 1.2 }\nsubtract sphere { radius 0.7; position 0.5 0.5 -0.5; blend smooth 0.3 }"},
    {"smooth_zero", "box { size 1.2 }\nsphere { radius 0.7; position 0.6 0.5 -0.5; blend smooth 0 }"},
    {"chamfer_union", "box { size 1.2 }\nbox { size 1; position 0.7 0.6 0; blend chamfer 0.2 }"},
    {"stairs_union", "box { size 1.2 }\nbox { size 1; position 0.7 0.6 0; blend stairs 0.3 3 }"},
    {"columns_union", "box { size 1.2 }\nbox { size 1; position 0.7 0.6 0; blend columns 0.4 4 }"},
    {"groove_subtract", "box { size 1.2 }\nsubtract sphere { radius 0.8; position 0.3 0.3 -0.3; blend groove 0.1 0.15 }"},
    {"tongue_union", "box { size 1.2 }\nsphere { radius 0.8; position 0.3 0.3 -0.3; blend tongue 0.1 0.15 }"},
    {"elongate", "torus { radius 0.5; tube 0.15; elongate 0.4 0 0.1; rotate -60 0 0 }"},
    {"round", "box { size 1.2; round 0.15 }"},
    {"onion", "sphere { radius 1; onion 0.1 0.03\n subtract box { size 1.2; position 0 0 -0.8 } }"},
    {"displace", "sphere { radius 1; displace 0.08 8 }"},
    {"twist", "box { size 0.7 2 0.7; twist 60 }"},
    {"bend", "box { size 2.6 0.5 0.8; bend 35 }"},
    {"repeat_infinite", "sphere { radius 0.3; repeat 1 0 1 }"},
    {"repeat_limited", "box { size 0.3; repeat 0.6 0.6 0; repeat_count 3 3 0 }"},
    {"mirror", "group { mirror x\n sphere { radius 0.5; position 0.8 0 0 } }"},
    {"repeat_polar", "box { size 0.3 0.8 0.5; position 1.1 0 0; rotate 0 0 20; repeat_polar 6 }"},
    {"repeat_polar_x", "torus { radius 0.35; tube 0.12; position 0 1 0; rotate 0 0 30; repeat_polar 5 x }"},
    {"non_uniform_scale", "sphere { scale 1.6 0.8 0.5; rotate 0 30 20 }"},
    {"nested_modifiers", "group { twist 30\n box { size 0.8 1.6 0.8; round 0.1\n subtract sphere { radius 0.55; blend smooth 0.1 } } }"},
};

void PrintTo(const Feature& f, std::ostream* os) { *os << f.name; }

// `render_extra`: more properties for the one render block.
std::string with_camera(const char* objects, const std::string& render_extra = "") {
  return "camera { position 0 1.5 -4; target 0 0 0; fov 55 }\nrender { max_steps 200" + render_extra + " }\n" +
         "directional_light { direction -0.4 -1 0.5; shadows on }\n" + objects + "\n";
}

class FeatureRender : public ::testing::TestWithParam<Feature> {};

TEST_P(FeatureRender, GpuMatchesCpuReference) {
  const Feature& f = GetParam();
  CompileOutput out = compile(with_camera(f.scene));
  ASSERT_TRUE(out.ok && out.module) << out.diagnostics;
  rt::Frame frame = render(out, iface::kViewShaded, kSize, kSize);
  EXPECT_EQ(rt::count_non_finite(frame), 0u) << f.name;
  std::size_t hits = 0;
  for (std::size_t i = 0; i < std::size_t{kSize} * kSize; ++i) hits += frame.pixels[4 * i + 3] >= 0;
  EXPECT_GT(hits, std::size_t{kSize} * kSize / 20) << f.name << ": the shape should be in view";
  expect_matches_reference(f.name, frame, *out.module);
  EXPECT_TRUE(context().validation_messages().empty());
}

INSTANTIATE_TEST_SUITE_P(Features, FeatureRender, ::testing::ValuesIn(kFeatures),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(FeatureRender, ZeroBlendRendersExactlyLikeTheHardOperator) {
  rt::Frame hard = render(compile(with_camera("box { size 1.2 }\nsphere { radius 0.7; position 0.6 0.5 -0.5 }")),
                          iface::kViewShaded, kSize, kSize);
  rt::Frame zero = render(compile(with_camera(kFeatures[3].scene)), iface::kViewShaded, kSize, kSize);
  EXPECT_EQ(hard.pixels, zero.pixels);
}

// With full ambient light and no lights, a pixel's colour is its material's
// diffuse colour: across a smooth union it must follow the reference's blend.
TEST(FeatureRender, SmoothUnionBlendsMaterialsLikeTheReference) {
  CompileOutput out = compile(
      "camera { position 0 0 -5; target 0 0 0; fov 40 }\nambient 1\n"
      "material red { diffuse 1 0 0 }\nmaterial blue { diffuse 0 0 1 }\n"
      "sphere { radius 0.8; position -0.6 0 0; material red }\n"
      "sphere { radius 0.8; position 0.6 0 0; material blue; blend smooth 0.8 }\n");
  rt::Frame f = render(out, iface::kViewShaded, kSize, kSize);
  ir::CameraBasis cam = ir::camera_basis(out.module->camera);
  std::size_t checked = 0, mixed = 0;
  double worst = 0;
  for (std::uint32_t y = 0; y < kSize; ++y)
    for (std::uint32_t x = 0; x < kSize; ++x) {
      const float* px = &f.pixels[4 * (std::size_t{y} * kSize + x)];
      if (px[3] < 0) continue;
      ir::Vec3 d = ir::camera_ray(cam, x, y, kSize, kSize);
      ir::Vec3 p{cam.position.x + px[3] * d.x, cam.position.y + px[3] * d.y, cam.position.z + px[3] * d.z};
      reference::Sample s = reference::evaluate(*out.module, p);
      worst = std::max({worst, std::abs(px[0] - s.blended.diffuse.x), std::abs(px[2] - s.blended.diffuse.z)});
      mixed += px[0] > 0.2f && px[2] > 0.2f;
      ++checked;
    }
  EXPECT_GT(checked, 500u);
  EXPECT_GT(mixed, 20u) << "the seam should show blended colours";
  EXPECT_LT(worst, 0.02) << "GPU colour vs the reference's blended material";
}

// Polar repetition against the copies written out by hand at k·360°/N (cos
// and sin here, no formula shared with the compiler): the GPU's polar scene
// must match the CPU reference of the written-out scene (render_support.h's
// tolerances), and the GPU's two pictures must agree on all but 0.5 % of
// pixels (a channel off by more than 2/255).
TEST(FeatureRender, PolarRepetitionRendersLikeTheCopiesWrittenOut) {
  const std::string view = "camera { position 0 5 -6; target 0 0 0; fov 50 }\nrender { max_steps 200 }\n"
                           "directional_light { direction -0.4 -1 0.5; shadows on }\nplane { position 0 -0.8 0 }\n";
  for (int count : {4, 6}) {
    std::string written;
    for (int k = 0; k < count; ++k) {
      double a = 2 * M_PI * k / count;
      written += fmt::format("sphere {{ radius 0.5; position {:.17g} 0 {:.17g} }}\n", 2 * std::cos(a), 2 * std::sin(a));
    }
    CompileOutput polar = compile(view + fmt::format("sphere {{ position 2 0 0; radius 0.5; repeat_polar {} y }}\n", count));
    CompileOutput copies = compile(view + written);
    ASSERT_TRUE(polar.ok && copies.ok) << polar.diagnostics << copies.diagnostics;
    rt::Frame a = render(polar, iface::kViewShaded, kSize, kSize);
    rt::Frame b = render(copies, iface::kViewShaded, kSize, kSize);
    expect_matches_reference(fmt::format("repeat_polar {} vs the reference of {} spheres", count, count), a, *copies.module);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
      bool differs = (a.pixels[i + 3] < 0) != (b.pixels[i + 3] < 0);
      for (int c = 0; c < 3; ++c) differs |= std::abs(a.pixels[i + c] - b.pixels[i + c]) > 2.0f / 255;
      differing += differs;
    }
    std::printf("repeat_polar %d: %zu of %zu pixels differ from the written-out spheres by > 2/255\n", count, differing,
                a.pixels.size() / 4);
    EXPECT_LE(differing, a.pixels.size() / 4 / 200);
  }
}

// Without the compiler's step reduction a strong twist overshoots and tears;
// with it, the render matches the reference. Forcing step_scale 1 must be worse.
TEST(FeatureRender, StepReductionIsWhatMakesDistortionsRenderRight) {
  const char* twisted = "box { size 0.6 2.2 0.6; twist 150 }";
  CompileOutput bounded = compile(with_camera(twisted));
  ASSERT_LT(bounded.module->settings.step_scale, 0.5);
  CompileOutput forced = compile(with_camera(twisted, "; step_scale 1"));
  reference::TraceImage cpu = converged_reference(*bounded.module, kSize, kSize);
  Comparison good = compare(render(bounded, iface::kViewShaded, kSize, kSize), cpu);
  Comparison bad = compare(render(forced, iface::kViewShaded, kSize, kSize), cpu);
  std::cout << "bounded: " << good.summary() << "\nstep_scale 1: " << bad.summary() << "\n";
  EXPECT_LT(good.mask_differs + good.depth_out_of_tolerance, bad.mask_differs + bad.depth_out_of_tolerance);
}

}  // namespace
}  // namespace sdfc

namespace sdfc {
namespace {

// The instrumented build counts primitive evaluations: in the distance view
// (no shading) at -O0 that is primitives × march steps, and the CPU reference
// counts the same steps. At -O the union early-outs skip some of them.
TEST(InstrumentedRender, CountsPrimitiveEvaluationsPerPixel) {
  const char* scene =
      "camera { position 0 1 -6; target 0 0 0 }\nsphere { position -1.5 0 0 }\nunion box { position 0 0 0 }\n"
      "union torus { position 1.5 0 0; rotate -90 0 0 }\nunion sphere { radius 0.5; position 0 1.5 0 }\n";
  CompileOptions options;
  options.instrument_evaluations = true;
  options.optimize = false;
  CompileOutput o0 = compile_source("t.sdf", scene, options);
  options.optimize = true;
  CompileOutput o1 = compile_source("t.sdf", scene, options);
  ASSERT_TRUE(o0.ok && o1.ok) << o0.diagnostics;
  rt::Frame f0 = test::render(o0, iface::kViewDistance, 48, 48);
  rt::Frame f1 = test::render(o1, iface::kViewDistance, 48, 48);
  reference::TraceImage cpu = reference::trace(*o0.module, 48, 48);
  std::size_t equal = 0, fewer = 0, more = 0;
  for (std::size_t i = 0; i < 48 * 48; ++i) {
    equal += f0.pixels[4 * i] == 4.0f * cpu.steps[i];
    fewer += f1.pixels[4 * i] < f0.pixels[4 * i];
    more += f1.pixels[4 * i] > f0.pixels[4 * i];
  }
  EXPECT_GE(equal, 48u * 48u * 99 / 100) << equal << " of " << 48 * 48 << " pixels count 4 x the reference's steps";
  EXPECT_GT(fewer, 48u * 48u / 2) << "early-outs should skip evaluations on most pixels";
  EXPECT_LE(more, 48u * 48u / 200) << "early-outs may only cost more where the march itself differs";
  // Channel 1 counts bounding-sphere tests: none without early-outs, some with.
  std::size_t tested = 0;
  for (std::size_t i = 0; i < 48 * 48; ++i) {
    EXPECT_EQ(f0.pixels[4 * i + 1], 0.0f);
    tested += f1.pixels[4 * i + 1] > 0;
  }
  EXPECT_GT(tested, 48u * 48u * 9 / 10);
}

}  // namespace
}  // namespace sdfc

#include "compute_pipeline.h"

namespace sdfc {
namespace {

// A live parameter changes the picture without recompiling: the same
// pipeline rendered with two values matches the reference bound to each.
TEST(ParameterRender, PushedValuesDriveTheShapeWithoutRecompiling) {
  CompileOutput out = compile(
      "camera { position 0 1 -5; target 0 0 0 }\nparam size { default 0.6; min 0.2; max 1.5 }\n"
      "param lift { default 0; min -1; max 1 }\nparam soft { default 0; min 0; max 0.2 }\n"
      "sphere { radius size; position 0 lift 0 }\nbox { size 0.6; position 1.2 0 0; round soft }\n");
  ASSERT_TRUE(out.ok && out.module) << out.diagnostics;
  ASSERT_EQ(out.module->parameters.size(), 3u);
  rt::ComputePipeline pipeline(context(), out.spirv);
  rt::Renderer renderer(context(), pipeline);
  std::size_t hits[2] = {0, 0};
  const std::vector<std::vector<double>> settings = {{0.3, -0.5, 0.0}, {1.2, 0.5, 0.15}};
  for (std::size_t s = 0; s < settings.size(); ++s) {
    std::vector<float> values(settings[s].begin(), settings[s].end());
    renderer.set_parameters(values);
    rt::Frame f = renderer.render(kSize, kSize, iface::kViewShaded);
    for (std::size_t i = 0; i < std::size_t{kSize} * kSize; ++i) hits[s] += f.pixels[4 * i + 3] >= 0;
    expect_matches_reference("param setting " + std::to_string(s), f, ir::bind_parameters(*out.module, settings[s]));
  }
  EXPECT_GT(hits[1], hits[0] + 200) << "a larger radius covers more pixels";
  EXPECT_TRUE(context().validation_messages().empty());
}

TEST(ParameterRender, ParametersAreRejectedWhereTheyWouldBeBakedIn) {
  CompileOptions options;
  options.stop_after_glsl = true;
  CompileOutput out = compile_source("t.sdf", "param k { default 1; min 0; max 2 }\nbox { rotate 0 k 0 }\n", options);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.diagnostics.find("parameter 'k' cannot drive 'rotate': this value is baked into the shader"), std::string::npos)
      << out.diagnostics;
}

// The steps view writes the primary ray's march steps: the CPU reference,
// which marches the same way, counts the same on nearly every pixel; rays
// that graze the sphere take more steps than those that meet it head on.
TEST(StepsView, CountsTheMarchStepsTheReferenceCounts) {
  const char* scene = "camera { position 0 0 -5; target 0 0 0; fov 40 }\nsphere { radius 1 }\n";
  CompileOutput compiled = test::compile(scene);
  ASSERT_TRUE(compiled.ok) << compiled.diagnostics;
  const rt::Frame gpu = test::render(compiled, iface::kViewSteps, 48, 48);
  const reference::TraceImage cpu = reference::trace(*compiled.module, 48, 48);
  std::size_t equal = 0;
  for (std::size_t i = 0; i < 48 * 48; ++i) equal += gpu.pixels[4 * i] == float(cpu.steps[i]);
  EXPECT_GE(equal, 48u * 48u * 98 / 100) << equal << " of " << 48 * 48 << " pixels take the reference's steps";
  const float centre = gpu.pixels[4 * (24 * 48 + 24)];
  float rim = 0;  // the most steps along the middle row, where rays graze the silhouette
  for (std::uint32_t x = 0; x < 48; ++x) rim = std::max(rim, gpu.pixels[4 * (24 * 48 + x)]);
  EXPECT_GE(centre, 1.0f);
  EXPECT_GT(rim, 2 * centre);
  const rt::HeatScale scale = rt::heat_scale(gpu);
  EXPECT_NEAR(scale.max, double(*std::max_element(cpu.steps.begin(), cpu.steps.end())), 2.0);
}

}  // namespace
}  // namespace sdfc

namespace sdfc {
namespace {

// Live expressions (a size, a rotated group's live position, a rotated
// object's own live position, sin and mix of params) drive the shader over
// their whole range: at each end and the default the GPU matches the
// reference with the values bound on the CPU.
TEST(ParameterRender, LiveExpressionsMatchTheReferenceOverTheirRange) {
  CompileOutput out = compile(
      "camera { position 0 1.5 -5; target 0 0 0 }\nparam h { default 1; min 0.5; max 1.6 }\nparam a { default 0; min -1.5; max 1.5 }\n"
      "let base = 0.25\n"
      "sphere { radius base + 0.2 * h; position sin(a) h / 2 0 }\n"
      "group { rotate 0 30 0; scale 0.8; blend smooth 0.05 + 0.1 * h\n box { size 2 * base mix(0.2, 1.2, h / 1.6) 0.5; position 1.2 + a / 3 0 0 } }\n"
      "box { size 0.5 0.25 0.25; position -1.5 h - 1 a / 2; rotate 20 0 70 }\n");
  ASSERT_TRUE(out.ok && out.module) << out.diagnostics;
  ASSERT_EQ(out.module->parameters.size(), 2u);
  rt::ComputePipeline pipeline(context(), out.spirv);
  rt::Renderer renderer(context(), pipeline);
  const std::vector<std::vector<double>> settings = {{0.5, -1.5}, {1, 0}, {1.6, 1.5}};
  for (const std::vector<double>& s : settings) {
    renderer.set_parameters(std::vector<float>(s.begin(), s.end()));
    rt::Frame f = renderer.render(kSize, kSize, iface::kViewShaded);
    EXPECT_EQ(rt::count_non_finite(f), 0u);
    expect_matches_reference(fmt::format("h={} a={}", s[0], s[1]), f, ir::bind_parameters(*out.module, s));
  }
  EXPECT_TRUE(context().validation_messages().empty());
}

}  // namespace
}  // namespace sdfc
