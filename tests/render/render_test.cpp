// Every example rendered on the GPU (lavapipe in CI, with the Khronos
// validation layer) and traced by the double-precision CPU reference; the
// tolerances are stated in render_support.h.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "image_output.h"
#include "interface.h"
#include "ir/camera_rays.h"
#include "render_support.h"

namespace sdfc {
namespace {

using namespace test;
constexpr std::uint32_t kSize = 128;

rt::Frame render(const CompileOutput& compiled, std::uint32_t view, std::uint32_t w = kSize, std::uint32_t h = kSize) {
  return test::render(compiled, view, w, h);
}

class ExampleRender : public ::testing::TestWithParam<std::string> {};

TEST_P(ExampleRender, GpuMatchesCpuReferenceWithoutValidationMessages) {
  std::string name = GetParam();
  CompileOutput out = compile(read(std::string(SDFC_SOURCE_DIR) + "/examples/" + name + ".sdf"));
  ASSERT_TRUE(out.ok && out.module);
  rt::Frame shaded = render(out, iface::kViewShaded);
  EXPECT_EQ(rt::count_non_finite(shaded), 0u) << name << ": NaN or Inf pixels";
  EXPECT_EQ(shaded.exhausted_primary, 0u) << name << ": primary rays ran out of steps at the default settings";
  expect_matches_reference(name, shaded, *out.module);

  // The distance-field view marches identically and writes no colour.
  rt::Frame distance = render(out, iface::kViewDistance);
  std::size_t same_t = 0, coloured = 0;
  for (std::size_t i = 0; i < std::size_t{kSize} * kSize; ++i) {
    same_t += distance.pixels[4 * i + 3] == shaded.pixels[4 * i + 3];
    coloured += distance.pixels[4 * i] != 0 || distance.pixels[4 * i + 1] != 0 || distance.pixels[4 * i + 2] != 0;
  }
  EXPECT_EQ(same_t, std::size_t{kSize} * kSize);
  EXPECT_EQ(coloured, 0u);

  // -O0 and -O render the same hits.
  CompileOutput unoptimized = compile(read(std::string(SDFC_SOURCE_DIR) + "/examples/" + name + ".sdf"), false);
  rt::Frame o0 = render(unoptimized, iface::kViewShaded);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < std::size_t{kSize} * kSize; ++i) differ += (o0.pixels[4 * i + 3] >= 0) != (shaded.pixels[4 * i + 3] >= 0);
  EXPECT_LE(differ, std::size_t{kSize} * kSize / 200) << name << ": -O0 and -O hit masks differ on " << differ << " pixels";

  EXPECT_TRUE(context().validation_messages().empty())
      << "validation layer: " << (context().validation_messages().empty() ? "" : context().validation_messages().front());
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleRender, ::testing::ValuesIn(examples()),
                         [](const auto& info) { return info.param; });

// 150 objects: at -O the union becomes a scene table (codegen test
// LargeUnionsBecomeASceneTableWithOneTemplatePerShape). It must render like
// the reference, and like -O0's straight-line code in colour too.
std::string grid_of_objects(int count) {
  std::string scene =
      "camera { position 9 16 -10; target 9 0 14; fov 60 }\nrender { max_steps 200 }\n"
      "directional_light { direction -0.3 -1 0.4; shadows on }\n"
      "material red { diffuse 0.9 0.2 0.2 }\nmaterial blue { diffuse 0.2 0.3 0.9 }\nplane { }\n";
  for (int i = 0; i < count; ++i)
    scene += std::string(i % 2 ? "box { size 1.2" : "sphere { radius 0.7") + "; position " + std::to_string(2 * (i % 10)) +
             " 0.7 " + std::to_string(2 * (i / 10)) + "; material " + (i % 3 ? "red" : "blue") + " }\n";
  return scene;
}

// 100 objects: at -O straight-line code in part functions of at most 16
// operands (codegen test MidSizedUnionsAreSplitIntoPartFunctions).
TEST(Render, PartFunctionsRenderLikeTheReference) {
  CompileOutput optimized = compile(grid_of_objects(100));
  ASSERT_TRUE(optimized.ok) << optimized.diagnostics;
  ASSERT_NE(optimized.glsl.find("void scene_material_part"), std::string::npos);
  ASSERT_TRUE(optimized.scene_buffer.empty());
  rt::Frame frame = render(optimized, iface::kViewShaded);
  EXPECT_EQ(rt::count_non_finite(frame), 0u);
  expect_matches_reference("part_functions", frame, *optimized.module);
  EXPECT_TRUE(context().validation_messages().empty());
}

// `optimized` renders like the reference, and like -O0's straight-line code
// in colour too: at most 1 in 200 pixels hit by both differ by more than
// `colour_tolerance`. A scene table computes -O0's field everywhere, so its
// march takes the same steps (1e-3). A grid's stand-ins outside its box and in
// empty cells are lower bounds: the march takes other steps there and stops
// elsewhere within the hit tolerance, which moves a grazing hit's normal by
// about a percent (2e-2).
void expect_like_reference_and_o0(const char* name, const CompileOutput& optimized, const std::string& scene,
                                  float colour_tolerance = 1e-3f) {
  CompileOutput unoptimized = compile(scene, false);
  ASSERT_TRUE(optimized.ok && unoptimized.ok) << optimized.diagnostics << unoptimized.diagnostics;
  rt::Frame o1 = render(optimized, iface::kViewShaded), o0 = render(unoptimized, iface::kViewShaded);
  EXPECT_EQ(rt::count_non_finite(o1), 0u);
  expect_matches_reference(name, o1, *optimized.module);
  std::size_t both_hit = 0, colour_differs = 0;
  for (std::size_t i = 0; i < std::size_t{kSize} * kSize; ++i) {
    if (o1.pixels[4 * i + 3] < 0 || o0.pixels[4 * i + 3] < 0) continue;
    ++both_hit;
    float worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(o1.pixels[4 * i + c] - o0.pixels[4 * i + c]));
    colour_differs += worst > colour_tolerance;
  }
  std::printf("%s: -O vs -O0 colour differs by > %g on %zu of %zu pixels hit by both\n", name, colour_tolerance, colour_differs,
              both_hit);
  EXPECT_GT(both_hit, std::size_t{kSize} * kSize / 2);
  EXPECT_LE(colour_differs, both_hit / 200);
  EXPECT_TRUE(context().validation_messages().empty());
}

CompileOutput compile_with(const std::string& scene, codegen::GridChoice grids,
                           codegen::TableWalk walk = codegen::TableWalk::Preorder) {
  CompileOptions options;
  options.scene_grids = grids;
  options.scene_tables = walk;
  return compile_source("scene.sdf", scene, options);
}

TEST(Render, SceneTableRendersLikeTheReferenceAndLikeO0) {
  std::string scene = grid_of_objects(150);
  CompileOutput optimized = compile_with(scene, codegen::GridChoice::Off);
  ASSERT_TRUE(optimized.ok) << optimized.diagnostics;
  ASSERT_FALSE(optimized.scene_buffer.empty()) << "the scene should have a table";
  ASSERT_NE(optimized.glsl.find("table_union_material("), std::string::npos);
  expect_like_reference_and_o0("scene_table", optimized, scene);

  // The nearest-first walk finds the same surfaces.
  CompileOutput walked = compile_with(scene, codegen::GridChoice::Off, codegen::TableWalk::NearestFirst);
  ASSERT_TRUE(walked.ok) << walked.diagnostics;
  ASSERT_NE(walked.glsl, optimized.glsl);
  rt::Frame o2 = render(walked, iface::kViewShaded);
  expect_matches_reference("scene_table_nearest_first", o2, *walked.module);
  EXPECT_TRUE(context().validation_messages().empty());
}

// A union as a grid (codegen/scene_grid.h; 80 objects: the reference's
// converged march over the whole scene is most of this test's time): the
// same pictures.
TEST(Render, SceneGridRendersLikeTheReferenceAndLikeO0) {
  std::string scene = grid_of_objects(80);
  CompileOutput optimized = compile_with(scene, codegen::GridChoice::Always);
  ASSERT_TRUE(optimized.ok) << optimized.diagnostics;
  ASSERT_NE(optimized.glsl.find("grid_union_material_0("), std::string::npos);
  ASSERT_EQ(optimized.glsl.find("table_union("), std::string::npos);
  expect_like_reference_and_o0("scene_grid", optimized, scene, 2e-2f);
}

// Scattered, rotated shapes of every size with smooth-blended clusters and
// ambient occlusion (whose samples must never reach a stand-in), seen from
// inside the grid's box.
TEST(Render, ScatteredSceneGridWithOcclusionRendersLikeO0) {
  std::string scene =
      "camera { position 1 3 -9; target 0 1 4; fov 60 }\n"
      "render { max_steps 300; max_distance 100; ambient_occlusion 4; ao_distance 0.6 }\n"
      "directional_light { direction -0.3 -1 0.4; shadows on }\n"
      "material red { diffuse 0.9 0.2 0.2 }\nmaterial blue { diffuse 0.2 0.3 0.9 }\nplane { }\n";
  for (int i = 0; i < 70; ++i) {
    const double x = -10 + 20 * std::fmod(i * 0.618034, 1.0), z = -4 + 24 * std::fmod(i * 0.414214, 1.0);
    const double size = 0.3 + 0.9 * std::fmod(i * 0.7548777, 1.0);
    scene += (i % 3 == 0 ? "sphere { radius " + std::to_string(0.6 * size)
              : i % 3 == 1 ? "box { size " + std::to_string(size) + " " + std::to_string(0.5 * size) + " " + std::to_string(size)
                           : "torus { radius " + std::to_string(0.6 * size) + "; tube " + std::to_string(0.2 * size)) +
             "; rotate " + std::to_string(i * 37 % 180) + " " + std::to_string(i * 53 % 180) + " 0; position " + std::to_string(x) +
             " " + std::to_string(0.8 + 2.5 * std::fmod(i * 0.3247, 1.0)) + " " + std::to_string(z) + "; material " +
             (i % 2 ? "red" : "blue") + " }\n";
  }
  for (int c = 0; c < 3; ++c)
    scene += "group { material blue; position " + std::to_string(-4 + 4 * c) + " 1.5 2; sphere { radius 0.7 } "
             "sphere { radius 0.5; position 0.8 0.3 0; blend smooth 0.3 } sphere { radius 0.4; position -0.6 0.5 0.2; blend smooth 0.3 } }\n";
  CompileOutput optimized = compile_with(scene, codegen::GridChoice::Always);
  ASSERT_TRUE(optimized.ok) << optimized.diagnostics;
  ASSERT_NE(optimized.glsl.find("grid_union_0("), std::string::npos);
  expect_like_reference_and_o0("scene_grid_scattered", optimized, scene, 2e-2f);
}

// A smooth blend in the middle of a long list: the objects before it are the
// blend's operand, a union of its own. That operand stays code beside the
// outer table and gets a table of its own, rather than becoming one table
// leaf of straight-line code (which took a minute to compile at 10 000).
TEST(Render, ABlendInALongListKeepsBothHalvesInTables) {
  std::string scene = grid_of_objects(300);
  std::size_t at = 0;
  for (int line = 0; line < 5 + 150; ++line) at = scene.find('\n', at) + 1;  // the 151st object's line
  scene.insert(scene.find(" }", at), "; blend smooth 0.3");
  CompileOutput optimized = compile_with(scene, codegen::GridChoice::Off);
  ASSERT_TRUE(optimized.ok) << optimized.diagnostics;
  std::size_t walks = 0;
  for (std::size_t i = optimized.glsl.find("  table_union_material("); i != std::string::npos;
       i = optimized.glsl.find("  table_union_material(", i + 1))
    ++walks;
  EXPECT_EQ(walks, 2u) << "one walk per table: the outer list and the blended half";
  EXPECT_LT(optimized.glsl.size(), 200000u);
  rt::Frame frame = render(optimized, iface::kViewShaded);
  EXPECT_EQ(rt::count_non_finite(frame), 0u);
  expect_matches_reference("blend_in_a_long_list", frame, *optimized.module);
  EXPECT_TRUE(context().validation_messages().empty());
}

TEST(Render, ParentChildOrderChangesTheShape) {
  CompileOutput a = compile(read(std::string(SDFC_SOURCE_DIR) + "/examples/parent_child_a.sdf"));
  CompileOutput b = compile(read(std::string(SDFC_SOURCE_DIR) + "/examples/parent_child_b.sdf"));
  rt::Frame fa = render(a, iface::kViewDistance), fb = render(b, iface::kViewDistance);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < std::size_t{kSize} * kSize; ++i)
    differ += std::abs(fa.pixels[4 * i + 3] - fb.pixels[4 * i + 3]) > 0.05f;
  // The torus is cut by the sphere in (a) and whole in (b): a visible region.
  EXPECT_GT(differ, std::size_t{kSize} * kSize / 100) << differ << " pixels differ";
}

TEST(Render, MaterialsColourTheClosestObject) {
  // Left half red sphere, right half blue sphere, no lights: colour = ambient * diffuse.
  CompileOutput out = compile(
      "camera { position 0 0 -6; target 0 0 0 }\nambient 1\n"
      "material red { diffuse 1 0 0 }\nmaterial blue { diffuse 0 0 1 }\n"
      "sphere { position -1.2 0 0; material red }\nsphere { position 1.2 0 0; material blue }\n");
  rt::Frame f = render(out, iface::kViewShaded, 64, 32);
  auto at = [&](std::uint32_t x, std::uint32_t y) { return &f.pixels[4 * (std::size_t{y} * 64 + x)]; };
  const float* left = at(25, 16);
  const float* right = at(38, 16);
  ASSERT_GE(left[3], 0.0f);
  ASSERT_GE(right[3], 0.0f);
  EXPECT_FLOAT_EQ(left[0], 1.0f);
  EXPECT_FLOAT_EQ(left[2], 0.0f);
  EXPECT_FLOAT_EQ(right[0], 0.0f);
  EXPECT_FLOAT_EQ(right[2], 1.0f);
}

TEST(Render, HardShadowsDarkenExactlyTheShadowedFloor) {
  // Light straight down onto a sphere hovering over a floor; the camera looks
  // from the side, so floor points under the sphere are visible.
  std::string scene =
      "camera { position 0 4 -7; target 0 0 0 }\nambient 0\n"
      "directional_light { direction 0 -1 0; shadows SHADOWS }\n"
      "plane { }\nsphere { position 0 2 0; radius 1 }\n";
  auto frame_with = [&](const char* shadows, CompileOutput* keep) {
    std::string s = scene;
    s.replace(s.find("SHADOWS"), 7, shadows);
    *keep = compile(s);
    return render(*keep, iface::kViewShaded, 96, 96);
  };
  CompileOutput lit_out, shadow_out;
  rt::Frame lit = frame_with("off", &lit_out), shadowed = frame_with("on", &shadow_out);
  ir::CameraBasis cam = ir::camera_basis(shadow_out.module->camera);
  std::size_t inside = 0, inside_dark = 0, outside = 0, outside_dark = 0;
  for (std::uint32_t y = 0; y < 96; ++y)
    for (std::uint32_t x = 0; x < 96; ++x) {
      std::size_t i = std::size_t{y} * 96 + x;
      float t = shadowed.pixels[4 * i + 3];
      if (t < 0) continue;
      ir::Vec3 d = ir::camera_ray(cam, x, y, 96, 96);
      const ir::Vec3& o = shadow_out.module->world_origin;  // the shader's coordinates are camera-relative
      ir::Vec3 p{o.x + cam.position.x + t * d.x, o.y + cam.position.y + t * d.y, o.z + cam.position.z + t * d.z};
      if (std::abs(p.y) > 0.01) continue;  // the sphere, not the floor
      double r = std::sqrt(p.x * p.x + p.z * p.z);
      bool dark = shadowed.pixels[4 * i + 1] < 0.01f;
      EXPECT_GT(lit.pixels[4 * i + 1], 0.5f) << "without shadows every floor point is lit";
      if (r < 0.95) ++inside, inside_dark += dark;
      if (r > 1.05) ++outside, outside_dark += dark;
    }
  ASSERT_GT(inside, 20u);
  ASSERT_GT(outside, 200u);
  EXPECT_EQ(inside_dark, inside) << "floor under the sphere must be in shadow";
  EXPECT_EQ(outside_dark, 0u) << "floor outside the shadow disc must be lit";
}

}  // namespace
}  // namespace sdfc

namespace sdfc {
namespace {

// A camera inside a solid sees the inside faces shaded by their facing, not
// one flat ambient colour: the floor under a light from above is bright, the
// ceiling dark, and both back ends agree.
TEST(Render, CameraInsideASolidSeesItsInsideFacesLit) {
  const std::string scene = "camera { position 0 0 0; target 0 0 1; fov 70 }\ndirectional_light { direction -0.4 -1 0.5 }\n"
                            "box { size 3 2 4 }\n";
  CompileOutput out = test::compile(scene);
  ASSERT_TRUE(out.ok) << out.diagnostics;
  EXPECT_NE(out.diagnostics.find("the camera is inside this box"), std::string::npos) << out.diagnostics;
  rt::Frame frame = test::render(out, iface::kViewShaded, 64, 64);
  EXPECT_EQ(rt::count_non_finite(frame), 0u);
  auto green = [&](std::uint32_t x, std::uint32_t y) { return frame.pixels[4 * (std::size_t{y} * 64 + x) + 1]; };
  for (std::uint32_t y : {0u, 32u, 63u}) EXPECT_GE(frame.pixels[4 * (std::size_t{y} * 64 + 32) + 3], 0.0f) << "row " << y << " hits";
  EXPECT_GT(green(32, 63), green(32, 32) + 0.1f) << "the floor is lit more than the far wall";
  EXPECT_GT(green(32, 32), green(32, 0) + 0.1f) << "the far wall more than the ceiling";
}

}  // namespace
}  // namespace sdfc
