#include "codegen/glsl_codegen.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "codegen/shader_frame.h"
#include "codegen/glsl_literals.h"
#include "codegen/gradient_emitter.h"
#include "codegen/half_precision.h"
#include "codegen/primitive_calls.h"
#include "codegen/sdf_emitter.h"
#include "embedded_files.h"
#include "codegen/scene_constants.h"
#include "ir/camera_rays.h"
#include "ir/verifier.h"

namespace sdfc::codegen {

namespace {

std::string scene_constants(const ir::Module& m, bool camera_outside, bool live_camera) {
  std::string out = "// Scene constants, baked in.\n" + baked_scene_constants(m);
  // False when the compiler found the camera outside every solid: the march's
  // inside/on-surface handling folds away.
  out += fmt::format("const bool kRaysMayStartInside = {};\n", camera_outside ? "false" : "true");
  // True for a viewer's build: the camera comes from the push constants.
  out += fmt::format("const bool kLiveCamera = {};\n", live_camera ? "true" : "false");
  return out;
}

template <std::size_t N>
bool any_live(const std::array<ir::ExprId, N>& live) {
  return std::any_of(live.begin(), live.end(), [](ir::ExprId e) { return e != ir::kNotLive; });
}

// A material's or light's field as GLSL: its live expression, or the literal.
std::string field_text(const ir::Module& m, ir::ExprId live, double value) {
  return live == ir::kNotLive ? float_literal(value) : live_expr_text(m.exprs, live);
}
std::string vec3_text(const ir::Module& m, const ir::ExprId* live, const ir::Vec3& v) {
  const std::array<std::string, 3> c{field_text(m, live[0], v.x), field_text(m, live[1], v.y), field_text(m, live[2], v.z)};
  return fmt::format("vec3({}, {}, {})", c[0], c[1], c[2]);
}

std::string material_literal(const ir::Module& m, const ir::Material& mat) {
  if (!any_live(mat.live))
    return fmt::format("Material({}, {}, {})", vec3_literal(mat.diffuse), float_literal(mat.specular), float_literal(mat.shininess));
  const std::array<std::string, 3> f{vec3_text(m, &mat.live[ir::kMaterialDiffuse], mat.diffuse),
                                     field_text(m, mat.live[ir::kMaterialSpecular], mat.specular),
                                     field_text(m, mat.live[ir::kMaterialShininess], mat.shininess)};
  return fmt::format("Material({}, {}, {})", f[0], f[1], f[2]);
}

std::string material_name(std::uint32_t index) { return fmt::format("kMaterial{}", index); }

// One constant per material; scene_material() picks or blends them. A live
// one reads the parameters, which no GLSL constant may: a macro instead.
std::string material_constants(const ir::Module& m) {
  std::string out;
  for (std::size_t i = 0; i < m.materials.size(); ++i) {
    const ir::Material& mat = m.materials[i];
    const std::string name = material_name(static_cast<std::uint32_t>(i));
    out += any_live(mat.live) ? fmt::format("#define {} {}  // {} (live)\n", name, material_literal(m, mat), comment_safe(mat.name))
                              : fmt::format("const Material {} = {};  // {}\n", name, material_literal(m, mat), comment_safe(mat.name));
  }
  return out;
}

// shade()'s view of a light: towards it (directional) or its position, and colour × intensity.
std::string light_literal(const ir::Module& m, const ir::Light& l) {
  const bool directional = l.kind == ir::LightKind::Directional;
  std::string vector, radiance;
  if (!any_live(l.live)) {
    vector = directional ? vec3_literal(-l.direction.x, -l.direction.y, -l.direction.z) : vec3_literal(l.position);
    radiance = vec3_literal(l.color.x * l.intensity, l.color.y * l.intensity, l.color.z * l.intensity);
  } else {
    const std::string v = vec3_text(m, &l.live[ir::kLightVector], directional ? l.direction : l.position);
    vector = directional ? fmt::format("(-normalize({}))", v) : v;  // a live direction has any length
    const std::array<std::string, 2> c{vec3_text(m, &l.live[ir::kLightColor], l.color),
                                       field_text(m, l.live[ir::kLightIntensity], l.intensity)};
    radiance = fmt::format("({} * {})", c[0], c[1]);
  }
  return fmt::format("SceneLight({}, {}, {}, {})", directional ? "true" : "false", l.shadows ? "true" : "false", vector, radiance);
}

const char* shadow_function(ir::ShadowKind kind) { return kind == ir::ShadowKind::Soft ? "soft_shadow" : "hard_shadow"; }

// The normal estimator the settings chose, as scene_normal(): only its code is in the shader.
std::string normal_function(ir::NormalEstimator e) {
  return fmt::format("{}\nvec3 scene_normal(vec3 p, float h) {{ return normal_{}(p, h); }}\n",
                     embedded::file(fmt::format("normals/{}.glsl", ir::name_of(e))), ir::name_of(e));
}

// scene_normal() and what it calls. Analytic normals differentiate the
// straight-line code; a union the distance walks as a scene table has no such
// code, and gets the tetrahedral estimate, with a note.
std::string normal_code(const ir::Module& m, const SdfFunctions& sdf, const GlslOptions& options,
                        const std::function<std::string(ir::NodeId)>& describe, std::string& note) {
  ir::NormalEstimator e = m.settings.normals;
  // Ambient occlusion samples along the nearest surface's own normal (the
  // analytic gradient) whichever estimator shades: at a concave crease a
  // differenced normal is the faces' bisector, along which the field reads
  // less occluded than beside it — a white speck on every contact line.
  const bool occlusion_gradient = m.settings.ao_samples > 0 && sdf.table.empty();
  if (e != ir::NormalEstimator::Analytic && !occlusion_gradient) return normal_function(e) + "\n";
  if (e == ir::NormalEstimator::Analytic && !sdf.table.empty()) {
    note = "analytic normals are not derived for a union of more than 128 objects (a scene table): tetrahedral normals instead";
    return "// Analytic normals: not derived for a scene table; the tetrahedral estimate.\n" +
           normal_function(ir::NormalEstimator::Tetrahedral) + "\n";
  }
  GradientFunction gradient = emit_gradient_function(m, describe, {options.instrument_evaluations, options.early_outs});
  // box_field.glsl first: its helpers serve the others.
  std::string out = snippet("gradients/box_field.glsl");
  for (const std::string& name : gradient.snippets)
    if (name != "gradients/box_field.glsl") out += snippet(name);
  out += "// The distance and its gradient by the chain rule (codegen/gradient_emitter.h).\n" + gradient.text + "\n";
  if (e != ir::NormalEstimator::Analytic) out += snippet("normals/analytic.glsl");
  return out + normal_function(e) + "\n";
}

// The direction ambient occlusion samples along (normal_code says why).
std::string occlusion_direction(const ir::Module& m, const SdfFunctions& sdf, const std::string& shading_normal) {
  if (m.settings.normals == ir::NormalEstimator::Analytic || !sdf.table.empty()) return shading_normal;
  return "normal_analytic(p, h)";
}

// shade() (lighting/shade.glsl) with only the sections of what the scene
// has, and what it reads, as this scene's constants.
std::string scene_lighting(const ir::Module& m, const SdfFunctions& sdf) {
  const bool any_shadows = std::any_of(m.lights.begin(), m.lights.end(), [](const ir::Light& l) { return l.shadows; });
  const SceneFeatures features{!m.lights.empty(), any_shadows, m.settings.ao_samples > 0};
  std::string out = (features.lights ? snippet("lighting/scene_light.glsl") : "") + snippet("lighting/shade.glsl", features);
  out += fmt::format("const uint kLightCount = {}u;\nuint scene_light_count() {{ return kLightCount; }}\n", m.lights.size());
  if (!m.lights.empty()) {
    // Constants, unless a light is live: then the list is built where it is read.
    const bool live = std::any_of(m.lights.begin(), m.lights.end(), [](const ir::Light& l) { return any_live(l.live); });
    std::string list = "SceneLight[](";
    for (std::size_t i = 0; i < m.lights.size(); ++i) list += fmt::format("{}\n    {}", i ? "," : "", light_literal(m, m.lights[i]));
    list += ")";
    if (live) {
      out += fmt::format("SceneLight scene_light(uint i) {{\n  SceneLight lights[{}] = {};\n  return lights[i];\n}}\n",
                         m.lights.size(), list);
    } else {
      out += fmt::format("const SceneLight kLights[{}] = {};\nSceneLight scene_light(uint i) {{ return kLights[i]; }}\n",
                         m.lights.size(), list);
    }
  }
  if (any_shadows)
    out += fmt::format("float scene_shadow(vec3 ro, vec3 rd, float max_t) {{ return {}(ro, rd, max_t); }}\n",
                       shadow_function(m.settings.shadows));
  if (m.settings.ao_samples > 0)
    out += fmt::format("vec3 occlusion_normal(vec3 p, float h, vec3 n) {{ return {}; }}\n",
                       occlusion_direction(m, sdf, m.lights.empty() ? "scene_normal(p, h)" : "n"));
  return out;
}

}  // namespace

std::string generate_glsl(const ir::Module& m, const GlslOptions& options) { return generate_shader(m, options).text; }

GlslShader generate_shader(const ir::Module& m, const GlslOptions& options) {
  if (auto errors = ir::verify(m); !errors.empty())
    throw std::logic_error("internal compiler error: GLSL back end given unverified IR: " + errors.front());
  const LiveValuesInScope live_values(m.exprs);

  auto describe = [&](ir::NodeId id) -> std::string {
    if (!options.source) return "";
    const std::uint32_t offset = m.origin(id).begin;
    const std::size_t file = options.source->file_at(offset);
    LineCol at = options.source->file(file).line_col(offset - options.source->base(file));
    if (file == 0) return fmt::format("line {}", at.line);
    // An included file's name, reduced to what can stand in a comment.
    std::string name = options.source->file(file).path();
    name = name.substr(name.find_last_of('/') + 1);
    return fmt::format("{} line {}", comment_safe(name), at.line);
  };
  const bool half = m.settings.precision == ir::Precision::Fp16;
  // A scene table's walk reads 32-bit records: half precision retypes straight-line code only.
  SdfFunctions sdf = emit_sdf_functions(m, describe, material_name,
                                        {options.instrument_evaluations, options.early_outs, half ? TableWalk::Off : options.scene_tables,
                                         options.scene_grids});

  std::string out = frame_prologue("Generated by sdfc. Do not edit: regenerate from the scene file.", half);
  out += "\n" + scene_constants(m, options.camera_outside, options.live_camera) + "\n";
  out += instrumentation_counters(options.instrument_evaluations);
  out += snippet("material.glsl");
  out += material_constants(m) + "\n";
  for (const std::string& name : sdf.snippets) out += snippet(name);
  out += sdf.table;
  if (half) {
    std::string snippets;
    // The primitives and operators the distance calls (not the material's helpers).
    for (const std::string& name : sdf.snippets)
      if (name.starts_with("sdf/") || name.starts_with("ops/")) snippets += snippet(name);
    HalfPrecisionText retyped = to_half_precision("// In half precision ('precision fp16').\n" + snippets + sdf.distance);
    if (retyped.out_of_range)
      return {"", {}, {}, "", fmt::format("'precision fp16': the scene needs the value {}, beyond half precision's largest (65504); "
                                      "use 'precision fp32' or scale the scene down", *retyped.out_of_range)};
    out += retyped.text + "\n";
    out += "// The march's 32-bit interface to the half-precision distance.\n"
           "float scene_distance(vec3 p) {\n  return float(scene_distance(f16vec3(p)));\n}\n\n";
  } else {
    out += sdf.distance + "\n";
  }
  if (sdf.material.empty())
    out += fmt::format("// The scene's one material.\nMaterial scene_material(vec3 p) {{\n  return {};\n}}\n\n", material_name(0));
  else
    out += "// The material at p, evaluated once per shaded point.\n" + sdf.material + "\n";
  std::string note;
  std::string normals = normal_code(m, sdf, options, describe, note);
  out += snippet("tolerances.glsl");
  if (options.kernel == Kernel::FieldProbe) {  // the field at given points: no lights, no march
    out += normals;
    out += entry_point(options.kernel);
    return {std::move(out), std::move(sdf.table_data), std::move(sdf.grids), std::move(note), ""};
  }
  out += snippet("relaxation.glsl");
  if (!m.lights.empty()) out += snippet("lighting/phong.glsl");
  bool any_shadows = std::any_of(m.lights.begin(), m.lights.end(), [](const ir::Light& l) { return l.shadows; });
  if (any_shadows)
    out += snippet("lighting/shadow_offset.glsl") + snippet(fmt::format("lighting/{}.glsl", shadow_function(m.settings.shadows)));
  if (m.settings.ao_samples > 0) out += snippet("lighting/ambient_occlusion.glsl");
  out += normals;
  out += scene_lighting(m, sdf) + "\n";
  out += entry_point(options.kernel);
  return {std::move(out), std::move(sdf.table_data), std::move(sdf.grids), std::move(note), ""};
}

}  // namespace sdfc::codegen
