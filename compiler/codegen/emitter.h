// The code generator's emitter of the scene's function (sdf_emitter.h is its
// entry point): one GLSL local per node evaluation, written by the node code
// in sdf_emitter.cpp, and a union tree in one of three ways:
//   union_running_min.cpp  a running minimum whose operands join only when
//                          their bounding sphere may beat it (early-outs),
//                          split into part functions when large;
//   union_table.cpp        a scene table walked by a loop (scene_table.h);
//   union_grid.cpp         a grid of cells, each with its operands (scene_grid.h).
// Internal to codegen/.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "analysis/bounds.h"
#include "codegen/glsl_literals.h"
#include "codegen/point_expressions.h"
#include "codegen/scene_grid.h"
#include "codegen/scene_table.h"
#include "codegen/sdf_emitter.h"
#include "ir/ir.h"

namespace sdfc::codegen::emit {

struct Value {
  std::string distance;
  std::string material;  // a GLSL expression of type Material; empty when not tracked
};

class Emitter {
 public:
  Emitter(const ir::Module& m, bool track_materials, const std::function<std::string(ir::NodeId)>& describe,
          const std::function<std::string(std::uint32_t)>& material_name)
      : m_(m), track_(track_materials), describe_(describe), material_name_(material_name) {}

  // The scene's function, after the part functions it calls.
  std::string function(const char* name, bool return_material);

  std::set<std::string> snippets;
  void instrument() { instrument_ = true; }
  void early_outs(std::shared_ptr<const std::vector<analysis::BoundingSphere>> spheres,
                  std::shared_ptr<const std::vector<double>> floors) {
    early_outs_ = true;
    spheres_ = std::move(spheres);
    floors_ = std::move(floors);
  }
  // Large unions go to `table` (scene_table.h) instead of straight-line code,
  // and the largest to `grids` (scene_grid.h) as `choice` says.
  void use_table(SceneTable* table) { table_ = table; }
  void use_grids(SceneGrids* grids, GridChoice choice) {
    grids_ = grids;
    grid_choice_ = choice;
  }
  // Whether some union's material came from the table's or a grid's material walk.
  bool used_table_material_walk() const { return table_material_walk_; }
  bool used_grid_material_walk() const { return grid_material_walk_; }

  // A table leaf's code: the node at point "p", every number read from the
  // record (TableCapture), no comments, so equal shapes give equal text.
  LeafCode table_leaf(ir::NodeId id);

 private:
  // ---- Node code (sdf_emitter.cpp)
  // A node under a different point variable is a different evaluation.
  Value node(ir::NodeId id, const std::string& p);
  Value compute(ir::NodeId id, const std::string& p);
  // A binary op whose material is one operand's: `choose_a` true picks a's.
  Value select(const ir::Node& n, const std::string& p, std::string_view combine, std::string_view choose_a);
  // Groove and tongue: the second operand only shapes the first, whose material stays.
  Value shaped_by_second(const ir::Node& n, const std::string& p, std::string_view combine);
  // A smooth binary op: materials mix with the same weight as the distances.
  Value smooth(const ir::Node& n, const std::string& p, std::string_view combine, std::string_view weight_of_a);
  // A unary op on the child's distance; {d} is the child's distance.
  Value distance_op(const ir::Node& n, const std::string& p, const std::string& pattern);
  // A unary op that moves the point: the child is evaluated at `q`.
  Value domain_op(const ir::Node& n, const std::string& q_expr);
  // Twist and bend: the child at the rotated point, guarded by its bounding
  // sphere (analysis::distortion_guard_radius) so the field stays bounded.
  Value rotate_plane(const ir::Node& n, const std::string& p, const char* plane, const std::string& angle);
  Value transform(const ir::Node& n, const std::string& p);

  // ---- Unions as a running minimum with early-outs (union_running_min.cpp)
  struct Running {
    std::string distance, material;  // mutable locals; empty until the first operand
  };
  // A tree of unions as a running minimum (distance, and material) that each
  // operand only joins when its bounding sphere is nearer than the minimum so
  // far: the rest of that subtree cannot win, so its code is skipped. With the
  // union-bvh pass the tree is a sphere hierarchy and most of it is skipped.
  // A large tree goes to a grid or a table instead, when one is of use.
  Value union_with_early_outs(ir::NodeId root, const std::string& p);
  void join_union(ir::NodeId id, const std::string& p, Running& acc, const std::string& comment);
  // Emits the union subtree `id` as `void NAME_partK(vec3 p, inout float d[, inout Material m])`
  // joining into the running minimum, and calls it with the current point.
  void call_part(ir::NodeId id, const std::string& p, Running& acc, const std::string& comment);
  void open_guard(const analysis::BoundingSphere& s, double floor, const std::string& p, const std::string& best);
  void close_guard();
  // Operands of the union tree rooted at `id` (1 for any other node).
  int union_leaves(ir::NodeId id);
  // Whether the subtree at `id` holds a union of more than kTableAbove operands.
  bool holds_large_union(ir::NodeId id);
  // The operands of the union tree at `root` that `wanted` picks, in order.
  void collect_operands(ir::NodeId id, const std::function<bool(ir::NodeId)>& wanted, std::vector<ir::NodeId>& out);

  // A guarded union subtree of at most this many operands becomes a function
  // of its own. glslang, spirv-opt and spirv-val all grow faster than linearly
  // with the size of one function (grid1024 in one function: 9.3 s); in parts
  // of this size they stay near-linear. The GPU driver inlines them again.
  static constexpr int kLeavesPerPart = 16;
  // Unions of up to this many operands stay in one function: easier to read.
  static constexpr int kSplitAbove = 64;
  // Unions of more operands become a scene table (scene_table.h). Measured on
  // the H100 at 1920x1080 (bench/results/nvidia-h100): grid64's 65 operands
  // ran 1.58 ms as code, 2.45 ms as a table; grid256's 257, 11.3 ms as code,
  // 4.3 ms as a table.
  static constexpr int kTableAbove = 128;
  // Unions of more operands become a grid (scene_grid.h) instead of a table.
  // Measured on lavapipe (bench/results/lavapipe-grids, 256x144): code beat a
  // grid up to grid100's 101 operands (54 ms against 96), a grid beat the
  // table from grid256's 257 (96 ms against 658; grid1024 135 against 1036).
  // The GPU's crossover is the measurement still owed (lavapipe times
  // branches badly); until then the grid takes over the table's range.
  static constexpr int kGridAbove = 128;
  // GridChoice::Always: every union of more operands (the bench's O-grid,
  // which measures the crossover with code and tables).
  static constexpr int kAlwaysGridAbove = 16;

  // ---- Unions as a scene table (union_table.cpp)
  // The union at `root` as a scene table walk, then the operands `kept` as
  // code. nullopt when its material cannot come from the table.
  std::optional<Value> table_union(ir::NodeId root, const std::string& p, const std::function<bool(ir::NodeId)>& kept_out,
                                   const std::vector<ir::NodeId>& kept, const std::string& comment);

  // ---- Unions as a grid (union_grid.cpp)
  // The union at `root` as a grid (scene_grid.h): its cell's operands, then
  // those the grid keeps inline and those `kept` as code. nullopt when no
  // grid is of use there, or when its material cannot come from the grid.
  std::optional<Value> grid_union(ir::NodeId root, const std::string& p, const std::function<bool(ir::NodeId)>& kept_out,
                                  const std::vector<ir::NodeId>& kept, const std::string& comment);

  // ---- Output
  void line(const std::string& text) { body_ += fmt::format("  {}{}\n", indent_, text); }
  std::string define(const char* type, const char* prefix, const std::string& expr, const std::string& comment = "");
  // params[i] as GLSL: a literal, or the live parameter times its factor.
  static std::string value(const ir::Node& n, int i) { return param_text(n, i); }
  static std::string substitute(std::string_view pattern, const std::string& a, const std::string& b) {
    return fmt::format(fmt::runtime(pattern), fmt::arg("a", a), fmt::arg("b", b));
  }
  static const std::function<std::string(ir::NodeId)>& no_description() {
    static const std::function<std::string(ir::NodeId)> none = [](ir::NodeId) { return std::string(); };
    return none;
  }

  const ir::Module& m_;
  bool track_;
  const std::function<std::string(ir::NodeId)>& describe_;
  const std::function<std::string(std::uint32_t)>& material_name_;
  bool instrument_ = false;
  bool early_outs_ = false;
  std::shared_ptr<const std::vector<analysis::BoundingSphere>> spheres_;  // per node, for the union early-outs
  std::shared_ptr<const std::vector<double>> floors_;                     // analysis::sphere_value_floors
  SceneTable* table_ = nullptr;
  bool in_table_ = false;            // emitting a table leaf: no tables inside
  SceneGrids* grids_ = nullptr;
  GridChoice grid_choice_ = GridChoice::Off;
  bool table_material_walk_ = false;  // a union's material came from table_union_material()
  bool grid_material_walk_ = false;   // ... or from grid_union_material_K()
  std::vector<std::map<std::pair<std::uint32_t, std::string>, Value>> saved_memo_;
  std::string indent_;
  std::map<std::pair<std::uint32_t, std::string>, Value> memo_;
  std::string body_;
  std::string comment_;  // the current node's origin, taken before operands overwrite it
  int counter_ = 0;
  std::string name_;                 // the scene function's name, the parts' prefix
  std::string parts_;                // finished part functions, callees before callers
  bool in_part_ = false;             // parts do not nest: their size is already bounded
  bool split_ = false;               // inside a union big enough to be split into parts
  int part_counter_ = 0;
  // union_leaves() per node index, 0 = not yet counted; shared with the table
  // leaves' emitters (one per leaf), so counting stays linear in the module.
  std::shared_ptr<std::vector<int>> leaves_;
  std::vector<std::int8_t> large_union_;  // holds_large_union() per node index, -1 = not yet known
};

}  // namespace sdfc::codegen::emit
