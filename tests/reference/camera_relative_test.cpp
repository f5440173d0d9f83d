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
#include "analysis/lipschitz.h"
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
  // As if in examples/: an example's includes resolve there.
  CompileOutput out = compile_source(std::string(SDFC_SOURCE_DIR) + "/examples/t.sdf", source, options);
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
// repetition, twist, elongate, displacement, polar repetition across its axis,
// a live position); infinite repetition takes it modulo its period.
TEST(CameraRelative, OperatorsThatSeeThePointAreShiftedAboveThem) {
  const char* camera = "camera { position 7.3 2.1 -5.4; target 0 0 0 }\n";
  for (const char* objects : {
           "group { mirror x; sphere { position 2 0 0 } }",
           "box { size 0.5; repeat 2 0 3; repeat_count 3 0 2 }",
           "torus { repeat 3 0 3 }",
           "box { size 0.4 2 0.4; twist 40 }",
           "torus { elongate 0.5 0 0.2 }",
           "sphere { displace 0.1 5 }",
           "box { size 0.4; position 2 0.5 0.3; repeat_polar 5 }",
           "torus { radius 0.4; tube 0.1; position 0 1.5 0.2; repeat_polar 7 x }",
           "group { repeat_polar 3 z; position 1 1 1\n sphere { radius 0.3; position 1.5 0 0 } }",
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

ir::Module compiled_with(const std::string& source, const std::string& render) {
  return compiled(source + "render { " + render + " }\n", true);
}

// The per-object step reduction changes the field, never the surface: the
// signs agree with the unreduced field (a user step_scale turns the
// reduction off), and it stays a valid bound: the ball of radius d around a
// point outside holds no point inside. Also under round, onion and
// displacement, which read other levels of the field than zero.
TEST(LocalStepScale, SameSurfaceAndAValidBound) {
  const std::string camera = "camera { position 0 1 -6; target 0 0 0 }\nplane { position 0 -1.2 0 }\n";
  for (const std::string& objects : {
           file(std::string(SDFC_SOURCE_DIR) + "/examples/distortions.sdf"),
           camera + "group { round 0.2\n box { size 0.8 2 0.8; twist 70 }\n sphere { position 1.5 0 0 } }",
           camera + "group { onion 0.1\n box { size 0.8 2 0.8; twist 70 }\n sphere { position 1.5 0 0 } }",
           camera + "group { displace 0.05 6\n sphere { radius 0.8; displace 0.05 9 }\n box { position 1.5 0 0 } }",
           camera + "box { size 0.8 2 0.8; twist 70\n sphere { position 1.2 0 0; blend smooth 0.4 } }",
       }) {
    ir::Module local = compiled(objects, true), unreduced = compiled_with(objects, "step_scale 1");
    EXPECT_TRUE(unreduced.settings.set_by_user(ir::Knob::step_scale));
    std::size_t checked = 0;
    for (const ir::Vec3& p : random_points(1200, 3, 11)) {
      ir::Vec3 q = p + ir::Vec3{0, 0, 6.5};  // around the objects (camera-relative: they are ~6 in front)
      double d = distance(local, q), u = distance(unreduced, q);
      if (std::abs(u) > 1e-9) { EXPECT_EQ(d > 0, u > 0) << objects << "\nthe surface moved at " << q.x << " " << q.y << " " << q.z; }
      if (d <= 0) continue;
      for (const ir::Vec3& direction : random_points(12, 1, checked + 3)) {
        if (norm(direction) < 1e-3) continue;
        EXPECT_GE(distance(unreduced, q + 0.999 * d * unit(direction)), 0) << objects << "\na step of d would enter the surface";
      }
      ++checked;
    }
    EXPECT_GT(checked, 300u) << objects;
  }
}

// On the distortions example the march needs the global step no more (1),
// and the reference takes fewer steps per pixel than with the one global
// step the compiler chose before (1 / L of the whole scene).
TEST(LocalStepScale, DistortedObjectsSlowOnlyTheirOwnRays) {
  const std::string source = file(std::string(SDFC_SOURCE_DIR) + "/examples/distortions.sdf");
  ir::Module local = compiled(source, true);
  EXPECT_EQ(local.settings.step_scale, 1);
  ir::Module unreduced = compiled_with(source, "step_scale 1");
  const double global = 1 / analysis::lipschitz_bounds(unreduced).bound[unreduced.root.index];
  ASSERT_LT(global, 1);
  ir::Module old_global = compiled_with(source, "step_scale " + std::to_string(global));
  auto mean_steps = [](const ir::Module& m) {
    TraceImage image = trace(m, 64, 64);
    double sum = 0;
    for (std::uint32_t s : image.steps) sum += s;
    return sum / double(image.steps.size());
  };
  double with_local = mean_steps(local), with_global = mean_steps(old_global);
  std::cout << "distortions, reference steps per pixel at 64x64: per-object " << with_local << ", global step " << global
            << ": " << with_global << "\n";
  EXPECT_LT(with_local, 0.8 * with_global);
}

}  // namespace
}  // namespace sdfc::reference
