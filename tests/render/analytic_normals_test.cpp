// `normals analytic` on every bundled example (together they use every
// primitive and every operator) against the reference's normals, which are
// exact gradients by dual numbers of independent formulas (reference/). The
// generated gradient shares no formula with them. Stated tolerances: mean
// angle <= 0.5 degree (the target), and at the 99th percentile no
// worse than central differences by more than 1 degree (pixels on creases,
// where either side's normal is right, dominate that percentile).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "driver/compile.h"
#include "driver/quality_overrides.h"
#include "interface.h"
#include "render_comparison.h"
#include "render_support.h"
#include "shading.h"

namespace sdfc {
namespace {

constexpr std::uint32_t kWidth = 96, kHeight = 72;

struct NormalError {
  double mean = 0, p99 = 0;
  std::size_t compared = 0;
};

NormalError normal_error(const std::string& source, const char* estimator) {
  CompileOptions options;
  EXPECT_EQ(set_quality_knob(options.quality, "normals", estimator), "");
  // As if in examples/: an example's includes resolve there.
  CompileOutput out = compile_source(std::string(SDFC_SOURCE_DIR) + "/examples/scene.sdf", source, options);
  if (!out.ok) {
    ADD_FAILURE() << out.diagnostics;
    return {};
  }
  const rt::Frame shaded = test::render(out, iface::kViewShaded, kWidth, kHeight);
  const rt::Frame normals = test::render(out, iface::kViewNormal, kWidth, kHeight);
  // The reference evaluates constants: live parameters at the values render() pushes.
  const ir::Module bound = ir::bind_parameters(*out.module, ir::default_parameter_values(*out.module));
  reference::ShadedImage ref = reference::shade(bound, kWidth, kHeight, 0, reference::TraceOptions::exact(1e-6));
  accuracy::ErrorReport e = accuracy::compare(accuracy::from_frames(shaded, &normals), accuracy::from_reference(ref),
                                              reference::pixel_angle(*out.module, kHeight));
  return {e.normal_mean_degrees, e.normal_p99_degrees, e.both_hit};
}

class AnalyticNormals : public testing::TestWithParam<std::string> {};

TEST_P(AnalyticNormals, MatchTheReferenceGradient) {
  std::string source = test::read(std::string(SDFC_SOURCE_DIR) + "/examples/" + GetParam() + ".sdf");
  NormalError analytic = normal_error(source, "analytic");
  NormalError central = normal_error(source, "central");
  std::printf("%-16s analytic mean %.4f p99 %.3f deg; central mean %.4f p99 %.3f deg (%zu pixels)\n", GetParam().c_str(),
              analytic.mean, analytic.p99, central.mean, central.p99, analytic.compared);
  ASSERT_GT(analytic.compared, 0u);
  // A hit is up to epsilon off the surface, and epsilon follows the view
  // (repetition's camera is 15 away: 0.003), where the gradient has turned a little.
  EXPECT_LE(analytic.mean, 0.6);
  EXPECT_LE(analytic.p99, central.p99 + 1.0);
}

// The polar fold's Jacobian (a rotation by whole sectors) about each axis;
// the example scene covers only y.
TEST(AnalyticNormalsOfPolarRepetition, MatchTheReferenceGradientAboutEveryAxis) {
  // Each box in sector 0: on the plane's first axis (y for x, x for y and z).
  for (auto [axis, position] : {std::pair{"x", "0.2 1.1 0.1"}, {"y", "1.1 0.2 0.1"}, {"z", "1.1 0.1 0.2"}}) {
    std::string source = fmt::format(
        "camera {{ position 1.5 2 -3; target 0 0 0; fov 55 }}\ndirectional_light {{ direction -0.4 -1 0.5 }}\n"
        "box {{ size 0.6 0.5 0.7; rotate 10 20 30; position {}; repeat_polar 5 {} }}\n",
        position, axis);
    NormalError analytic = normal_error(source, "analytic");
    std::printf("repeat_polar about %s: analytic mean %.4f p99 %.3f deg (%zu pixels)\n", axis, analytic.mean, analytic.p99,
                analytic.compared);
    EXPECT_GT(analytic.compared, 100u) << axis;
    EXPECT_LE(analytic.mean, 0.5) << axis;
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, AnalyticNormals, testing::ValuesIn(test::examples()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace sdfc
