#include "interpreter_support.h"

#include "driver/parameter_values.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>
#include <sstream>

#include <gtest/gtest.h>

#include "backend/interpreter/scene_encoding.h"
#include "compute_pipeline.h"
#include "image_output.h"
#include "interpreter_layout.h"
#include "render_support.h"

namespace sdfc::test {

CompileOutput compile_interpreted(const std::string& source, bool optimize, bool instrumented, bool camera_relative) {
  CompileOptions options;
  options.camera_relative = camera_relative;
  options.backend = Backend::Interpret;
  options.optimize = optimize;
  options.instrument_evaluations = instrumented;
  // As if in examples/: an example's includes resolve there.
  CompileOutput out = compile_source(std::string(SDFC_SOURCE_DIR) + "/examples/scene.sdf", source, options);
  EXPECT_TRUE(out.ok) << out.diagnostics;
  EXPECT_FALSE(out.scene_buffer.empty());
  return out;
}

namespace {

// One pipeline per shader variant for the whole binary, created after (so
// destroyed before) the shared context.
const rt::ComputePipeline& pipeline_for(const std::vector<std::uint32_t>& spirv) {
  rt::VulkanContext& ctx = context();  // constructed before the pipelines, so destroyed after them
  static std::vector<std::pair<std::vector<std::uint32_t>, std::unique_ptr<rt::ComputePipeline>>> pipelines;
  for (const auto& [words, pipeline] : pipelines)
    if (words == spirv) return *pipeline;
  pipelines.emplace_back(spirv, std::make_unique<rt::ComputePipeline>(ctx, spirv, rt::PipelineBindings::OutputAndScene));
  return *pipelines.back().second;
}

}  // namespace

rt::Frame render_interpreted(const CompileOutput& compiled, std::uint32_t view, std::uint32_t w, std::uint32_t h) {
  rt::Renderer renderer(context(), pipeline_for(compiled.spirv), compiled.scene_buffer);
  renderer.set_parameters(parameter_push_values(*compiled.module));  // the interpreter bakes them; harmless
  return renderer.render(w, h, view);
}

std::string FrameComparison::summary() const {
  std::ostringstream s;
  s << "mask differs on " << mask_differs << "/" << pixels << " pixels; depth out of tolerance on " << depth_out_of_tolerance
    << "/" << both_hit << " hit pixels (max |dt| = " << max_depth_error << "); colour off by > " << kColourTolerance << " on "
    << colour_out_of_tolerance << "/" << both_hit << " (max " << max_colour_error << ")";
  return s.str();
}

FrameComparison compare_frames(const rt::Frame& interpreted, const rt::Frame& specialized) {
  FrameComparison c;
  c.pixels = std::size_t{specialized.width} * specialized.height;
  for (std::size_t i = 0; i < c.pixels; ++i) {
    const float* a = &interpreted.pixels[4 * i];
    const float* b = &specialized.pixels[4 * i];
    bool hit_a = a[3] >= 0, hit_b = b[3] >= 0;
    if (hit_a != hit_b) {
      ++c.mask_differs;
      continue;
    }
    if (!hit_a) continue;
    ++c.both_hit;
    double dt = std::abs(double(a[3]) - b[3]);
    c.max_depth_error = std::max(c.max_depth_error, dt);
    if (dt > depth_tolerance(b[3])) ++c.depth_out_of_tolerance;
    double dc = std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
    c.max_colour_error = std::max(c.max_colour_error, dc);
    if (dc > kColourTolerance) ++c.colour_out_of_tolerance;
  }
  return c;
}

void expect_frames_agree(const std::string& label, const rt::Frame& interpreted, const rt::Frame& specialized) {
  ASSERT_EQ(interpreted.pixels.size(), specialized.pixels.size()) << label;
  EXPECT_EQ(rt::count_non_finite(interpreted), 0u) << label << ": NaN or Inf in the interpreter's render";
  EXPECT_EQ(rt::count_non_finite(specialized), 0u) << label << ": NaN or Inf in the specialized render";
  FrameComparison c = compare_frames(interpreted, specialized);
  std::cout << "[ " << label << " ] " << c.summary() << "\n";
  EXPECT_GE(1.0 - double(c.mask_differs) / c.pixels, kMaskAgreement) << label << ": " << c.summary();
  if (c.both_hit > 0) {
    EXPECT_GE(1.0 - double(c.depth_out_of_tolerance) / c.both_hit, kMaskAgreement) << label << ": " << c.summary();
    EXPECT_GE(1.0 - double(c.colour_out_of_tolerance) / c.both_hit, kColourAgreement) << label << ": " << c.summary();
  }
}

namespace {

interp::SceneHeader header_of(const std::vector<std::byte>& bytes) {
  interp::SceneHeader h{};
  if (bytes.size() >= sizeof h) std::memcpy(&h, bytes.data(), sizeof h);
  return h;
}

}  // namespace

std::uint64_t lavapipe_loop_bound(const CompileOutput& interpreted) {
  interp::SceneHeader h = header_of(interpreted.scene_buffer);
  std::uint64_t steps = h.counts.x, per_evaluation = std::uint64_t{h.counts.w} + 1;  // + the loop's own iteration
  std::uint64_t shadowed = 0;
  for (const ir::Light& l : interpreted.module->lights) shadowed += l.shadows;
  // The primary march and each shadow ray: steps × (one evaluation); the normal: a loop of 6
  // evaluations; the material: 1; the light loop.
  return steps * per_evaluation * (1 + shadowed) + 6 * (per_evaluation + 1) + per_evaluation + h.counts.z;
}

std::vector<std::string> program_opcodes(const std::vector<std::byte>& scene_buffer) {
  std::vector<std::string> names;
  std::istringstream listing(interp::disassemble_scene(scene_buffer));
  std::string line;
  while (std::getline(listing, line)) {
    // Instruction lines are "  WORD: name ..."; the header's lines start with a letter or ';'.
    std::size_t colon = line.find(':');
    if (colon == std::string::npos || line.find_first_not_of(' ') >= colon ||
        line.substr(line.find_first_not_of(' '), colon - line.find_first_not_of(' ')).find_first_not_of("0123456789") !=
            std::string::npos)
      continue;
    std::istringstream words(line.substr(colon + 1));
    std::string name;
    words >> name;
    if (line.find(" translated") != std::string::npos) name += ":translated";
    if (line.find(" affine") != std::string::npos) name += ":affine";
    names.push_back(name);
  }
  return names;
}

}  // namespace sdfc::test
