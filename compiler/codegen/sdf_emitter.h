// Emits the scene's SDF as straight-line GLSL: one local per node evaluation,
// literal constants, no loops and no data lookups.
#pragma once
#include <functional>
#include <set>
#include <string>

#include "ir/ir.h"

namespace sdfc::codegen {

struct SdfFunctions {
  std::string distance;     // float scene_distance(vec3 p)
  std::string material_id;  // uint scene_material_id(vec3 p); empty for one-material scenes
  std::set<ir::Op> primitives_used;  // ordered: snippets are spliced deterministically
};

// `describe` turns a node origin into a short comment ("line 4"), or "".
SdfFunctions emit_sdf_functions(const ir::Module& module, const std::function<std::string(ir::NodeId)>& describe);

}  // namespace sdfc::codegen
