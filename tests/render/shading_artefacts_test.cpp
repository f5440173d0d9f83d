// The two shading artefacts a user reported, each held to a reference that
// does not share the estimator's weakness: soft shadows against the
// penumbra's definition found by brute force (reference/shading.cpp), and
// ambient occlusion against the estimate taken along the exact surface
// normal. Tolerance: a pixel differs visibly when a channel is more than 8
// 8-bit steps off (accuracy/error_metrics.h); at most the stated share may.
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
// along a kerb's contact line.
TEST(ShadingArtefacts, AKerbOnARoadHasNoSpecksAlongItsContactLine) {
  const accuracy::ErrorReport e = against_reference(
      "camera { position 0.25 0.22 0.1; target 0 0.05 0.45; fov 30 }\n"
      "render { ambient_occlusion 5 }\nambient 1\n"
      "plane { }\nbox { size 6 0.15 0.3; position 0 0.075 0.6 }\n");
  std::printf("[ kerb ] %zu of %zu pixels visibly off the occlusion along the exact normal\n", e.visible_pixels, e.pixels);
  // The specks are single pixels along the line: a handful in the whole image.
  EXPECT_LE(e.visible_pixels, 2u);
}

}  // namespace
}  // namespace sdfc
