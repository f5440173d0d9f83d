// Shared by the render tests: one validated Vulkan context, compile + render,
// and the GPU-vs-CPU-reference comparison with its stated tolerances:
//   hit masks agree on >= 99.5% of pixels (silhouette pixels may differ: the
//     GPU marches in 32-bit floats);
//   where both hit, |t_gpu - t_cpu| <= depth_tolerance(t) for >= 99.5% of
//     those pixels; a pixel off by more than kDepthOutlier must sit on a
//     silhouette (a neighbour's reference depth jumps by more than that):
//     there one precision grazes an edge that the other passes.
#pragma once
#include <string>

#include "driver/compile.h"
#include "renderer.h"
#include "tracer.h"
#include "vulkan_context.h"

namespace sdfc::test {

constexpr double kMaskAgreement = 0.995;
constexpr double kDepthOutlier = 0.25;
inline double depth_tolerance(double t) { return 1e-3 + 1e-3 * t; }

std::string read(const std::string& path);
std::vector<std::string> examples();

// One Vulkan context with the validation layer for the whole test binary.
rt::VulkanContext& context();

CompileOutput compile(const std::string& source, bool optimize = true);
// Pushes the module's live parameter values (parameter_push_values).
rt::Frame render(const CompileOutput& compiled, std::uint32_t view, std::uint32_t w, std::uint32_t h);

struct Comparison {
  std::size_t pixels = 0, mask_differs = 0, both_hit = 0, depth_out_of_tolerance = 0, outliers_off_silhouette = 0;
  double max_depth_error = 0;
  std::string summary() const;
};

Comparison compare(const rt::Frame& gpu, const reference::TraceImage& cpu);
// The reference traced with no step cap that matters, live parameters at
// their values in the module; asserts that no ray ran out.
reference::TraceImage converged_reference(const ir::Module& module, std::uint32_t width, std::uint32_t height);
// Traces the converged reference, compares, prints the counts, and asserts the tolerances.
void expect_matches_reference(const std::string& label, const rt::Frame& gpu, const ir::Module& module);

}  // namespace sdfc::test
