#include "variants.h"

namespace sdfc::bench {
namespace {

Variant compiled(std::string name, bool optimize) {
  return Variant{std::move(name), [optimize](const Scene& scene, bool instrumented) -> std::optional<PreparedShader> {
                   CompileOptions options;
                   options.optimize = optimize;
                   options.instrument_evaluations = instrumented;
                   CompileOutput out = compile_source(scene.name + ".sdf", scene.source, options);
                   PreparedShader shader;
                   shader.ok = out.ok;
                   shader.error = out.ok ? std::string() : out.diagnostics;
                   shader.spirv = std::move(out.spirv);
                   shader.timings = out.timings;
                   return shader;
                 }};
}

}  // namespace

std::vector<std::string> known_variant_ids() {
  // ==== Interpreter hook ====================================================
  // Add "interpret" here and below: its prepare() returns the generic
  // interpreter shader's SPIR-V (compiled once and cached in the lambda),
  // the scene encoded as node records in scene_buffer, and timings = nullopt
  // (or the encoding time in codegen_ms). Everything else (pipeline with the
  // scene binding, timing, table, JSON/CSV, plot) already handles it.
  return {"O0", "O"};
}

std::optional<Variant> make_variant(const std::string& id) {
  if (id == "O0") return compiled("-O0", false);
  if (id == "O") return compiled("-O", true);
  // if (id == "interpret") return interpreter_variant();   // see the hook above
  return std::nullopt;
}

}  // namespace sdfc::bench
