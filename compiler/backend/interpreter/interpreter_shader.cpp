#include "backend/interpreter/interpreter_shader.h"

#include <map>
#include <tuple>
#include <mutex>
#include <utility>

#include "codegen/primitive_calls.h"
#include "embedded_files.h"
#include "ir/op_info.h"

namespace sdfc::interp {

std::string interpreter_glsl(bool instrumented, codegen::Kernel kernel) {
  std::string out = "#version 450\n#extension GL_EXT_control_flow_attributes : require\n// The sdfc scene interpreter: one shader for every scene, read from the scene buffer.\n\n";
  out += embedded::file("interface.h");
  out += "\n";
  out += embedded::file("interpreter_layout.h");
  out += "\n";
  if (instrumented)
    out += "// Instrumented build: every primitive evaluation and bounding-sphere test is counted.\n"
           "#define SDFC_INSTRUMENTED 1\nuint g_primitive_evaluations = 0u;\nuint g_bound_tests = 0u;\n\n";
  for (const char* snippet : {"material.glsl", "material_mix.glsl", "ops/smooth.glsl", "ops/chamfer.glsl", "ops/stairs.glsl",
                              "ops/columns.glsl", "ops/groove.glsl", "ops/tongue.glsl", "ops/repeat.glsl", "ops/rotate2.glsl",
                              "ops/polar.glsl"})
    out += std::string(embedded::file(snippet)) + "\n";
  for (const ir::OpInfo& info : ir::all_ops())
    if (ir::is_primitive(info.op)) out += std::string(embedded::file(codegen::primitive_snippet(info.op))) + "\n";
  for (const char* snippet : {"interpreter.glsl", "tolerances.glsl", "relaxation.glsl", "normals/central.glsl", "normals/forward.glsl",
                              "normals/tetrahedral.glsl", "lighting/phong.glsl", "lighting/hard_shadow.glsl",
                              "lighting/soft_shadow.glsl", "lighting/ambient_occlusion.glsl"})
    out += std::string(embedded::file(snippet)) + "\n";
  out += std::string(embedded::file(kernel == codegen::Kernel::FieldProbe ? "probe.glsl" : "march.glsl")) + "\n";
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
