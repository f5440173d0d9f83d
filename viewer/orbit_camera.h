// The viewer's camera: it orbits, pans and zooms about a target point, in
// world coordinates (double), and starts as the scene file's camera. The
// shader gets it as a live camera (interface.h) in its camera-relative
// coordinates, through the one camera model sdfc's shaders use (api::camera_basis).
#pragma once
#include <optional>

#include <glm/vec3.hpp>

#include "renderer.h"
#include "scene_facts.h"

namespace sdfc::view {

class OrbitCamera {
 public:
  explicit OrbitCamera(const SceneCamera& start);

  // Turns about the target: `yaw` about the up axis, `pitch` towards it
  // (degrees; the pitch stops short of the poles).
  void orbit(double yaw_degrees, double pitch_degrees);
  // Moves target and eye sideways, in units of the view's height at the target.
  void pan(double right, double up);
  // Divides the distance to the target by `factor` (> 1 moves closer).
  void zoom(double factor);
  // Moves eye and target along the view (WASD fly), in units of the distance.
  void fly(double forward, double right);
  // Looks at the whole of `sphere` (world coordinates) from the current direction.
  void frame(const Sphere& sphere);

  SceneCamera camera() const;

 private:
  glm::dvec3 target_;
  glm::dvec3 offset_;  // eye - target
  glm::dvec3 up_;      // unit
  double fov_degrees_;
};

// `camera` (world coordinates) as the shader's live camera: shifted into the
// shader's camera-relative coordinates (SceneFacts::world_origin).
rt::LiveCamera live_camera(const SceneCamera& camera, const glm::dvec3& world_origin);

}  // namespace sdfc::view
