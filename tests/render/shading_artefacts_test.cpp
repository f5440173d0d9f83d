// The two shading artefacts a user reported, each held to a reference that
// does not share the estimator's weakness: soft shadows against the
// penumbra's definition found by brute force (reference/shading.cpp), and
// ambient occlusion by the absence of specks (pixels brighter than all
// around them). Tolerance: a pixel differs visibly when a channel is more than 8
// 8-bit steps off (accuracy/error_metrics.h); at most the stated share may.
#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "interface.h"
#include "render_comparison.h"
#include "render_support.h"
#include "shading.h"

namespace sdfc {
namespace {

constexpr std::uint32_t kWidth = 160, kHeight = 120;

accuracy::ErrorReport against_reference(const std::string& scene) {
  const CompileOutput out = test::compile(scene);
  EXPECT_TRUE(out.ok) << out.diagnostics;
  if (!out.ok) return {};
  const rt::Frame shaded = test::render(out, iface::kViewShaded, kWidth, kHeight);
  const rt::Frame normals = test::render(out, iface::kViewNormal, kWidth, kHeight);
  const reference::ShadedImage ref = reference::shade(*out.module, kWidth, kHeight, 0, reference::TraceOptions::converged());
  return accuracy::compare(accuracy::from_frames(shaded, &normals), accuracy::from_reference(ref),
                           reference::pixel_angle(*out.module, kHeight));
}

// Sampling min(k d / t) at the march's points drew concentric rings on the
// floor around the lamp (where the last point fell short of the light).
TEST(ShadingArtefacts, ALampPostOnAFloorCastsNoRings) {
  const accuracy::ErrorReport e = against_reference(
      "camera { position 0 4 -7; target 0 0.5 0; fov 55 }\n"
      "render { shadows soft; softness 12 }\n"
      "point_light { position 0.6 3.2 0.4; intensity 1.3; shadows on }\n"
      "plane { }\ncylinder { radius 0.08; height 3; position 0 1.5 0 }\n"
      "sphere { radius 0.5; position -1.6 0.5 0.6 }\nbox { size 0.8; position 1.5 0.4 -0.5; rotate 0 30 0 }\n");
  std::printf("[ lamp post ] %zu of %zu pixels visibly off the brute-force penumbra\n", e.visible_pixels, e.pixels);
  EXPECT_LE(e.visible_percent, 1.0);
}

// Along a differenced normal, which at a concave crease is the faces'
// bisector, the field reads less occluded than beside it: white specks
// along a kerb's contact line. A speck is a pixel brighter by 0.1 than every
// pixel around it, which a smooth occlusion image never has; the estimate's
// error against the brute-force occlusion integral is measured (printed),
// as the sweep measures it.
TEST(ShadingArtefacts, AKerbOnARoadHasNoSpecksAlongItsContactLine) {
  const std::string scene =
      "camera { position 0.25 0.22 0.1; target 0 0.05 0.45; fov 30 }\n"
      "render { ambient_occlusion 5 }\nambient 1\n"
      "plane { }\nbox { size 6 0.15 0.3; position 0 0.075 0.6 }\n";
  const CompileOutput out = test::compile(scene);
  ASSERT_TRUE(out.ok) << out.diagnostics;
  const rt::Frame shaded = test::render(out, iface::kViewShaded, kWidth, kHeight);
  auto value = [&](std::uint32_t x, std::uint32_t y) { return shaded.pixels[(std::size_t{y} * kWidth + x) * 4]; };
  std::size_t specks = 0, dark = 0;
  for (std::uint32_t y = 1; y + 1 < kHeight; ++y)
    for (std::uint32_t x = 1; x + 1 < kWidth; ++x) {
      float brightest_around = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (dx || dy) brightest_around = std::max(brightest_around, value(x + dx, y + dy));
      specks += value(x, y) > brightest_around + 0.1f;
      dark += value(x, y) < 0.5f;
    }
  const accuracy::ErrorReport e = against_reference(scene);
  std::printf("[ kerb ] %zu specks; %zu dark pixels on the contact line; %zu of %zu pixels visibly off the brute-force "
              "occlusion integral\n", specks, dark, e.visible_pixels, e.pixels);
  EXPECT_GT(dark, 100u) << "the contact line should be dark";
  EXPECT_EQ(specks, 0u);
}

}  // namespace
}  // namespace sdfc
