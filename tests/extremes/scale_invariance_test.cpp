// A scene modelled in other units — every length and the camera scaled by F —
// renders the picture it renders at F = 1 when its file leaves the length
// knobs unset (the fit-to-view pass: epsilon, max_distance and ao_distance
// follow the viewing distance), from F = 1e-4 (metres as tenths of a
// millimetre) to 1e4. Tolerance: every colour channel within 0.05 of the
// F = 1 frame within one pixel, on all but 1 % of the pixels.
#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "image_agreement.h"
#include "interface.h"
#include "passes/fit_to_view.h"
#include "render_support.h"

namespace sdfc {
namespace {

constexpr std::uint32_t kWidth = 96, kHeight = 72;
constexpr double kMostOff = 0.01;

// A floor to the horizon, blended objects, a point light with soft shadows
// and ambient occlusion: every length-dependent part of the shader.
std::string scene_at(double f) {
  auto v = [f](double x, double y, double z) { return fmt::format("{:.9g} {:.9g} {:.9g}", x * f, y * f, z * f); };
  return fmt::format(
      "camera {{ position {}; target {}; fov 50 }}\n"
      "render {{ shadows soft; softness 12; ambient_occlusion 4 }}\n"
      "point_light {{ position {}; intensity 1.2 }}\n"
      "group {{ scale {:.9g}\n"
      "  plane {{ }}\n"
      "  box {{ size 1 0.6 1; position -1.2 0.3 0.5; rotate 0 25 0 }}\n"
      "  sphere {{ radius 0.7; position 0.6 0.7 0 }}\n"
      "  torus {{ radius 0.5; tube 0.15; position 0.4 0.15 -1.2; blend smooth 0.2 }}\n"
      "  capsule {{ height 1.4; radius 0.15; position 1.8 0.7 0.8 }}\n"
      "}}\n",
      v(3, 2.5, -6), v(0, 0.5, 0), v(2, 5, -3), f);
}

TEST(ScaleInvariance, AWholeSceneScaledByPowersOfTenUpTo1e4RendersTheSamePicture) {
  const CompileOutput unit = test::compile(scene_at(1));
  ASSERT_TRUE(unit.ok) << unit.diagnostics;
  EXPECT_EQ(unit.diagnostics.find("warning"), std::string::npos) << unit.diagnostics;
  const rt::Frame reference = test::render(unit, iface::kViewShaded, kWidth, kHeight);
  const double unit_epsilon = unit.module->settings.epsilon;
  for (int exponent = -4; exponent <= 4; ++exponent) {
    if (exponent == 0) continue;
    const double f = std::pow(10.0, exponent);
    SCOPED_TRACE(fmt::format("scaled by {:g}", f));
    const CompileOutput scaled = test::compile(scene_at(f));
    ASSERT_TRUE(scaled.ok) << scaled.diagnostics;
    EXPECT_EQ(scaled.diagnostics.find("warning"), std::string::npos) << scaled.diagnostics;
    EXPECT_NEAR(scaled.module->settings.epsilon / unit_epsilon, f, 1e-6 * f) << "the hit tolerance follows the view";
    const rt::Frame frame = test::render(scaled, iface::kViewShaded, kWidth, kHeight);
    const extremes::Agreement a = extremes::agree_in_colour(frame, reference);
    std::printf("[ scale %-6g ] %zu of %zu pixels more than one pixel and 0.05 off the unit scene's\n", f, a.off, a.pixels);
    EXPECT_LE(a.fraction(), kMostOff) << a.off << " of " << a.pixels << " pixels differ";
  }
}

// A length the file sets is the file's: not fitted to the view.
TEST(ScaleInvariance, ALengthTheFileSetsIsKept) {
  const CompileOutput set = test::compile("camera { position 0 0 -500 }\nrender { epsilon 0.002; max_distance 40 }\nsphere { }\n");
  ASSERT_TRUE(set.module.has_value()) << set.diagnostics;
  EXPECT_EQ(set.module->settings.epsilon, 0.002);
  EXPECT_EQ(set.module->settings.max_distance, 40);
  const CompileOutput fitted = test::compile("camera { position 0 0 -500 }\nsphere { }\n");
  ASSERT_TRUE(fitted.ok) << fitted.diagnostics;
  EXPECT_NEAR(fitted.module->settings.epsilon, 1e-3 * 500 / passes::unit_view_distance(), 1e-12);
  EXPECT_GT(fitted.module->settings.max_distance, 500);
}

}  // namespace
}  // namespace sdfc
