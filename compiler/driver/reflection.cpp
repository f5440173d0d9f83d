#include "driver/reflection.h"

#include <cmath>
#include <cstddef>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analysis/bounds.h"
#include "driver/scene_sidecar.h"
#include "ir/affine.h"
#include "interface.h"
#include "ir/render_quality.h"

namespace sdfc {

namespace {

using nlohmann::json;
using PushConstants = iface::PushConstants;

json vec3(const ir::Vec3& v) { return json::array({v.x, v.y, v.z}); }

json member(std::string_view name, std::size_t offset, std::string_view type, std::size_t bytes, std::string_view meaning) {
  return {{"name", name}, {"offset", offset}, {"type", type}, {"bytes", bytes}, {"meaning", meaning}};
}

// The push-constant block, member by member, with offsets from the C++ view
// of interface.h (the block the shader declares from the same file).
json push_constants() {
  json members = json::array({
      member("width", offsetof(PushConstants, width), "uint", sizeof(std::uint32_t), "image width in pixels"),
      member("height", offsetof(PushConstants, height), "uint", sizeof(std::uint32_t), "image height in pixels"),
      member("view_mode", offsetof(PushConstants, view_mode), "uint", sizeof(std::uint32_t), "what rgb holds: see view_modes"),
      member("live_tan_half_fov", offsetof(PushConstants, live_tan_half_fov), "float", sizeof(float),
             "> 0: live_right/up/forward replace the scene's camera (tan of half the vertical field of view); 0: the scene's own"),
      member("params", offsetof(PushConstants, params), "float[16]", sizeof(float) * iface::kMaxParameters,
             "the live parameters' values, by slot (see parameters)"),
      member("live_right", offsetof(PushConstants, live_right), "vec4", sizeof(iface::vec4),
             "live camera: unit screen-right in xyz, the position's x in w (shader coordinates: world minus world_origin)"),
      member("live_up", offsetof(PushConstants, live_up), "vec4", sizeof(iface::vec4), "live camera: unit screen-up; the position's y in w"),
      member("live_forward", offsetof(PushConstants, live_forward), "vec4", sizeof(iface::vec4),
             "live camera: unit forward; the position's z in w"),
  });
  return {{"bytes", sizeof(PushConstants)}, {"members", std::move(members)}};
}

json output_binding(codegen::Kernel kernel) {
  json b = {{"set", 0},
            {"binding", iface::kOutputBinding},
            {"name", "out_image"},
            {"type", "storage_buffer"},
            {"access", "read_write"},
            {"header_words", iface::kOutputHeaderWords},
            {"header", json::array({{{"word", iface::kStatPrimaryExhausted}, {"meaning", "primary rays that ran out of march steps"}},
                                    {{"word", iface::kStatShadowExhausted}, {"meaning", "shadow rays that ran out of march steps"}}})},
            {"header_zeroed_by_host", true},
            {"pixels_offset", iface::kOutputHeaderWords * sizeof(std::uint32_t)},
            {"pixel_stride", sizeof(iface::vec4)},
            {"pixel_format", "vec4: rgb = linear colour, w = hit distance t (-1: the ray hit nothing)"},
            {"pixel_order", "row-major, top row first"},
            {"bytes_for_image", "pixels_offset + pixel_stride * width * height"}};
  if (kernel == codegen::Kernel::FieldProbe) {  // shaders/probe.glsl: points for pixels, no rays
    b.erase("header");
    b["pixel_stride"] = 2 * sizeof(iface::vec4);
    b["pixel_format"] =
        "two vec4 per point, point i = y * width + x: the host writes (x, y, z, normal step; <= 0: the shader's) in shader "
        "coordinates (world minus world_origin) into the first; the shader replaces them with (distance, diffuse rgb) "
        "and (unit normal xyz, specular)";
  }
  return b;
}

json scene_binding(const ReflectionFiles& files) {
  json b = {{"set", 0},
            {"binding", iface::kSceneBinding},
            {"name", "scene"},
            {"type", "storage_buffer"},
            {"access", "read_only"},
            {"bytes", files.scene_buffer_bytes},
            {"contents", "the bytes of the sidecar file after its header"}};
  if (!files.sidecar.empty()) b["file"] = files.sidecar;
  b["file_offset"] = kSidecarHeaderBytes;
  return b;
}

const char* role_name(ir::ParameterRole role) {
  switch (role) {
    case ir::ParameterRole::User: return "user";
    case ir::ParameterRole::Time: return "time";
    case ir::ParameterRole::Frame: return "frame";
  }
  return "user";
}

json parameters(const ir::Module& m) {
  json list = json::array();
  for (std::size_t slot = 0; slot < m.parameters.size(); ++slot) {
    const ir::Parameter& p = m.parameters[slot];
    list.push_back({{"name", p.name},
                    {"slot", slot},
                    {"offset", offsetof(PushConstants, params) + slot * sizeof(float)},
                    {"default", p.value},
                    {"min", p.min},
                    {"max", p.max},
                    {"role", role_name(p.role)}});
  }
  return list;
}

// What a renderer steps through: push frame / fps as `time` and the frame as `frame`.
json animation(const ir::Animation& a) {
  if (!a.declared()) return nullptr;
  return {{"duration", a.duration}, {"fps", a.fps}, {"loop", a.loop}, {"frames", a.frames()}};
}

json materials(const ir::Module& m) {
  json list = json::array();
  for (std::size_t i = 0; i < m.materials.size(); ++i) {
    const ir::Material& mat = m.materials[i];
    list.push_back({{"index", i}, {"name", mat.name}, {"diffuse", vec3(mat.diffuse)}, {"specular", mat.specular},
                    {"shininess", mat.shininess}});
  }
  return list;
}

// In world coordinates, as the scene file wrote them. "framing" encloses
// the bounded objects only, so a scene on a ground plane can still be framed.
json bounds(const ir::Module& m) {
  auto world = [&](const ir::Vec3& v) { return plus(v, m.world_origin); };
  json b = {{"bounded", false}};
  if (!m.root.valid()) return b;
  const std::vector<analysis::BoundingSphere> spheres = analysis::bounding_spheres(m);
  if (const std::optional<analysis::BoundingSphere> part = analysis::bounded_part_extent(m, spheres))
    b["framing"] = {{"center", vec3(world(part->center))}, {"radius", part->radius}};
  const analysis::BoundingSphere& root = spheres[m.root.index];
  if (!root.bounded()) return b;
  const ir::Vec3 c = world(root.center);
  b["bounded"] = true;
  b["center"] = vec3(c);
  b["radius"] = root.radius;
  b["box_min"] = vec3({c.x - root.radius, c.y - root.radius, c.z - root.radius});
  b["box_max"] = vec3({c.x + root.radius, c.y + root.radius, c.z + root.radius});
  return b;
}

json view_modes() {
  return json::array({{{"value", iface::kViewShaded}, {"name", "shaded"}},
                      {{"value", iface::kViewDistance}, {"name", "distance"}},
                      {{"value", iface::kViewExhausted}, {"name", "exhausted"}},
                      {{"value", iface::kViewNormal}, {"name", "normal"}},
                      {{"value", iface::kViewSteps}, {"name", "steps"}},
                      {{"value", iface::kViewEvaluations}, {"name", "evaluations"}}});
}

// Every quality knob of the table, then the look.
json render(const ir::RenderSettings& s) {
  json out = quality_knobs_json(s);
  out["background"] = vec3(s.background);
  return out;
}

}  // namespace

json quality_knobs_json(const ir::RenderSettings& s) {
  json out = json::object();
  for (const ir::KnobInfo& k : ir::kKnobs) {
    const double v = ir::knob_value(s, k.knob);
    if (k.kind == ir::KnobKind::Choice) out[std::string(k.name)] = ir::knob_value_text(s, k.knob);
    else if (k.kind == ir::KnobKind::Count) out[std::string(k.name)] = static_cast<std::uint32_t>(v);
    else out[std::string(k.name)] = v;
  }
  return out;
}

std::string reflection_json(const ir::Module& m, const CompileOptions& options, const ReflectionFiles& files) {
  json bindings = json::array({output_binding(options.kernel)});
  if (files.scene_buffer_bytes > 0) bindings.push_back(scene_binding(files));
  const ir::RenderSettings& s = m.settings;
  json doc = {
      {"version", kReflectionVersion},
      {"generator", "sdfc 0.1.0"},
      {"shader", {{"file", files.shader},
                  {"stage", "compute"},
                  {"entry_point", "main"},
                  {"backend", options.backend == Backend::Interpret ? "interpret" : "specialized"},
                  {"kernel", options.kernel == codegen::Kernel::FieldProbe ? "field_probe" : "render"},
                  {"target_env", backend::name_of(options.target_env)},
                  {"spirv_version", fmt::format("{}.{}", backend::spirv_version(options.target_env) >> 16,
                                                (backend::spirv_version(options.target_env) >> 8) & 0xff)},
                  {"bytes", files.shader_bytes},
                  {"needs_shader_float16", s.precision == ir::Precision::Fp16}}},
      {"workgroup_size", json::array({iface::kWorkgroupSizeX, iface::kWorkgroupSizeY, 1})},
      {"dispatch", "ceil(width / workgroup_size[0]) x ceil(height / workgroup_size[1]) x 1"},
      {"bindings", std::move(bindings)},
      {"push_constants", push_constants()},
      {"view_modes", view_modes()},
      {"parameters", parameters(m)},
      {"animation", animation(m.animation)},
      {"materials", materials(m)},
      {"camera", {{"position", vec3(plus(m.camera.position, m.world_origin))},
                  {"target", vec3(plus(m.camera.target, m.world_origin))},
                  {"up", vec3(m.camera.up)},
                  {"fov_degrees", m.camera.fov_degrees}}},
      {"world_origin", vec3(m.world_origin)},
      {"bounds", bounds(m)},
      {"render", render(s)},
  };
  return doc.dump(2) + "\n";
}

}  // namespace sdfc
