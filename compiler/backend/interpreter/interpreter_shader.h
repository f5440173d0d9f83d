// The interpreter's generic compute shader: the same for every scene, which
// it reads from the scene buffer (scene_encoding.h). Assembled from
// shaders/interpreter.glsl and the building blocks the specialized shader
// uses (primitives, operators, Phong, hard shadows, the march).
#pragma once
#include <string>

#include "backend/spirv_backend.h"
#include "codegen/glsl_codegen.h"

namespace sdfc::interp {

// `instrumented`: count primitive evaluations (interface.h) like an
// instrumented specialized build.
// `kernel`: render an image, or probe the field at given points (shaders/probe.glsl).
std::string interpreter_glsl(bool instrumented, codegen::Kernel kernel = codegen::Kernel::Render);

struct InterpreterSpirv {
  const backend::SpirvResult& result;  // lives as long as the process
  bool cached;                         // compiled by an earlier call
};

// Compiled on first use for each combination of the flags and kept for the
// process, so that only the first scene pays for glslang. Thread-safe.
InterpreterSpirv interpreter_spirv(bool optimize, bool instrumented = false,
                                   backend::TargetEnv env = backend::kDefaultTargetEnv,
                                   codegen::Kernel kernel = codegen::Kernel::Render);

}  // namespace sdfc::interp
