#include "codegen/shader_frame.h"

#include <fmt/format.h>

#include "embedded_files.h"

namespace sdfc::codegen {

std::string frame_prologue(std::string_view what, bool half_distance) {
  std::string out = "#version 450\n#extension GL_EXT_control_flow_attributes : require\n";
  if (half_distance) out += "#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require\n#define SDFC_HALF_DISTANCE 1\n";
  out += fmt::format("// {}\n\n", what);
  out += embedded::file("interface.h");
  return out;
}

std::string instrumentation_counters(bool instrumented) {
  if (!instrumented) return "";
  return "// Instrumented build: every primitive evaluation and bounding-sphere test is counted.\n"
         "#define SDFC_INSTRUMENTED 1\nuint g_primitive_evaluations = 0u;\nuint g_bound_tests = 0u;\n\n";
}

std::string snippet(std::string_view name) { return std::string(embedded::file(name)) + "\n"; }

std::string entry_point(Kernel kernel) { return std::string(embedded::file(kernel == Kernel::FieldProbe ? "probe.glsl" : "march.glsl")); }

}  // namespace sdfc::codegen
