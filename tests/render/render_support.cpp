#include "render_support.h"

#include "driver/parameter_values.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <gtest/gtest.h>

#include "compute_pipeline.h"

namespace sdfc::test {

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

rt::VulkanContext& context() {
  static auto ctx = std::make_unique<rt::VulkanContext>(rt::ContextOptions{rt::DevicePreference::Auto, true});
  return *ctx;
}

CompileOutput compile(const std::string& source, bool optimize) {
  CompileOptions options;
  options.optimize = optimize;
  // As if in examples/: an example's includes resolve there.
  CompileOutput out = compile_source(std::string(SDFC_SOURCE_DIR) + "/examples/scene.sdf", source, options);
  EXPECT_TRUE(out.ok) << out.diagnostics;
  return out;
}

rt::Frame render(const CompileOutput& compiled, std::uint32_t view, std::uint32_t w, std::uint32_t h) {
  // A scene table (large unions as data, codegen/scene_table.h) is bound when there is one.
  rt::ComputePipeline pipeline(context(), compiled.spirv, rt::bindings_for(compiled.scene_buffer));
  rt::Renderer renderer(context(), pipeline, compiled.scene_buffer);
  renderer.set_parameters(parameter_push_values(*compiled.module));
  return renderer.render(w, h, view);
}

std::string Comparison::summary() const {
  return "mask differs on " + std::to_string(mask_differs) + "/" + std::to_string(pixels) + " pixels; depth out of tolerance on " +
         std::to_string(depth_out_of_tolerance) + "/" + std::to_string(both_hit) + " hit pixels; max |dt| = " +
         std::to_string(max_depth_error) + "; outliers off silhouettes: " + std::to_string(outliers_off_silhouette);
}

static bool on_silhouette(const reference::TraceImage& cpu, std::size_t i) {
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

reference::TraceImage converged_reference(const ir::Module& module, std::uint32_t width, std::uint32_t height) {
  // The reference evaluates constants: live parameters at the values the GPU
  // was given (render() pushes the module's; a module bound already is unchanged).
  std::vector<double> values;
  for (const ir::Parameter& p : module.parameters) values.push_back(double(float(p.value)));
  const ir::Module bound = ir::bind_parameters(module, values);
  reference::TraceImage cpu = reference::trace(bound, width, height, 0, reference::TraceOptions::converged());
  EXPECT_EQ(cpu.exhausted, 0u) << "the reference must converge: a reference ray ran out of "
                               << reference::TraceOptions::converged().max_steps << " steps";
  return cpu;
}

void expect_matches_reference(const std::string& label, const rt::Frame& gpu, const ir::Module& module) {
  reference::TraceImage cpu = converged_reference(module, gpu.width, gpu.height);
  Comparison c = compare(gpu, cpu);
  std::cout << "[ " << label << " ] " << c.summary() << "; GPU rays out of steps: " << gpu.exhausted_primary << "\n";
  EXPECT_GE(1.0 - double(c.mask_differs) / c.pixels, kMaskAgreement) << label << ": " << c.summary();
  if (c.both_hit > 0) {
    EXPECT_GE(1.0 - double(c.depth_out_of_tolerance) / c.both_hit, kMaskAgreement) << label << ": " << c.summary();
    EXPECT_EQ(c.outliers_off_silhouette, 0u) << label << ": " << c.summary();
  }
}

}  // namespace sdfc::test
