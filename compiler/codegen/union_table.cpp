// Unions as a scene table walked by a loop (emitter.h, scene_table.h), and
// the code of a table's (or a grid's) leaf.
#include "codegen/emitter.h"

#include <fmt/format.h>

#include "analysis/bounds.h"
#include "codegen/glsl_literals.h"
#include "codegen/point_expressions.h"
#include "codegen/primitive_calls.h"
#include "ir/node_fields.h"

namespace sdfc::codegen::emit {

LeafCode Emitter::table_leaf(ir::NodeId id) {
  Emitter leaf(m_, false, no_description(), material_name_);
  leaf.instrument_ = instrument_;
  leaf.early_outs_ = early_outs_;
  leaf.spheres_ = spheres_;
  leaf.floors_ = floors_;
  union_leaves(id);  // allocates the counts, which the leaf's emitter then shares
  leaf.leaves_ = leaves_;
  leaf.in_table_ = true;
  leaf.in_part_ = true;  // a template is one function: no part functions inside it
  TableCapture capture;
  Value v = leaf.node(id, "p");
  snippets.insert(leaf.snippets.begin(), leaf.snippets.end());
  return {std::move(leaf.body_), v.distance, std::move(capture.values)};
}

std::optional<Value> Emitter::table_union(ir::NodeId root, const std::string& p, const std::function<bool(ir::NodeId)>& kept_out,
                                 const std::vector<ir::NodeId>& kept, const std::string& comment) {
  const SceneTable::Range& range = table_->add_union(root, [this](ir::NodeId leaf) { return table_leaf(leaf); }, kept_out);
  if (!track_) {
    Running acc{define("float", "d", "1e30", comment), ""};
    line(fmt::format("table_union({}, {}, {}u, {}u);", p, acc.distance, range.first, range.end));
    for (ir::NodeId leaf : kept) join_union(leaf, p, acc, comment);
    return Value{acc.distance, ""};
  }
  if (!range.single_materials) return std::nullopt;  // a leaf of several materials
  table_material_walk_ = true;
  std::string d = define("float", "d", "1e30", comment);
  std::string m = define("uint", "m", "0u");
  line(fmt::format("table_union_material({}, {}, {}, {}u, {}u);", p, d, m, range.first, range.end));
  Running acc{d, define("Material", "m", fmt::format("table_material({})", m))};
  for (ir::NodeId leaf : kept) join_union(leaf, p, acc, comment);
  return Value{acc.distance, acc.material};
}

}  // namespace sdfc::codegen::emit
