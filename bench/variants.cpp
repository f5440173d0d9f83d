#include "variants.h"

namespace sdfc::bench {
namespace {

// `backend` Interpret: the generic shader is compiled once per process (and
// per instrumentation flag), so a scene's compile time is its IR passes and
// encoding; the first scene also reports the one-time glslang cost.
// Every variant compiles through the library API (<sdfc/sdfc.h>), as an embedder would.
Variant compiled(std::string name, bool optimize, api::Backend backend = api::Backend::Specialized,
                 api::SceneTables scene_tables = api::SceneTables::Preorder, api::SceneGrids scene_grids = api::SceneGrids::Auto) {
  return Variant{std::move(name),
                 [optimize, backend, scene_tables, scene_grids](const Scene& scene, bool instrumented) -> std::optional<PreparedShader> {
                   api::Options options;
                   options.optimize = optimize;
                   options.scene_tables = scene_tables;
                   options.scene_grids = scene_grids;
                   options.count_evaluations = instrumented;
                   options.backend = backend;
                   api::Result out = api::compile_source(scene.source, scene.name + ".sdf", options);
                   PreparedShader shader;
                   shader.ok = out.ok;
                   shader.error = out.ok ? std::string() : out.diagnostics_text;
                   shader.spirv = std::move(out.spirv);
                   shader.scene_buffer = std::move(out.scene_buffer);
                   shader.timings = out.timings;
                   shader.grid_build_ms = out.grid_build_ms;
                   shader.grid_bytes = out.grid_bytes;
                   return shader;
                 }};
}

}  // namespace

std::vector<std::string> known_variant_ids() {
  // "interpret": the common engine approach, one generic shader walking the
  // scene as a flat program (IR at -O0, no skips). "interpret-O": the same
  // shader over the -O IR with its bounding-sphere skips, to separate what
  // the hierarchy buys from what specialization buys.
  // "O-code": -O with every union as straight-line code (no scene table), the
  // measurement behind the table threshold.
  // "O-nearest": tables walked nearer child first (a small stack) instead of
  // in record order, grids off.
  // "O-table": -O with grids off (every large union a scene table); "O-grid":
  // every union a table would hold as a grid: the measurement behind the
  // grid threshold.
  return {"O0", "O", "O-code", "O-nearest", "O-table", "O-grid", "interpret", "interpret-O"};
}

std::optional<Variant> make_variant(const std::string& id) {
  if (id == "O0") return compiled("-O0", false);
  if (id == "O") return compiled("-O", true);
  if (id == "O-code") return compiled("-O code", true, api::Backend::Specialized, api::SceneTables::Off);
  if (id == "O-nearest")
    return compiled("-O nearest", true, api::Backend::Specialized, api::SceneTables::NearestFirst, api::SceneGrids::Off);
  if (id == "O-table") return compiled("-O table", true, api::Backend::Specialized, api::SceneTables::Preorder, api::SceneGrids::Off);
  if (id == "O-grid") return compiled("-O grid", true, api::Backend::Specialized, api::SceneTables::Preorder, api::SceneGrids::Always);
  if (id == "interpret") return compiled("interpret", false, api::Backend::Interpret);
  if (id == "interpret-O") return compiled("interpret-O", true, api::Backend::Interpret);
  return std::nullopt;
}

}  // namespace sdfc::bench
