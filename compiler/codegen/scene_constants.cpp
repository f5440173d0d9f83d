#include "codegen/scene_constants.h"

#include <fmt/format.h>

#include "codegen/glsl_literals.h"

namespace sdfc::codegen {

namespace {

std::string literal(std::uint32_t v) { return fmt::format("{}u", v); }
std::string literal(double v) { return float_literal(v); }
std::string literal(const ir::Vec3& v) { return vec3_literal(v); }

constexpr const char* glsl_type(const char* type) {
  return std::string_view(type) == "Uint" ? "uint" : std::string_view(type) == "Float" ? "float" : "vec3";
}

}  // namespace

std::string baked_scene_constants(const ir::Module& m) {
  const ir::RenderSettings& s = m.settings;
  const ir::CameraBasis cam = ir::camera_basis(m.camera);
  std::string out;
#define SDFC_BAKE(name, type, field, component, value, when) \
  if (when) out += fmt::format("const {} {} = {};\n", glsl_type(#type), #name, literal(value));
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
