// Emits the scene's SDF as straight-line GLSL: one local per node evaluation,
// literal constants, no loops and no data lookups.
#pragma once
#include <functional>
#include <set>
#include <string>

#include "ir/ir.h"

namespace sdfc::codegen {

struct SdfFunctions {
  std::string distance;  // float scene_distance(vec3 p)
  // Material scene_material(vec3 p): the material at p by the operators'
  // selection and blending rules; empty for a one-material scene.
  std::string material;
  // shaders/ files the functions call, ordered so splicing is deterministic.
  std::set<std::string> snippets;
};

struct SdfOptions {
  bool instrument = false;   // count primitive evaluations (benchmarks)
  bool early_outs = false;   // skip union operands whose bounding sphere cannot win
};

// `describe` turns a node origin into a short comment ("line 4"), or "".
// `material_name(i)` is the GLSL constant holding material i.
SdfFunctions emit_sdf_functions(const ir::Module& module, const std::function<std::string(ir::NodeId)>& describe,
                                const std::function<std::string(std::uint32_t)>& material_name, const SdfOptions& options);

}  // namespace sdfc::codegen
