// What the viewer knows of a compiled scene, read from the reflection the
// library returns with it (schemas/reflection.schema.json): the camera,
// the live parameters, what a camera frames and the knobs as compiled. The
// viewer sees the scene through the public API only (include/sdfc/sdfc.h).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace sdfc::view {

// A camera in world coordinates: the scene file's model (the reflection's "camera").
struct SceneCamera {
  glm::dvec3 position{0, 1, -5};
  glm::dvec3 target{0, 0, 0};
  glm::dvec3 up{0, 1, 0};
  double fov_degrees = 60;  // vertical
  friend bool operator==(const SceneCamera&, const SceneCamera&) = default;
};

struct SceneParameter {
  std::string name;
  double default_value = 0, min = 0, max = 0;
  std::string role = "user";  // "user" (a slider), or the clock's "time" / "frame"
};

// The scene's `animation` block: what the viewer plays.
struct SceneAnimation {
  double duration = 0, fps = 30;
  bool loop = true;
  std::uint32_t frames = 1;
};

struct Sphere {
  glm::dvec3 center{0, 0, 0};
  double radius = 0;
};

struct SceneFacts {
  SceneCamera camera;                      // the file's, in world coordinates
  glm::dvec3 world_origin{0, 0, 0};        // the shader's coordinates are relative to this point
  std::vector<SceneParameter> parameters;  // in push-constant order
  std::optional<SceneAnimation> animation;  // none: the scene does not move
  std::optional<Sphere> framing;           // around everything bounded (world coordinates); none when nothing is
  nlohmann::json render;                   // every quality knob as compiled, and the background
  std::string quality_summary;             // one line for people (api::Result::quality_summary)
};

// The quality presets' names, in order (the `quality` knob's choices: api::quality_knobs()).
std::vector<std::string> quality_presets();

// Throws nlohmann::json::exception when `reflection` is not the library's reflection.
SceneFacts scene_facts(const std::string& reflection, std::string quality_summary);

}  // namespace sdfc::view
