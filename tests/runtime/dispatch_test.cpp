// End to end through the device: a hand-written shader using the real
// interface.h, compiled by the real back end, dispatched and read back.
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "backend/spirv_backend.h"
#include "compute_pipeline.h"
#include "embedded_files.h"
#include "image_output.h"
#include "interface.h"
#include "renderer.h"
#include "validated_test.h"

namespace sdfc::rt {
namespace {

// rgb = (x/w, y/h, 0.5 shaded | 1.0 distance), w = x + y: every pixel knows
// where it is, so a wrong index, a missing bounds check or a lost push
// constant shows up as a mismatch. The header's counters count the pixels
// with (x + y) % 3 == 0 and those with x == 0, so a counter that is not
// zeroed between frames, or not read back, shows up too.
std::vector<std::uint32_t> pattern_shader() {
  const std::string glsl = "#version 450\n" + std::string(embedded::file("interface.h")) + R"(
layout(local_size_x = kWorkgroupSizeX, local_size_y = kWorkgroupSizeY) in;

void main() {
  uvec2 p = gl_GlobalInvocationID.xy;
  if (p.x >= pc.width || p.y >= pc.height) return;  // the grid is rounded up to whole workgroups
  float b = pc.view_mode == kViewDistance ? 1.0 : 0.5;
  if ((p.x + p.y) % 3u == 0u) atomicAdd(out_image.stats[kStatPrimaryExhausted], 1u);
  if (p.x == 0u) atomicAdd(out_image.stats[kStatShadowExhausted], 1u);
  out_image.pixels[p.y * pc.width + p.x] =
      vec4(float(p.x) / float(pc.width), float(p.y) / float(pc.height), b, float(p.x + p.y));
}
)";
  backend::SpirvResult spirv = backend::glsl_to_spirv(glsl, {.optimize = true});
  EXPECT_TRUE(spirv.ok()) << spirv.error;
  return std::move(spirv.words);
}

void expect_pattern(const Frame& frame, std::uint32_t width, std::uint32_t height, float blue) {
  ASSERT_EQ(frame.width, width);
  ASSERT_EQ(frame.height, height);
  ASSERT_EQ(frame.pixels.size(), std::size_t{width} * height * 4);
  int mismatches = 0;
  for (std::uint32_t y = 0; y < height; ++y) {
    for (std::uint32_t x = 0; x < width; ++x) {
      const float* p = &frame.pixels[(std::size_t{y} * width + x) * 4];
      const bool ok = std::abs(p[0] - float(x) / float(width)) <= 1e-6f &&
                      std::abs(p[1] - float(y) / float(height)) <= 1e-6f && p[2] == blue &&
                      p[3] == float(x + y);
      if (!ok && ++mismatches <= 5)
        ADD_FAILURE() << "pixel (" << x << ", " << y << ") of " << width << "x" << height << " = (" << p[0]
                      << ", " << p[1] << ", " << p[2] << ", " << p[3] << ")";
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(count_non_finite(frame), 0u);
  std::uint32_t thirds = 0;
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x) thirds += (x + y) % 3 == 0;
  EXPECT_EQ(frame.exhausted_primary, thirds);
  EXPECT_EQ(frame.exhausted_shadow, height);
}

using DispatchTest = test::ValidatedTest;

TEST_F(DispatchTest, EveryPixelMatchesAtOddAndChangingSizes) {
  const ComputePipeline pipeline(context(), pattern_shader());
  EXPECT_GT(pipeline.creation_ms(), 0.0);
  Renderer renderer(context(), pipeline);
  // 37x23 is not a multiple of the 8x8 workgroup; the later sizes force the
  // output buffer to be recreated (smaller, then larger again).
  for (auto [w, h] : {std::pair{37u, 23u}, {8u, 8u}, {1u, 1u}, {64u, 41u}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    expect_pattern(renderer.render(w, h, iface::kViewShaded), w, h, 0.5f);
  }
  expect_pattern(renderer.render(37, 23, iface::kViewDistance), 37, 23, 1.0f);
}

TEST_F(DispatchTest, GpuTimeIsPositiveAndFinite) {
  const ComputePipeline pipeline(context(), pattern_shader());
  Renderer renderer(context(), pipeline);
  if (!renderer.timing_available()) GTEST_SKIP() << context().device_name() << " has no timestamps";
  const Frame frame = renderer.render(37, 23, iface::kViewShaded);
  ASSERT_EQ(frame.gpu_ms.size(), 1u);
  EXPECT_TRUE(std::isfinite(frame.gpu_ms[0]));
  EXPECT_GT(frame.gpu_ms[0], 0.0);
  EXPECT_EQ(frame.median_gpu_ms(), frame.gpu_ms[0]);
}

TEST_F(DispatchTest, SeveralFramesGiveOneTimingEach) {
  const ComputePipeline pipeline(context(), pattern_shader());
  Renderer renderer(context(), pipeline);
  if (!renderer.timing_available()) GTEST_SKIP() << context().device_name() << " has no timestamps";
  const Frame frame = renderer.render(37, 23, iface::kViewShaded, 5);
  ASSERT_EQ(frame.gpu_ms.size(), 5u);
  for (double ms : frame.gpu_ms) EXPECT_TRUE(std::isfinite(ms) && ms > 0.0) << ms;
  EXPECT_GT(frame.median_gpu_ms(), 0.0);
  expect_pattern(frame, 37, 23, 0.5f);
}

TEST_F(DispatchTest, RejectsBadArguments) {
  const ComputePipeline pipeline(context(), pattern_shader());
  Renderer renderer(context(), pipeline);
  EXPECT_THROW(renderer.render(0, 5, iface::kViewShaded), std::invalid_argument);
  EXPECT_THROW(renderer.render(5, 0, iface::kViewShaded), std::invalid_argument);
  EXPECT_THROW(renderer.render(5, 5, iface::kViewShaded, 0), std::invalid_argument);
  EXPECT_THROW(renderer.render(1u << 20, 1u << 20, iface::kViewShaded), std::invalid_argument);
  EXPECT_THROW(ComputePipeline(context(), std::span<const std::uint32_t>{}), std::invalid_argument);
}

// Both output paths on every device: lavapipe's Auto choice is Direct, so
// Staged forces the device-local buffer + copy that a discrete GPU uses.
class OutputMemoryTest : public test::ValidatedTest, public ::testing::WithParamInterface<OutputMemory> {};

TEST_P(OutputMemoryTest, PixelsReadBackAreRightAtChangingSizes) {
  const ComputePipeline pipeline(context(), pattern_shader());
  Renderer renderer(context(), pipeline, {}, GetParam());
  EXPECT_EQ(renderer.staged_output(), GetParam() == OutputMemory::Staged);
  for (auto [w, h] : {std::pair{37u, 23u}, {1u, 1u}, {64u, 41u}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    expect_pattern(renderer.render(w, h, iface::kViewShaded), w, h, 0.5f);
    expect_pattern(renderer.render(w, h, iface::kViewDistance, 3), w, h, 1.0f);
  }
}

TEST_P(OutputMemoryTest, FramesWithoutReadBackHaveTimingsButNoPixels) {
  const ComputePipeline pipeline(context(), pattern_shader());
  Renderer renderer(context(), pipeline, {}, GetParam());
  const Frame timed = renderer.render(37, 23, iface::kViewShaded, 4, false);
  EXPECT_EQ(timed.width, 37u);
  EXPECT_EQ(timed.height, 23u);
  EXPECT_TRUE(timed.pixels.empty());
  if (renderer.timing_available()) {
    EXPECT_EQ(timed.gpu_ms.size(), 4u);
  }
  // A later frame with read-back (same size, then a new one) still has every pixel right.
  expect_pattern(renderer.render(37, 23, iface::kViewDistance), 37, 23, 1.0f);
  EXPECT_TRUE(renderer.render(16, 16, iface::kViewShaded, 1, false).pixels.empty());
  expect_pattern(renderer.render(16, 16, iface::kViewShaded, 2), 16, 16, 0.5f);
}

INSTANTIATE_TEST_SUITE_P(Memory, OutputMemoryTest,
                         ::testing::Values(OutputMemory::Auto, OutputMemory::Staged, OutputMemory::Direct),
                         [](const ::testing::TestParamInfo<OutputMemory>& info) {
                           switch (info.param) {
                             case OutputMemory::Auto: return "Auto";
                             case OutputMemory::Staged: return "Staged";
                             default: return "Direct";
                           }
                         });

TEST_F(DispatchTest, AutoWritesHostMemoryDirectlyOnlyWithUnifiedMemory) {
  const ComputePipeline pipeline(context(), pattern_shader());
  const Renderer renderer(context(), pipeline);
  if (!context().has_unified_memory()) {
    EXPECT_TRUE(renderer.staged_output()) << context().device_name();
  }
  if (context().is_cpu()) {
    EXPECT_FALSE(renderer.staged_output()) << context().device_name();
  }
}

// Output pixel i = scene.values[i % n] + (0, 0, 0, i): the whole scene buffer
// reaches the shader, in order, at binding kSceneBinding.
std::vector<std::uint32_t> scene_copy_shader() {
  const std::string glsl = "#version 450\n" + std::string(embedded::file("interface.h")) + R"(
layout(local_size_x = kWorkgroupSizeX, local_size_y = kWorkgroupSizeY) in;
layout(std430, binding = kSceneBinding) readonly buffer Scene { vec4 values[]; } scene;

void main() {
  uvec2 p = gl_GlobalInvocationID.xy;
  if (p.x >= pc.width || p.y >= pc.height) return;
  uint i = p.y * pc.width + p.x;
  out_image.pixels[i] = scene.values[i % uint(scene.values.length())] + vec4(0.0, 0.0, 0.0, float(i));
}
)";
  backend::SpirvResult spirv = backend::glsl_to_spirv(glsl, {.optimize = true});
  EXPECT_TRUE(spirv.ok()) << spirv.error;
  return std::move(spirv.words);
}

// 13 vec4s: not a multiple of anything the 8x8 workgroups or the sizes below line up with.
std::vector<float> scene_values() {
  std::vector<float> values;
  for (int i = 0; i < 13; ++i) values.insert(values.end(), {i * 1.5f, -float(i), 1000.0f + i, 0.25f * i});
  return values;
}

class SceneBufferTest : public OutputMemoryTest {};

TEST_P(SceneBufferTest, ShaderReadsTheUploadedSceneBuffer) {
  const ComputePipeline pipeline(context(), scene_copy_shader(), PipelineBindings::OutputAndScene);
  EXPECT_TRUE(pipeline.has_scene_binding());
  const std::vector<float> values = scene_values();
  Renderer renderer(context(), pipeline, std::as_bytes(std::span(values)), GetParam());
  for (auto [w, h] : {std::pair{37u, 23u}, {5u, 3u}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    const Frame frame = renderer.render(w, h, iface::kViewShaded, 2);
    ASSERT_EQ(frame.pixels.size(), std::size_t{w} * h * 4);
    int mismatches = 0;
    for (std::size_t i = 0; i < std::size_t{w} * h; ++i) {
      const float* expected = &values[(i % 13) * 4];
      const float* p = &frame.pixels[i * 4];
      const bool ok = p[0] == expected[0] && p[1] == expected[1] && p[2] == expected[2] &&
                      p[3] == expected[3] + float(i);
      if (!ok && ++mismatches <= 5)
        ADD_FAILURE() << "pixel " << i << " = (" << p[0] << ", " << p[1] << ", " << p[2] << ", " << p[3] << ")";
    }
    EXPECT_EQ(mismatches, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Memory, SceneBufferTest,
                         ::testing::Values(OutputMemory::Auto, OutputMemory::Staged, OutputMemory::Direct),
                         [](const ::testing::TestParamInfo<OutputMemory>& info) {
                           switch (info.param) {
                             case OutputMemory::Auto: return "Auto";
                             case OutputMemory::Staged: return "Staged";
                             default: return "Direct";
                           }
                         });

TEST_F(DispatchTest, SceneBufferAndSceneBindingMustComeTogether) {
  const std::vector<float> values = scene_values();
  const ComputePipeline with_scene(context(), scene_copy_shader(), PipelineBindings::OutputAndScene);
  EXPECT_THROW(Renderer(context(), with_scene), std::invalid_argument);
  const ComputePipeline without_scene(context(), pattern_shader());
  EXPECT_FALSE(without_scene.has_scene_binding());
  EXPECT_THROW(Renderer(context(), without_scene, std::as_bytes(std::span(values))), std::invalid_argument);
}

TEST(FrameTest, MedianOfTimings) {
  Frame frame;
  EXPECT_TRUE(std::isnan(frame.median_gpu_ms()));
  frame.gpu_ms = {5.0, 1.0, 3.0};
  EXPECT_EQ(frame.median_gpu_ms(), 3.0);
  frame.gpu_ms = {4.0, 1.0, 3.0, 2.0};
  EXPECT_EQ(frame.median_gpu_ms(), 2.5);
}

}  // namespace
}  // namespace sdfc::rt
