#include <gtest/gtest.h>

#include <cmath>

#include "ir/camera_rays.h"
#include "orbit_camera.h"

namespace sdfc::view {
namespace {

double distance(const glm::dvec3& a, const glm::dvec3& b) {
  return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z);
}

const SceneCamera kStart{{0, 2, -6}, {0, 0.5, 0}, {0, 1, 0}, 50};

// The compiler's camera model, to hold the viewer's against.
ir::CameraBasis basis_of(const SceneCamera& c) {
  return ir::camera_basis({{c.position.x, c.position.y, c.position.z}, {c.target.x, c.target.y, c.target.z},
                           {c.up.x, c.up.y, c.up.z}, c.fov_degrees});
}

TEST(OrbitCamera, StartsAsTheSceneCamera) {
  EXPECT_EQ(OrbitCamera(kStart).camera(), kStart);
}

TEST(OrbitCamera, OrbitKeepsTheTargetAndDistanceAndComesBack) {
  OrbitCamera camera(kStart);
  const double radius = distance(kStart.position, kStart.target);
  camera.orbit(90, 0);
  SceneCamera turned = camera.camera();
  EXPECT_EQ(turned.target, kStart.target);
  EXPECT_NEAR(distance(turned.position, turned.target), radius, 1e-9);
  EXPECT_NEAR(turned.position.y, kStart.position.y, 1e-9);  // yaw turns about the up axis
  EXPECT_GT(distance(turned.position, kStart.position), radius);  // a quarter turn away
  camera.orbit(270, 0);
  EXPECT_LT(distance(camera.camera().position, kStart.position), 1e-9);
  camera.orbit(0, 20);
  camera.orbit(0, -20);
  EXPECT_LT(distance(camera.camera().position, kStart.position), 1e-9);
}

TEST(OrbitCamera, PitchStopsShortOfThePole) {
  OrbitCamera camera(kStart);
  camera.orbit(0, 500);
  const SceneCamera c = camera.camera();
  const ir::CameraBasis basis = basis_of(c);  // finite: the view never looks along the up axis
  EXPECT_TRUE(std::isfinite(basis.right.x) && std::isfinite(basis.up.y));
  EXPECT_GT(c.position.y, c.target.y);
  EXPECT_NEAR(distance(c.position, c.target), distance(kStart.position, kStart.target), 1e-9);
}

TEST(OrbitCamera, ZoomAndPan) {
  OrbitCamera camera(kStart);
  camera.zoom(2);
  EXPECT_NEAR(distance(camera.camera().position, kStart.target), distance(kStart.position, kStart.target) / 2, 1e-9);
  camera.pan(0, 1);  // one view height up
  const SceneCamera c = camera.camera();
  EXPECT_GT(c.target.y, kStart.target.y);
  EXPECT_NEAR(c.target.x, 0, 1e-9);
}

TEST(OrbitCamera, FrameSeesTheWholeSphere) {
  OrbitCamera camera(kStart);
  const Sphere sphere{{10, 0, 3}, 4};
  camera.frame(sphere);
  const SceneCamera c = camera.camera();
  EXPECT_EQ(c.target, sphere.center);
  // The sphere's angular radius fits within half the vertical field of view.
  const double angular = std::asin(sphere.radius / distance(c.position, sphere.center));
  EXPECT_LT(angular, c.fov_degrees * 3.14159265358979 / 360);
  EXPECT_GT(angular, 0.8 * c.fov_degrees * 3.14159265358979 / 360);
}

TEST(LiveCamera, IsTheSceneCameraShiftedByTheWorldOrigin) {
  const glm::dvec3 origin{0, 2, -6};
  const rt::LiveCamera live = live_camera(kStart, origin);
  const ir::CameraBasis basis = basis_of(kStart);
  EXPECT_EQ(live.position, (std::array<float, 3>{0, 0, 0}));
  EXPECT_FLOAT_EQ(live.forward[2], float(basis.forward.z));
  EXPECT_FLOAT_EQ(live.tan_half_fov, float(basis.tan_half_fov));
  EXPECT_GT(live.tan_half_fov, 0);
}

}  // namespace
}  // namespace sdfc::view
