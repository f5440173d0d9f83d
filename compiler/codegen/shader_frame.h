// The frame both back ends put around a scene: the version and extensions,
// the host interface, the instrumentation counters, the building blocks
// spliced from shaders/, and the entry point (the march or the field probe).
// The specialized shader (codegen/glsl_codegen.cpp) and the interpreter's
// generic one (backend/interpreter/interpreter_shader.cpp) are both written
// through these, so their frames cannot drift apart.
#pragma once
#include <string>
#include <initializer_list>
#include <string_view>
#include <utility>

#include "codegen/glsl_codegen.h"

namespace sdfc::codegen {

// "#version 450", the extensions (with `half_distance`, half precision's and
// SDFC_HALF_DISTANCE), a comment line saying what the shader is, then interface.h.
std::string frame_prologue(std::string_view what, bool half_distance = false);
// With `instrumented`, SDFC_INSTRUMENTED and the per-pixel counters; else "".
std::string instrumentation_counters(bool instrumented);
// One building block from shaders/ ("lighting/phong.glsl"), and a blank line.
std::string snippet(std::string_view name);

// What a scene has that a shared block's `#ifdef SDFC_LIGHTS` (shadows,
// ambient occlusion) sections are for: the specialized shader keeps only
// the sections of its scene, so its text holds only the code the scene uses;
// the interpreter, which reads the scene at run time, keeps them all.
struct SceneFeatures {
  bool lights = true, shadows = true, ambient_occlusion = true;
};
// snippet(name) with those sections resolved; any other preprocessor line
// (SDFC_HALF_DISTANCE, SDFC_INSTRUMENTED) is left as it is.
std::string snippet(std::string_view name, const SceneFeatures& features);
// The same for any macros: each `#ifdef NAME` section (and its `#else`) of a
// name in `defined` is kept or dropped as its value says.
std::string snippet(std::string_view name, std::initializer_list<std::pair<std::string_view, bool>> defined);
// The entry point: march.glsl for a picture, probe.glsl for the field probe.
std::string entry_point(Kernel kernel);

}  // namespace sdfc::codegen
