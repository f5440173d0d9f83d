#include "orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "ir/camera_rays.h"

namespace sdfc::view {
namespace {

glm::dvec3 to_glm(const ir::Vec3& v) { return {v.x, v.y, v.z}; }
ir::Vec3 to_ir(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// Rodrigues' rotation of v about the unit axis by `radians`.
glm::dvec3 rotate(const glm::dvec3& v, const glm::dvec3& axis, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1 - c);
}

constexpr double kDegrees = std::numbers::pi / 180;
constexpr double kPoleMargin = 1.0 * kDegrees;  // the view never looks straight along the up axis

}  // namespace

OrbitCamera::OrbitCamera(const ir::Camera& start)
    : target_(to_glm(start.target)),
      offset_(to_glm(start.position) - to_glm(start.target)),
      up_(glm::normalize(to_glm(start.up))),
      fov_degrees_(start.fov_degrees) {}

void OrbitCamera::orbit(double yaw_degrees, double pitch_degrees) {
  offset_ = rotate(offset_, up_, -yaw_degrees * kDegrees);
  // Pitch about the screen's right axis, clamped so the eye stays off the poles.
  const double length = glm::length(offset_);
  const double from_up = std::acos(std::clamp(glm::dot(offset_ / length, up_), -1.0, 1.0));
  const double wanted = std::clamp(from_up - pitch_degrees * kDegrees, kPoleMargin, std::numbers::pi - kPoleMargin);
  const glm::dvec3 right = glm::normalize(glm::cross(up_, -offset_));
  offset_ = rotate(offset_, right, from_up - wanted);
}

void OrbitCamera::pan(double right, double up) {
  const ir::CameraBasis basis = ir::camera_basis(camera());
  const double height = 2 * glm::length(offset_) * basis.tan_half_fov;
  target_ += (to_glm(basis.right) * right + to_glm(basis.up) * up) * height;
}

void OrbitCamera::zoom(double factor) {
  if (factor > 0 && std::isfinite(factor)) offset_ /= factor;
}

void OrbitCamera::fly(double forward, double right) {
  const ir::CameraBasis basis = ir::camera_basis(camera());
  const double distance = glm::length(offset_);
  target_ += (to_glm(basis.forward) * forward + to_glm(basis.right) * right) * distance;
}

void OrbitCamera::frame(const analysis::BoundingSphere& sphere) {
  const double half_fov = fov_degrees_ * kDegrees / 2;
  const double distance = 1.1 * sphere.radius / std::sin(half_fov);
  target_ = to_glm(sphere.center);
  offset_ = glm::normalize(offset_) * std::max(distance, 1e-6);
}

ir::Camera OrbitCamera::camera() const {
  return {to_ir(target_ + offset_), to_ir(target_), to_ir(up_), fov_degrees_};
}

ir::Camera world_camera(const ir::Module& module) {
  ir::Camera c = module.camera;
  c.position = to_ir(to_glm(c.position) + to_glm(module.world_origin));
  c.target = to_ir(to_glm(c.target) + to_glm(module.world_origin));
  return c;
}

rt::LiveCamera live_camera(const ir::Camera& camera, const ir::Vec3& world_origin) {
  ir::Camera shifted = camera;
  shifted.position = to_ir(to_glm(camera.position) - to_glm(world_origin));
  shifted.target = to_ir(to_glm(camera.target) - to_glm(world_origin));
  const ir::CameraBasis b = ir::camera_basis(shifted);
  auto f3 = [](const ir::Vec3& v) { return std::array<float, 3>{float(v.x), float(v.y), float(v.z)}; };
  return {f3(b.position), f3(b.forward), f3(b.right), f3(b.up), float(b.tan_half_fov)};
}

std::optional<analysis::BoundingSphere> scene_extent(const ir::Module& module) {
  std::optional<analysis::BoundingSphere> extent = analysis::bounded_part_extent(module);
  if (extent) extent->center = to_ir(to_glm(extent->center) + to_glm(module.world_origin));
  return extent;
}

}  // namespace sdfc::view
