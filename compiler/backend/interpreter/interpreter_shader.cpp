#include "backend/interpreter/interpreter_shader.h"

#include <map>
#include <tuple>
#include <mutex>
#include <utility>

#include "codegen/primitive_calls.h"
#include "codegen/scene_constants.h"
#include "codegen/shader_frame.h"
#include "ir/op_info.h"

namespace sdfc::interp {

std::string interpreter_glsl(bool instrumented, codegen::Kernel kernel) {
  std::string out = codegen::frame_prologue("The sdfc scene interpreter: one shader for every scene, read from the scene buffer.");
  out += "\n";
  out += codegen::snippet("interpreter_layout.h");
  out += "// The scene constants, read from the header (codegen/scene_constants.h).\n" + codegen::scene_header_constants() + "\n";
  out += codegen::instrumentation_counters(instrumented);
  for (const char* name : {"material.glsl", "material_mix.glsl", "ops/smooth.glsl", "ops/chamfer.glsl", "ops/stairs.glsl",
                           "ops/columns.glsl", "ops/groove.glsl", "ops/tongue.glsl", "ops/repeat.glsl", "ops/rotate2.glsl",
                           "ops/polar.glsl"})
    out += codegen::snippet(name);
  for (const ir::OpInfo& info : ir::all_ops())
    if (ir::is_primitive(info.op)) out += codegen::snippet(codegen::primitive_snippet(info.op));
  out += codegen::snippet("lighting/scene_light.glsl") + codegen::snippet("interpreter.glsl");
  out += codegen::snippet("interpreter_program.glsl", {{"SDFC_INTERPRET_MATERIAL", false}});
  out += codegen::snippet("interpreter_program.glsl", {{"SDFC_INTERPRET_MATERIAL", true}});
  for (const char* name : {"tolerances.glsl", "relaxation.glsl",
                           "normals/central.glsl", "normals/forward.glsl", "normals/tetrahedral.glsl", "lighting/phong.glsl",
                           "lighting/shadow_offset.glsl", "lighting/hard_shadow.glsl", "lighting/soft_shadow.glsl",
                           "lighting/ambient_occlusion.glsl"})
    out += codegen::snippet(name);
  out += codegen::snippet("lighting/shade.glsl", codegen::SceneFeatures{});
  out += codegen::entry_point(kernel) + "\n";
  return out;
}

InterpreterSpirv interpreter_spirv(bool optimize, bool instrumented, backend::TargetEnv env, codegen::Kernel kernel) {
  static std::mutex mutex;
  // std::map: references stay valid
  static std::map<std::tuple<bool, bool, backend::TargetEnv, codegen::Kernel>, backend::SpirvResult> cache;
  std::lock_guard lock(mutex);
  auto key = std::make_tuple(optimize, instrumented, env, kernel);
  if (auto it = cache.find(key); it != cache.end()) return {it->second, true};
  auto [it, inserted] = cache.emplace(key, backend::glsl_to_spirv(interpreter_glsl(instrumented, kernel), {optimize, env}));
  return {it->second, false};
}

}  // namespace sdfc::interp
