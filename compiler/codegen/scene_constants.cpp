#include "codegen/scene_constants.h"

#include <algorithm>

#include <fmt/format.h>

#include "codegen/glsl_literals.h"

namespace sdfc::codegen {

namespace {

std::string literal(std::uint32_t v) { return fmt::format("{}u", v); }
std::string literal(double v) { return float_literal(v); }
std::string literal(const ir::Vec3& v) { return vec3_literal(v); }

bool is_live(std::uint32_t) { return false; }
bool is_live(double) { return false; }
bool is_live(const ir::Vec3&) { return false; }
bool is_live(const LiveVec3& v) {
  return std::any_of(v.live->begin(), v.live->end(), [](ir::ExprId e) { return e != ir::kNotLive; });
}

// The GLSL of a constant or of a live colour (its live components as the expressions of the params).
std::string text(std::uint32_t v, const ir::Module&) { return literal(v); }
std::string text(double v, const ir::Module&) { return literal(v); }
std::string text(const ir::Vec3& v, const ir::Module&) { return literal(v); }
std::string text(const LiveVec3& v, const ir::Module& m) {
  if (!is_live(v)) return literal(v.value);
  const double c[3] = {v.value.x, v.value.y, v.value.z};
  std::string out[3];
  for (int i = 0; i < 3; ++i) out[i] = (*v.live)[i] == ir::kNotLive ? float_literal(c[i]) : live_expr_text(m.exprs, (*v.live)[i]);
  return fmt::format("vec3({}, {}, {})", out[0], out[1], out[2]);
}

constexpr const char* glsl_type(const char* type) {
  return std::string_view(type) == "Uint" ? "uint" : std::string_view(type) == "Float" ? "float" : "vec3";
}

}  // namespace

std::string baked_scene_constants(const ir::Module& m) {
  const ir::RenderSettings& s = m.settings;
  const ir::CameraBasis cam = ir::camera_basis(m.camera);
  std::string out;
  // A value that reads the parameters cannot be a GLSL constant: a macro of its expression.
#define SDFC_BAKE(name, type, field, component, value, when)                                            \
  if (when) {                                                                                           \
    const auto v = value;                                                                               \
    out += is_live(v) ? fmt::format("#define {} {}\n", #name, text(v, m))                                \
                      : fmt::format("const {} {} = {};\n", glsl_type(#type), #name, text(v, m));        \
  }
  SDFC_SCENE_CONSTANTS(SDFC_BAKE)
#undef SDFC_BAKE
  return out;
}

std::string scene_header_constants() {
  std::string out;
#define SDFC_READ(name, type, field, component, value, when) \
  out += fmt::format("#define {} (scene.header.{}.{})\n", #name, #field, #component);
  SDFC_SCENE_CONSTANTS(SDFC_READ)
#undef SDFC_READ
  return out;
}

}  // namespace sdfc::codegen
