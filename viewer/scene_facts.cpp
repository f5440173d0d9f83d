#include "scene_facts.h"

#include <sdfc/sdfc.h>

namespace sdfc::view {

namespace {

glm::dvec3 vec3(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

}  // namespace

std::vector<std::string> quality_presets() {
  for (const api::QualityKnob& k : api::quality_knobs())
    if (k.name == "quality") return k.choices;
  return {};
}

SceneFacts scene_facts(const std::string& reflection, std::string quality_summary) {
  const nlohmann::json j = nlohmann::json::parse(reflection);
  SceneFacts f;
  const nlohmann::json& camera = j.at("camera");
  f.camera = {vec3(camera.at("position")), vec3(camera.at("target")), vec3(camera.at("up")), camera.at("fov_degrees").get<double>()};
  f.world_origin = vec3(j.at("world_origin"));
  for (const nlohmann::json& p : j.at("parameters"))
    f.parameters.push_back({p.at("name").get<std::string>(), p.at("default").get<double>(), p.at("min").get<double>(),
                            p.at("max").get<double>(), p.value("role", "user")});
  if (const nlohmann::json& a = j.at("animation"); !a.is_null())
    f.animation = SceneAnimation{a.at("duration").get<double>(), a.at("fps").get<double>(), a.at("loop").get<bool>(),
                                 a.at("frames").get<std::uint32_t>()};
  if (const nlohmann::json& bounds = j.at("bounds"); bounds.contains("framing"))
    f.framing = Sphere{vec3(bounds["framing"].at("center")), bounds["framing"].at("radius").get<double>()};
  f.render = j.at("render");
  f.quality_summary = std::move(quality_summary);
  return f;
}

}  // namespace sdfc::view
