// Shared by the interpreter tests: compiling with --backend interpret,
// rendering with the one generic pipeline, and comparing the interpreter's
// render with the specialized shader's. The Vulkan context (validation layer
// on) and the specialized path are tests/render/render_support's.
//
// Tolerances, interpreter vs specialized (both on the same device, both in
// 32-bit floats, so they differ only by the order of float operations):
//   hit masks agree on >= kMaskAgreement (99.5 %) of pixels;
//   where both hit, |t_i - t_s| <= depth_tolerance(t_s) on >= 99.5 % of them;
//   where both hit, every colour channel within kColourTolerance on >= 99 %.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "driver/compile.h"
#include "renderer.h"

namespace sdfc::test {

constexpr double kColourTolerance = 0.02;
constexpr double kColourAgreement = 0.99;

// camera_relative = false keeps world coordinates (for tests of the layout as written).
CompileOutput compile_interpreted(const std::string& source, bool optimize = true, bool instrumented = false,
                                  bool camera_relative = true);

// Renders with the interpreter's pipeline, created once per test binary (the
// shader is the same for every scene) and bound to `compiled.scene_buffer`.
rt::Frame render_interpreted(const CompileOutput& compiled, std::uint32_t view, std::uint32_t w, std::uint32_t h);

struct FrameComparison {
  std::size_t pixels = 0, mask_differs = 0, both_hit = 0, depth_out_of_tolerance = 0, colour_out_of_tolerance = 0;
  double max_depth_error = 0, max_colour_error = 0;
  std::string summary() const;
};

FrameComparison compare_frames(const rt::Frame& interpreted, const rt::Frame& specialized);
// Compares, prints the counts, and asserts the tolerances above (and no NaN/Inf in either).
void expect_frames_agree(const std::string& label, const rt::Frame& interpreted, const rt::Frame& specialized);

// An upper bound on the loop iterations one invocation of the interpreter
// runs (march, normal, material, shadow rays), for lavapipe's limit of 65 535
// iterations per invocation, all loops together: past it lavapipe ends the
// loops early and the picture is wrong.
std::uint64_t lavapipe_loop_bound(const CompileOutput& interpreted);
constexpr std::uint64_t kLavapipeLoopLimit = 65535;

// The opcode names of the program in a scene buffer, in program order, with
// ":translated" / ":affine" appended for primitives with a fused transform.
std::vector<std::string> program_opcodes(const std::vector<std::byte>& scene_buffer);

}  // namespace sdfc::test
