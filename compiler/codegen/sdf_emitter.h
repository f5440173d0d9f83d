// Emits the scene's SDF as straight-line GLSL: one local per node evaluation,
// literal constants, no loops and no data lookups.
#pragma once
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "codegen/scene_grid.h"
#include "codegen/scene_table.h"
#include "ir/ir.h"

namespace sdfc::codegen {

struct SdfFunctions {
  std::string distance;  // float scene_distance(vec3 p)
  // Material scene_material(vec3 p): the material at p by the operators'
  // selection and blending rules; empty for a one-material scene.
  std::string material;
  // shaders/ files the functions call, ordered so splicing is deterministic.
  std::set<std::string> snippets;
  // Large unions as data (scene_table.h, scene_grid.h): the GLSL that walks
  // them, placed after the snippets and before the functions, and the
  // buffer's contents at kSceneBinding (the table's records, then the
  // grids'). Both empty without large unions.
  std::string table;
  std::vector<float> table_data;
  GridSummary grids;  // empty without grids
};

struct SdfOptions {
  bool instrument = false;   // count primitive evaluations (benchmarks)
  bool early_outs = false;   // skip union operands whose bounding sphere cannot win
  TableWalk tables = TableWalk::Preorder;  // with early_outs: large unions as a scene table
  GridChoice grids = GridChoice::Auto;     // with tables: the largest unions as grids instead
};

// `describe` turns a node origin into a short comment ("line 4"), or "".
// `material_name(i)` is the GLSL constant holding material i.
SdfFunctions emit_sdf_functions(const ir::Module& module, const std::function<std::string(ir::NodeId)>& describe,
                                const std::function<std::string(std::uint32_t)>& material_name, const SdfOptions& options);

}  // namespace sdfc::codegen
