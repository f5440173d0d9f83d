// The camera-relative pass and the per-object step reduction change how the
// field is written, never what it is: checked with the double-precision
// evaluator, against the same scene compiled without them.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "driver/compile.h"
#include "evaluator.h"
#include "ir/affine.h"
#include "scenes.h"
#include "tracer.h"

namespace sdfc::reference {
namespace {

using namespace testing;

ir::Module compiled(const std::string& source, bool camera_relative) {
  CompileOptions options;
  options.camera_relative = camera_relative;
  options.stop_after_glsl = true;
  CompileOutput out = compile_source("t.sdf", source, options);
  EXPECT_TRUE(out.ok && out.module) << out.diagnostics;
  return out.ok ? *out.module : ir::Module{};
}

std::string file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// distance_after(p) == distance_before(p + shift) around the camera.
void expect_same_field_shifted(const std::string& label, const std::string& source) {
  ir::Module world = compiled(source, false), shifted = compiled(source, true);
  const ir::Vec3 c = shifted.world_origin;
  EXPECT_EQ(c, world.camera.position) << label;
  EXPECT_EQ(shifted.camera.position, (ir::Vec3{})) << label;
  double scale = 1 + std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z)});
  for (const ir::Vec3& p : random_points(300, 12, 7)) {
    double a = distance(shifted, p), b = distance(world, p + c);
    EXPECT_NEAR(a, b, 1e-9 * scale) << label << " at " << p.x << " " << p.y << " " << p.z;
  }
}

TEST(CameraRelative, EveryExampleIsTheSameFieldShifted) {
  int examples = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SDFC_SOURCE_DIR) + "/examples"))
    if (e.path().extension() == ".sdf") expect_same_field_shifted(e.path().stem().string(), file(e.path())), ++examples;
  EXPECT_GE(examples, 12);
}

// Operators that look at the point keep the shift above them (mirror, limited
// repetition, twist, elongate, displacement, a live position); infinite
// repetition takes it modulo its period.
TEST(CameraRelative, OperatorsThatSeeThePointAreShiftedAboveThem) {
  const char* camera = "camera { position 7.3 2.1 -5.4; target 0 0 0 }\n";
  for (const char* objects : {
           "group { mirror x; sphere { position 2 0 0 } }",
           "box { size 0.5; repeat 2 0 3; repeat_count 3 0 2 }",
           "torus { repeat 3 0 3 }",
           "box { size 0.4 2 0.4; twist 40 }",
           "torus { elongate 0.5 0 0.2 }",
           "sphere { displace 0.1 5 }",
           "param x { default 1; min -2; max 2 }\nsphere { position x 0 0 }",
           "plane { normal 0.3 1 0.2 }",
           "infinite_cylinder { radius 0.4 }",
       })
    expect_same_field_shifted(objects, std::string(camera) + objects + "\n");
}

// Far from the origin the shader's numbers stay small: every transform offset
// is a few units, and an infinite repetition's shift is under its period.
TEST(CameraRelative, FarScenesGetSmallConstants) {
  ir::Module far = compiled("camera { position 1000000.3 2 1000000; target 1000000 0 1000006 }\n"
                            "plane { position 1000000 0 1000000 }\nbox { position 1000000 0.5 1000006 }\n"
                            "group { position 1000000 0 0; torus { repeat 3 0 3 } }\n",
                            true);
  for (const ir::Node& n : far.nodes()) {
    if (n.op != ir::Op::Transform) continue;
    for (int i = 9; i < 12; ++i) EXPECT_LT(std::abs(n.params[i]), 10) << "offset " << n.params[i];
  }
}

// The per-object step reduction: the distortions example marches with step
// 1 (the distorted objects are divided by their own bound), its field is
// 1-Lipschitz and has the same surface as the field without the reduction,
// and the reference takes fewer steps per pixel than with the old global step.
TEST(LocalStepScale, DistortedObjectsSlowOnlyTheirOwnRays) {
  const std::string source = file(std::string(SDFC_SOURCE_DIR) + "/examples/distortions.sdf");
  ir::Module local = compiled(source, true);
  EXPECT_EQ(local.settings.step_scale, 1);
  // A user step_scale turns the reduction off: the old global step, 1 / L(root).
  ir::Module unreduced = compiled(source, true);
  {
    CompileOptions options;
    options.stop_after_glsl = true;
    // The global step the compiler chose before per-object reduction.
    double global = 1 / (1 + 0.08 * 9);  // displace 0.08 9: L = 1 + A F, the larger of the two
    unreduced = *compile_source("t.sdf", source + "render { step_scale " + std::to_string(global) + " }\n", options).module;
    EXPECT_TRUE(unreduced.settings.step_scale_from_user);
  }
  // A valid distance bound: the ball of radius d around a point outside holds
  // no point inside the (unreduced) surface. And the same surface: the signs agree.
  std::size_t checked = 0;
  for (const ir::Vec3& p : random_points(1500, 3, 11)) {
    ir::Vec3 q = p + ir::Vec3{0, 0, 7};  // around the objects (camera-relative: they are 7 in front)
    double d = distance(local, q), u = distance(unreduced, q);
    if (std::abs(u) > 1e-9) EXPECT_EQ(d > 0, u > 0) << "the surface moved at " << q.x << " " << q.y << " " << q.z;
    if (d <= 0) continue;
    EXPECT_LE(d, std::abs(u) * (1 + 1e-12) + 1e-12) << "the reduction never lengthens a step";
    for (const ir::Vec3& direction : random_points(12, 1, checked + 3)) {
      if (norm(direction) < 1e-3) continue;
      EXPECT_GE(distance(unreduced, q + 0.999 * d * unit(direction)), 0) << "a step of d would enter the surface";
    }
    ++checked;
  }
  EXPECT_GT(checked, 500u);
  auto mean_steps = [](const ir::Module& m) {
    TraceImage image = trace(m, 64, 64);
    double sum = 0;
    for (std::uint32_t s : image.steps) sum += s;
    return sum / double(image.steps.size());
  };
  double with_local = mean_steps(local), with_global = mean_steps(unreduced);
  std::cout << "distortions, reference steps per pixel at 64x64: per-object " << with_local << ", global step "
            << with_global << "\n";
  EXPECT_LT(with_local, 0.8 * with_global);
}

}  // namespace
}  // namespace sdfc::reference
