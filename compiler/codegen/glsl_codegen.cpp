#include "codegen/glsl_codegen.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "codegen/glsl_literals.h"
#include "codegen/sdf_emitter.h"
#include "embedded_files.h"
#include "ir/camera_rays.h"
#include "ir/verifier.h"

namespace sdfc::codegen {

namespace {

const char* snippet_for(ir::Op op) {
  switch (op) {
    case ir::Op::Sphere: return "sdf/sphere.glsl";
    case ir::Op::Box: return "sdf/box.glsl";
    case ir::Op::Torus: return "sdf/torus.glsl";
    case ir::Op::Plane: return "sdf/plane.glsl";
    default: return nullptr;
  }
}

std::string scene_constants(const ir::Module& m) {
  const ir::RenderSettings& s = m.settings;
  ir::CameraBasis cam = ir::camera_basis(m.camera);
  std::string out = "// Scene constants, baked in.\n";
  out += fmt::format("const uint kMaxSteps = {}u;\n", s.max_steps);
  out += fmt::format("const float kEpsilon = {};\n", float_literal(s.epsilon));
  out += fmt::format("const float kMaxDistance = {};\n", float_literal(s.max_distance));
  // Normals and shadow-ray offsets scale with epsilon, but not below what a
  // 32-bit float can resolve at unit scale.
  out += fmt::format("const float kNormalDelta = {};\n", float_literal(std::max(s.epsilon, 1e-4)));
  out += fmt::format("const vec3 kBackground = {};\n", vec3_literal(s.background));
  out += fmt::format("const vec3 kCameraPosition = {};\n", vec3_literal(cam.position));
  out += fmt::format("const vec3 kCameraForward = {};\n", vec3_literal(cam.forward));
  out += fmt::format("const vec3 kCameraRight = {};\n", vec3_literal(cam.right));
  out += fmt::format("const vec3 kCameraUp = {};\n", vec3_literal(cam.up));
  out += fmt::format("const float kTanHalfFov = {};\n", float_literal(cam.tan_half_fov));
  return out;
}

std::string material_code(const ir::Module& m, bool per_object) {
  std::string out = "struct Material {\n  vec3 diffuse;\n  float specular;\n  float shininess;\n};\n\n";
  auto literal = [](const ir::Material& mat) {
    return fmt::format("Material({}, {}, {})", vec3_literal(mat.diffuse), float_literal(mat.specular), float_literal(mat.shininess));
  };
  if (!per_object) {
    out += fmt::format("// The scene's one material: {}\nMaterial scene_material(vec3 p) {{\n  return {};\n}}\n",
                       comment_safe(m.materials[0].name), literal(m.materials[0]));
    return out;
  }
  out += fmt::format("const Material kMaterials[{}] = Material[](\n", m.materials.size());
  for (std::size_t i = 0; i < m.materials.size(); ++i)
    out += fmt::format("  {}{}  // {}: {}\n", literal(m.materials[i]), i + 1 < m.materials.size() ? "," : "", i,
                       comment_safe(m.materials[i].name));
  out += ");\n\n";
  out += "// The closest object's material, evaluated once per shaded point.\n";
  out += "Material scene_material(vec3 p) {\n  return kMaterials[scene_material_id(p)];\n}\n";
  return out;
}

std::string shade_function(const ir::Module& m) {
  std::string out = "vec3 shade(vec3 p, vec3 rd) {\n";
  out += "  Material mat = scene_material(p);\n";
  out += fmt::format("  vec3 color = {} * mat.diffuse;\n", vec3_literal(m.ambient));
  if (!m.lights.empty()) {
    out += "  vec3 n = scene_normal(p);\n  vec3 v = -rd;\n";
  }
  bool any_shadows = std::any_of(m.lights.begin(), m.lights.end(), [](const ir::Light& l) { return l.shadows; });
  if (any_shadows) out += "  vec3 shadow_origin = p + n * (2.0 * kNormalDelta);\n";
  for (std::size_t i = 0; i < m.lights.size(); ++i) {
    const ir::Light& l = m.lights[i];
    ir::Vec3 radiance{l.color.x * l.intensity, l.color.y * l.intensity, l.color.z * l.intensity};
    out += fmt::format("  {{  // light {}: {}\n", i, l.kind == ir::LightKind::Directional ? "directional" : "point");
    if (l.kind == ir::LightKind::Directional) {
      out += fmt::format("    vec3 l = {};\n", vec3_literal(-l.direction.x, -l.direction.y, -l.direction.z));
      if (l.shadows) out += "    float lit = hard_shadow(shadow_origin, l, kMaxDistance);\n";
    } else {
      out += fmt::format("    vec3 to_light = {} - p;\n    float dist = length(to_light);\n    vec3 l = to_light / max(dist, 1e-20);\n",
                         vec3_literal(l.position));
      if (l.shadows) out += "    float lit = hard_shadow(shadow_origin, l, dist);\n";
    }
    out += fmt::format("    color += {}phong(n, v, l, mat, {});\n", l.shadows ? "lit * " : "", vec3_literal(radiance));
    out += "  }\n";
  }
  out += "  return color;\n}\n";
  return out;
}

}  // namespace

std::string generate_glsl(const ir::Module& m, const GlslOptions& options) {
  if (auto errors = ir::verify(m); !errors.empty())
    throw std::logic_error("internal compiler error: GLSL back end given unverified IR: " + errors.front());

  auto describe = [&](ir::NodeId id) -> std::string {
    if (!options.source) return "";
    LineCol at = options.source->line_col(m.origin(id).begin);
    return fmt::format("line {}", at.line);
  };
  SdfFunctions sdf = emit_sdf_functions(m, describe);

  std::string out = "#version 450\n// Generated by sdfc. Do not edit: regenerate from the scene file.\n\n";
  out += embedded::file("interface.h");
  out += "\n" + scene_constants(m) + "\n";
  for (ir::Op op : sdf.primitives_used) out += std::string(embedded::file(snippet_for(op))) + "\n";
  out += sdf.distance + "\n";
  if (!sdf.material_id.empty()) out += sdf.material_id + "\n";
  out += material_code(m, !sdf.material_id.empty()) + "\n";
  if (!m.lights.empty()) out += std::string(embedded::file("lighting/phong.glsl")) + "\n";
  bool any_shadows = std::any_of(m.lights.begin(), m.lights.end(), [](const ir::Light& l) { return l.shadows; });
  if (any_shadows) out += std::string(embedded::file("lighting/hard_shadow.glsl")) + "\n";
  // shade() calls scene_normal(), defined in march.glsl: declare it first.
  out += "vec3 scene_normal(vec3 p);\n\n";
  out += shade_function(m) + "\n";
  out += embedded::file("march.glsl");
  return out;
}

}  // namespace sdfc::codegen
