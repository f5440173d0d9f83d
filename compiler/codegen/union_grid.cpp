// Unions as a grid of cells, each with its operands (emitter.h, scene_grid.h).
#include "codegen/emitter.h"

#include <fmt/format.h>

#include "analysis/bounds.h"
#include "codegen/glsl_literals.h"
#include "codegen/point_expressions.h"
#include "codegen/primitive_calls.h"
#include "ir/node_fields.h"

namespace sdfc::codegen::emit {

std::optional<Value> Emitter::grid_union(ir::NodeId root, const std::string& p, const std::function<bool(ir::NodeId)>& kept_out,
                                const std::vector<ir::NodeId>& kept, const std::string& comment) {
  std::vector<ir::NodeId> operands;
  collect_operands(root, [&](ir::NodeId leaf) { return !kept_out(leaf); }, operands);
  const SceneGrids::Grid* grid = grids_->add_union(root, operands, [this](ir::NodeId leaf) { return table_leaf(leaf); });
  if (!grid || (track_ && !grid->single_materials)) return std::nullopt;
  std::vector<ir::NodeId> joined = grid->inline_operands;
  joined.insert(joined.end(), kept.begin(), kept.end());
  if (!track_) {
    Running acc{define("float", "d", "1e30", comment), ""};
    line(fmt::format("grid_union_{}({}, {});", grid->index, p, acc.distance));
    for (ir::NodeId leaf : joined) join_union(leaf, p, acc, comment);
    return Value{acc.distance, ""};
  }
  grid_material_walk_ = true;
  std::string d = define("float", "d", "1e30", comment);
  std::string m = define("uint", "m", "0u");
  line(fmt::format("grid_union_material_{}({}, {}, {});", grid->index, p, d, m));
  Running acc{d, define("Material", "m", fmt::format("table_material({})", m))};
  for (ir::NodeId leaf : joined) join_union(leaf, p, acc, comment);
  return Value{acc.distance, acc.material};
}

}  // namespace sdfc::codegen::emit
