// The field-probe kernel (--kernel field, shaders/probe.glsl) on lavapipe:
// at points in and around a scene, its distance, normal and material are the
// CPU reference's, for both back ends and for a scene table.
#include <array>
#include <cmath>
#include <set>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "compute_pipeline.h"
#include "driver/parameter_values.h"
#include "evaluator.h"
#include "render_support.h"

namespace sdfc {
namespace {

using namespace test;

CompileOutput compile_probe(const std::string& source, Backend backend) {
  CompileOptions options;
  options.backend = backend;
  options.kernel = codegen::Kernel::FieldProbe;
  return compile_source("probe.sdf", source, options);
}

// A lattice of points over [-2.5, 2.5]^3, off the grid's symmetry planes.
std::vector<ir::Vec3> lattice() {
  std::vector<ir::Vec3> points;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j)
      for (int k = 0; k < 9; ++k) points.push_back({-2.5 + 0.6 * i + 0.013, -2.5 + 0.6 * j + 0.007, -2.5 + 0.6 * k + 0.011});
  return points;
}

// `near_only`: compare distances only within `kNear` of a surface, and
// elsewhere only as a bound: a scene table or grid answers far from every
// operand with a lower bound (README, *Scene grids*), not the distance.
void expect_probe_matches_reference(const std::string& source, Backend backend, bool near_only = false) {
  constexpr double kNear = 0.02;
  SCOPED_TRACE(source);
  CompileOutput out = compile_probe(source, backend);
  ASSERT_TRUE(out.ok && out.module) << out.diagnostics;
  if (backend == Backend::Specialized) {
    EXPECT_EQ(out.glsl.find("phong("), std::string::npos) << "a probe shades nothing";
  }
  std::vector<double> values;  // the reference reads constants: live values bound as the GPU gets them
  for (const ir::Parameter& p : out.module->parameters) values.push_back(double(float(p.value)));
  const ir::Module bound = ir::bind_parameters(*out.module, values);
  rt::ComputePipeline pipeline(context(), out.spirv, rt::bindings_for(out.scene_buffer));
  rt::Renderer renderer(context(), pipeline, out.scene_buffer);
  renderer.set_parameters(parameter_push_values(*out.module));
  const std::vector<ir::Vec3> points = lattice();
  std::vector<std::array<float, 3>> shader_points;
  const ir::Vec3 o = out.module->world_origin;
  for (const ir::Vec3& p : points) shader_points.push_back({float(p.x - o.x), float(p.y - o.y), float(p.z - o.z)});
  const std::vector<rt::FieldSample> got = renderer.probe(shader_points, 1e-3f);
  ASSERT_EQ(got.size(), points.size());
  std::size_t normals = 0;
  double worst = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    // The module's own coordinates: the point as the shader saw it.
    const ir::Vec3 q{shader_points[i][0], shader_points[i][1], shader_points[i][2]};
    const reference::Sample r = reference::evaluate(bound, q);
    const double tolerance = 1e-4 * (1 + std::abs(r.distance));
    if (near_only && std::abs(r.distance) > kNear) {
      EXPECT_LE(got[i].distance, r.distance + tolerance) << "point " << i << ": a bound never exceeds the distance";
      continue;
    }
    worst = std::max(worst, std::abs(got[i].distance - r.distance));
    EXPECT_NEAR(got[i].distance, r.distance, tolerance) << "point " << i;
    EXPECT_NEAR(got[i].diffuse[0], r.blended.diffuse.x, 2e-3) << "point " << i;
    EXPECT_NEAR(got[i].diffuse[2], r.blended.diffuse.z, 2e-3) << "point " << i;
    const double g = std::sqrt(r.gradient.x * r.gradient.x + r.gradient.y * r.gradient.y + r.gradient.z * r.gradient.z);
    if (std::abs(r.distance) < (near_only ? kNear : 0.3) && g > 0.9) {
      const double cosine = (got[i].normal[0] * r.gradient.x + got[i].normal[1] * r.gradient.y + got[i].normal[2] * r.gradient.z) / g;
      normals += cosine > 0.99;
    }
  }
  std::printf("%s: %zu points, max |d - reference| %.3g, %zu normals near the surface within 8 degrees\n",
              backend == Backend::Interpret ? "interpret" : "specialized", points.size(), worst, normals);
  EXPECT_GT(normals, near_only ? 3u : 20u);
  EXPECT_TRUE(context().validation_messages().empty());
}

constexpr const char* kScene =
    "material red { diffuse 0.9 0.1 0.1 }\nmaterial blue { diffuse 0.1 0.2 0.9 }\n"
    "box { size 1.6 1 1.2; rotate 10 25 0; material red }\n"
    "sphere { radius 0.8; position 0.9 0.4 -0.3; material blue; blend smooth 0.4 }\n"
    "subtract cylinder { radius 0.3; height 3; position -0.4 0 0 }\n"
    "torus { radius 1.2; tube 0.2; position 0 -1.2 0; twist 40 }\n";

TEST(FieldProbe, SpecializedMatchesTheReference) { expect_probe_matches_reference(kScene, Backend::Specialized); }
TEST(FieldProbe, InterpreterMatchesTheReference) { expect_probe_matches_reference(kScene, Backend::Interpret); }

TEST(FieldProbe, AnalyticNormalsAndLiveParametersToo) {
  expect_probe_matches_reference("render { normals analytic }\nparam r { default 0.7; min 0.3; max 1 }\n"
                                 "sphere { radius r; position 0 r 0 }\nbox { size 1; position 0.8 0 0; rotate 0 0 30; blend smooth 0.2 }\n",
                                 Backend::Specialized);
}

TEST(FieldProbe, ASceneTableToo) {
  std::string scene;
  for (int i = 0; i < 150; ++i)
    scene += fmt::format("sphere {{ radius 0.12; position {} {} {} }}\n", -2.2 + 0.3 * (i % 15), -1.5 + 0.3 * ((i / 15) % 10), 0.1 * (i % 7));
  CompileOutput out = compile_probe(scene, Backend::Specialized);
  ASSERT_TRUE(out.ok) << out.diagnostics;
  EXPECT_FALSE(out.scene_buffer.empty()) << "150 spheres should become a scene table or grid";
  expect_probe_matches_reference(scene, Backend::Specialized, /*near_only=*/true);
}

// Every op of the live-expression table as the shader computes it (its GLSL
// text, on lavapipe) against the compiler's own double-precision value of it,
// the one the analyses and the reference use: the radius of a sphere,
// 2 + 0.2 f(a), probed from 3 units away at values of `a` across its range.
TEST(FieldProbe, EveryLiveFunctionMeansInTheShaderWhatTheCompilerComputes) {
  const char* const kCases[] = {
      "a + 0.5", "a - 0.5", "a * 0.5", "a / 3", "-a", "min(a, 0.3)", "max(a, 0.3)", "abs(a)", "clamp(a, -1, 1)",
      "sqrt(a + 2)", "sin(a)", "cos(a)", "mix(0, 1, a)", "floor(a)", "fract(a)", "mod(a, 0.7)", "sign(a)",
      "step(0.25, a)", "smoothstep(-1, 1, a)", "pow(a + 2.5, 1.5)", "exp(a)", "atan2(a, 1.5)",
  };
  const double kValues[] = {-1.9, -0.77, -0.25, 0, 0.25, 0.6, 1.3, 1.99};
  std::set<ir::ExprOp> covered;
  double worst = 0;
  for (const char* f : kCases) {
    SCOPED_TRACE(f);
    CompileOutput out = compile_probe(fmt::format("param a {{ default 0; min -2; max 2 }}\nsphere {{ radius 2 + 0.2 * ({}) }}\n", f),
                                      Backend::Specialized);
    ASSERT_TRUE(out.ok && out.module) << out.diagnostics;
    for (std::size_t i = 0; i < out.module->exprs.size(); ++i) covered.insert(out.module->exprs.at(static_cast<ir::ExprId>(i)).op);
    rt::ComputePipeline pipeline(context(), out.spirv, rt::bindings_for(out.scene_buffer));
    rt::Renderer renderer(context(), pipeline, out.scene_buffer);
    const ir::Vec3 o = out.module->world_origin;
    const std::vector<std::array<float, 3>> point = {{float(3 - o.x), float(-o.y), float(-o.z)}};
    for (double a : kValues) {
      const float pushed = float(a);
      renderer.set_parameters(std::vector<float>{pushed});
      const std::vector<rt::FieldSample> got = renderer.probe(point, 1e-3f);
      ASSERT_EQ(got.size(), 1u);
      const ir::Module bound = ir::bind_parameters(*out.module, {double(pushed)});
      const double want = reference::evaluate(bound, {point[0][0], point[0][1], point[0][2]}).distance;
      worst = std::max(worst, std::abs(got[0].distance - want));
      EXPECT_NEAR(got[0].distance, want, 2e-6 * (1 + std::abs(want))) << "at a = " << a;
    }
  }
  for (const ir::ExprOpInfo& info : ir::kExprOps)
    EXPECT_TRUE(covered.count(info.op)) << "no case reads '" << info.spelling << "': add one above";
  std::printf("%zu live functions at %zu values each: max |shader - compiler| %.3g\n", std::size(kCases), std::size(kValues), worst);
  EXPECT_TRUE(context().validation_messages().empty());
}

TEST(FieldProbe, ReflectionDescribesTheKernel) {
  CompileOptions options;
  options.kernel = codegen::Kernel::FieldProbe;
  CompileOutput out = compile_source("probe.sdf", "sphere { }\n", options);
  ASSERT_TRUE(out.ok);
  EXPECT_NE(out.glsl.find("uint i = 2u * (at.y * pc.width + at.x);"), std::string::npos);
  EXPECT_EQ(out.glsl.find("MarchResult"), std::string::npos) << "no march in a probe";
}

}  // namespace
}  // namespace sdfc
