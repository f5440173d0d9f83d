// The warnings about scenes that compile but cannot render well
// (driver/view_checks.h), each at the line responsible, and their absence
// where the scene is fine.
#include <gtest/gtest.h>

#include "scene_helpers.h"

namespace sdfc {
namespace {

using test::errors_of;
using test::has;

TEST(ViewChecks, CameraInsideOrOnASurface) {
  std::string inside = errors_of("camera { position 0 0 0; target 0 0 1 }\nbox { size 1; position 5 0 0 }\nsphere { radius 2 }\n");
  EXPECT_TRUE(has(inside, "test.sdf:3:1: warning: the camera is inside this sphere (the distance field is -2 there)")) << inside;
  std::string on = errors_of("camera { position 0 0 -1; target 0 0 1 }\nsphere { radius 1 }\n");
  EXPECT_TRUE(has(on, "test.sdf:2:1: warning: the camera is on the surface of this sphere")) << on;
  EXPECT_FALSE(has(errors_of("camera { position 0 0 -1.01; target 0 0 1 }\nsphere { radius 1 }\n"), "warning"));
}

TEST(ViewChecks, ObjectsBeyondMaxDistance) {
  std::string far = errors_of("render { max_distance 100 }\nsphere { }\nbox { position 0 0 300 }\n");
  EXPECT_TRUE(has(far, "test.sdf:3:1: warning: this box is at least 304 from the camera, beyond max_distance 100")) << far;
  EXPECT_FALSE(has(errors_of("render { max_distance 400 }\nsphere { }\nbox { position 0 0 300 }\n"), "warning"));
  // Unset, max_distance reaches past everything bounded (passes/fit_to_view.h).
  EXPECT_FALSE(has(errors_of("sphere { }\nbox { position 0 0 300 }\n"), "warning"));
}

TEST(ViewChecks, FeaturesUnderTenEpsilon) {
  std::string small = errors_of("torus { radius 1; tube 0.005 }\n");
  EXPECT_TRUE(has(small, "test.sdf:1:1: warning: this torus's tube is 0.005 in world units, under 10 x epsilon (0.001)")) << small;
  // A scale shrinks the feature too.
  EXPECT_TRUE(has(errors_of("sphere { radius 0.5; scale 0.01 }\n"), "radius is 0.005 in world units"));
  EXPECT_FALSE(has(errors_of("render { epsilon 0.0001 }\ntorus { radius 1; tube 0.005 }\n"), "warning"));
  // A distance scale is not a size: the per-object step reduction divides a
  // displaced sphere's distance by 51, not its radius.
  EXPECT_FALSE(has(errors_of("plane { }\nsphere { radius 0.3; displace 0.05 1000 }\n"), "10 x epsilon"));
}

TEST(ViewChecks, ObjectsWhereFloatsAreCoarserThanEpsilon) {
  std::string coarse = errors_of("camera { position 0 0 -100000; target 0 0 0 }\nrender { epsilon 0.001; max_distance 200000 }\nsphere { radius 10 }\n");
  EXPECT_TRUE(has(coarse, "test.sdf:3:1: warning: this sphere reaches 1e+05 from the camera, where 32-bit floats are")) << coarse;
}

TEST(ViewChecks, HorizonsThatNeedMoreThanMaxSteps) {
  const char* level = "camera { position 0 0.3 0; target 0 0.3 10 }\nplane { }\n";
  std::string low = errors_of(std::string("render { epsilon 0.001; max_distance 100 }\n") + level);
  EXPECT_TRUE(has(low, "test.sdf:3:1: warning: rays towards this plane's horizon need about 1901 steps")) << low;
  EXPECT_FALSE(has(errors_of(std::string("render { epsilon 0.001; max_distance 100; max_steps 2000 }\n") + level), "warning"));
  // Looking down at the plane, the horizon is out of view.
  EXPECT_FALSE(has(errors_of("camera { position 0 0.3 0; target 0 -10 1 }\nplane { }\n"), "warning"));
}

TEST(ViewChecks, MarchesLongerThanLavapipesLoopLimit) {
  std::string lights;
  for (int i = 0; i < 6; ++i) lights += "directional_light { direction " + std::to_string(i - 3) + " -1 0.5 }\n";
  std::string more = errors_of("render { max_steps 10000 }\n" + lights + "sphere { }\n");
  EXPECT_TRUE(has(more, "warning: a pixel may take up to 70006 loop iterations (max_steps 10000 for the primary ray, "
                        "shadow_steps 10000 for each of 6 shadowed lights): Mesa's lavapipe stops")) << more;
  EXPECT_FALSE(has(errors_of("render { max_steps 10000 }\ndirectional_light { }\npoint_light { }\nsphere { }\n"), "lavapipe"));
}

TEST(ViewChecks, ExamplesAreQuiet) {
  for (const std::string& name : test::example_names()) {
    const std::string path = std::string(SDFC_SOURCE_DIR) + "/examples/" + name + ".sdf";
    std::string diagnostics = errors_of(test::read_file(path), path);
    EXPECT_FALSE(has(diagnostics, "warning")) << name << ":\n" << diagnostics;
  }
}

}  // namespace
}  // namespace sdfc
