#include "orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include <sdfc/sdfc.h>

namespace sdfc::view {
namespace {

glm::dvec3 to_glm(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }
std::array<double, 3> to_array(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

api::CameraBasis basis_of(const SceneCamera& c) {
  return api::camera_basis(to_array(c.position), to_array(c.target), to_array(c.up), c.fov_degrees);
}

// Rodrigues' rotation of v about the unit axis by `radians`.
glm::dvec3 rotate(const glm::dvec3& v, const glm::dvec3& axis, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1 - c);
}

constexpr double kDegrees = std::numbers::pi / 180;
constexpr double kPoleMargin = 1.0 * kDegrees;  // the view never looks straight along the up axis

}  // namespace

OrbitCamera::OrbitCamera(const SceneCamera& start)
    : target_(start.target),
      offset_(start.position - start.target),
      up_(glm::normalize(start.up)),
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
  const api::CameraBasis basis = basis_of(camera());
  const double height = 2 * glm::length(offset_) * basis.tan_half_fov;
  target_ += (to_glm(basis.right) * right + to_glm(basis.up) * up) * height;
}

void OrbitCamera::zoom(double factor) {
  if (factor > 0 && std::isfinite(factor)) offset_ /= factor;
}

void OrbitCamera::fly(double forward, double right) {
  const api::CameraBasis basis = basis_of(camera());
  const double distance = glm::length(offset_);
  target_ += (to_glm(basis.forward) * forward + to_glm(basis.right) * right) * distance;
}

void OrbitCamera::frame(const Sphere& sphere) {
  const double half_fov = fov_degrees_ * kDegrees / 2;
  const double distance = 1.1 * sphere.radius / std::sin(half_fov);
  target_ = sphere.center;
  offset_ = glm::normalize(offset_) * std::max(distance, 1e-6);
}

SceneCamera OrbitCamera::camera() const { return {target_ + offset_, target_, up_, fov_degrees_}; }

rt::LiveCamera live_camera(const SceneCamera& camera, const glm::dvec3& world_origin) {
  SceneCamera shifted = camera;
  shifted.position -= world_origin;
  shifted.target -= world_origin;
  const api::CameraBasis b = basis_of(shifted);
  auto f3 = [](const std::array<double, 3>& v) { return std::array<float, 3>{float(v[0]), float(v[1]), float(v[2])}; };
  return {f3(b.position), f3(b.forward), f3(b.right), f3(b.up), float(b.tan_half_fov)};
}

}  // namespace sdfc::view
