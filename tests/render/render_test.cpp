// Every example rendered on the GPU (lavapipe in CI, with the Khronos
// validation layer) and traced by the double-precision CPU reference.
//
// Tolerances, stated once:
//   hit masks agree on >= 99.5% of pixels (silhouette pixels may differ: the
//     GPU marches in 32-bit floats);
//   where both hit, |t_gpu - t_cpu| <= depth_tolerance(t) for >= 99.5% of
//     those pixels; a pixel off by more than kDepthOutlier must sit on a
//     silhouette (a neighbour's reference depth jumps by more than that):
//     there one precision grazes an edge that the other passes.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <gtest/gtest.h>

#include "compute_pipeline.h"
#include "driver/compile.h"
#include "image_output.h"
#include "interface.h"
#include "ir/camera_rays.h"
#include "renderer.h"
#include "tracer.h"
#include "vulkan_context.h"

namespace sdfc {
namespace {

constexpr std::uint32_t kSize = 128;
constexpr double kMaskAgreement = 0.995;
double depth_tolerance(double t) { return 1e-3 + 1e-3 * t; }
constexpr double kDepthOutlier = 0.25;

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> examples() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SDFC_SOURCE_DIR) + "/examples"))
    if (e.path().extension() == ".sdf") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// One Vulkan context with validation for the whole suite.
rt::VulkanContext& context() {
  static auto ctx = std::make_unique<rt::VulkanContext>(rt::ContextOptions{rt::DevicePreference::Auto, true});
  return *ctx;
}

CompileOutput compile(const std::string& source, bool optimize = true) {
  CompileOptions options;
  options.optimize = optimize;
  CompileOutput out = compile_source("scene.sdf", source, options);
  EXPECT_TRUE(out.ok) << out.diagnostics;
  return out;
}

rt::Frame render(const CompileOutput& compiled, std::uint32_t view, std::uint32_t w = kSize, std::uint32_t h = kSize) {
  rt::ComputePipeline pipeline(context(), compiled.spirv);
  rt::Renderer renderer(context(), pipeline);
  return renderer.render(w, h, view);
}

struct Comparison {
  std::size_t pixels = 0, mask_differs = 0, both_hit = 0, depth_out_of_tolerance = 0, outliers_off_silhouette = 0;
  double max_depth_error = 0;
  std::string summary() const {
    return "mask differs on " + std::to_string(mask_differs) + "/" + std::to_string(pixels) + " pixels; depth out of tolerance on " +
           std::to_string(depth_out_of_tolerance) + "/" + std::to_string(both_hit) + " hit pixels; max |dt| = " +
           std::to_string(max_depth_error) + "; outliers off silhouettes: " + std::to_string(outliers_off_silhouette);
  }
};

bool on_silhouette(const reference::TraceImage& cpu, std::size_t i) {
  auto x = static_cast<int>(i % cpu.width), y = static_cast<int>(i / cpu.width);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      int nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= static_cast<int>(cpu.width) || ny >= static_cast<int>(cpu.height)) continue;
      double t = cpu.depth[cpu.index(nx, ny)];
      if (t < 0 || std::abs(t - cpu.depth[i]) > kDepthOutlier) return true;
    }
  return false;
}

Comparison compare(const rt::Frame& gpu, const reference::TraceImage& cpu) {
  Comparison c;
  c.pixels = std::size_t{gpu.width} * gpu.height;
  for (std::size_t i = 0; i < c.pixels; ++i) {
    double t_gpu = gpu.pixels[4 * i + 3], t_cpu = cpu.depth[i];
    bool hit_gpu = t_gpu >= 0, hit_cpu = t_cpu >= 0;
    if (hit_gpu != hit_cpu) {
      ++c.mask_differs;
      continue;
    }
    if (!hit_gpu) continue;
    ++c.both_hit;
    double err = std::abs(t_gpu - t_cpu);
    c.max_depth_error = std::max(c.max_depth_error, err);
    if (err > depth_tolerance(t_cpu)) ++c.depth_out_of_tolerance;
    if (err > kDepthOutlier && !on_silhouette(cpu, i)) ++c.outliers_off_silhouette;
  }
  return c;
}

void expect_matches_reference(const std::string& label, const rt::Frame& gpu, const ir::Module& module) {
  reference::TraceImage cpu = reference::trace(module, gpu.width, gpu.height);
  Comparison c = compare(gpu, cpu);
  std::cout << "[ " << label << " ] " << c.summary() << "\n";
  EXPECT_GE(1.0 - double(c.mask_differs) / c.pixels, kMaskAgreement) << label << ": " << c.summary();
  if (c.both_hit > 0) {
    EXPECT_GE(1.0 - double(c.depth_out_of_tolerance) / c.both_hit, kMaskAgreement) << label << ": " << c.summary();
    EXPECT_EQ(c.outliers_off_silhouette, 0u) << label << ": " << c.summary();
  }
}

class ExampleRender : public ::testing::TestWithParam<std::string> {};

TEST_P(ExampleRender, GpuMatchesCpuReferenceWithoutValidationMessages) {
  std::string name = GetParam();
  CompileOutput out = compile(read(std::string(SDFC_SOURCE_DIR) + "/examples/" + name + ".sdf"));
  ASSERT_TRUE(out.ok && out.module);
  rt::Frame shaded = render(out, iface::kViewShaded);
  EXPECT_EQ(rt::count_non_finite(shaded), 0u) << name << ": NaN or Inf pixels";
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
      ir::Vec3 p{cam.position.x + t * d.x, cam.position.y + t * d.y, cam.position.z + t * d.z};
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
