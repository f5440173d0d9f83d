// Reflection: everything a host needs to dispatch a compiled scene with its
// own Vulkan code and none of sdfc's headers, as JSON (schemas/reflection.schema.json):
// the bindings and their layouts, the workgroup size, the push constants with
// offsets, every live parameter with its slot and range, the materials, the
// camera and the scene's bounds. Derived from shaders/interface.h and the
// compiled module, the sources the shader itself was made from.
#pragma once
#include <nlohmann/json.hpp>
#include <cstddef>
#include <string>
#include <string_view>

#include "driver/compile.h"

namespace sdfc {

inline constexpr int kReflectionVersion = 1;

// What the reflection describes besides the module: the outputs as written.
struct ReflectionFiles {
  std::string shader;   // the .spv's name as written (may be empty: stdout)
  std::string sidecar;  // its .scene, when the shader reads a scene buffer
  std::size_t shader_bytes = 0;
  std::size_t scene_buffer_bytes = 0;  // 0: no scene buffer, no binding 1
};

// `module`: the IR the shader was made from (CompileOutput::module of a successful compile).
std::string reflection_json(const ir::Module& module, const CompileOptions& options, const ReflectionFiles& files);

// Every quality knob by name, as the reflection's "render" object has it: a
// choice by its name, a count as an integer, a number as it is.
nlohmann::json quality_knobs_json(const ir::RenderSettings& settings);

}  // namespace sdfc
