// A compile-time grid over a large union's operands (Barbier et al.,
// "Lipschitz Pruning", 2025; Keeter's per-tile tapes): per cell, only the
// operands that can be the nearest anywhere in the cell. The march then
// evaluates a short list per step instead of walking the whole union's
// hierarchy from its root. The scene is known when the shader is made (live
// values have declared ranges), so the grid is built once, here, and holds
// for every value a parameter can take.
//
// The rule. For operand i over a cell, lb_i ≤ field_i ≤ ub_i everywhere in
// it. Operand i stays in the cell's list when lb_i ≤ min_j ub_j (+ a float
// margin): a dropped operand is above some kept one everywhere in the cell, so
// the list's minimum EQUALS the whole union's field there, and a march step,
// a normal's samples or a shadow ray may cross cells freely. Bounds:
//   evaluated  field_i(centre) ± L_i·h (h: the cell's half diagonal, L_i the
//              operand's Lipschitz bound), with the CPU reference, for
//              operands without live values;
//   sphere     field_i ≥ (distance to its bounding sphere) − slack_i, where
//              the operand's operators allow it (sphere_slack below); the
//              sphere holds over every live value's range.
// An empty cell, one no operand's sphere comes within `clearance` of, keeps
// no list: its field is the lower bound clearance + (distance to the cell's
// boundary), a safe step that is not the field (see UnionGrid::clearance).
// Outside the grid's box, the distance to the box plus its margin stands in.
// Operands with neither bound (unbounded, an infinite Lipschitz bound, live
// without a sphere bound) stay out of the grid, evaluated everywhere. No list
// is ever truncated.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "analysis/bounds.h"
#include "ir/ir.h"

namespace sdfc::codegen {

struct GridOperand {
  ir::NodeId id;
  analysis::BoundingSphere sphere;
  double lipschitz = 1;
  // The field is at least (distance to the sphere) − sphere_slack everywhere;
  // infinity when the operators give no such bound.
  double sphere_slack = 0;
  bool evaluable = false;  // no live value below it: the reference evaluates it
};

struct UnionGrid {
  ir::Vec3 lo;                          // the box's lowest corner
  double cell = 0;                      // edge of the cubic cells
  std::array<std::uint32_t, 3> dims{};  // cells along x, y, z
  // The box reaches this far beyond every operand's sphere: outside it, the
  // distance to the box + margin is a lower bound of every operand's distance.
  double margin = 0;
  // Every operand's sphere is at least this far from an empty cell. Far
  // enough (as the margin) that a bound instead of the field changes no
  // pixel: ambient occlusion samples never reach an empty cell or the
  // outside. (Soft shadows read the field farther out: no grid for them.)
  double clearance = 0;
  std::vector<GridOperand> operands;        // in the grid, in the union's order
  std::vector<ir::NodeId> inline_operands;  // evaluated everywhere, in the union's order
  // The cells' lists (x fastest, then y, then z) as ranges of `entries`
  // (indices into `operands`, ascending); an empty cell's range is empty.
  std::vector<std::uint32_t> cell_first;  // cell_count() + 1
  std::vector<std::uint32_t> entries;
  double build_ms = 0;

  std::size_t cell_count() const { return std::size_t{dims[0]} * dims[1] * dims[2]; }
  std::span<const std::uint32_t> list(std::size_t cell) const {
    return {entries.data() + cell_first[cell], entries.data() + cell_first[cell + 1]};
  }
  bool contains(ir::Vec3 p) const;
  std::size_t cell_of(ir::Vec3 p) const;  // the cell at p, clamped into the box
  std::size_t empty_cells() const;
  std::size_t longest_list() const;
};

// Which of `operands` (a union's, in order) can go in a grid, with their bounds.
// `lipschitz` is per node, for every live value at its extremes.
struct GridCandidates {
  std::vector<GridOperand> gridded;
  std::vector<ir::NodeId> kept_inline;
};
GridCandidates classify_grid_operands(const ir::Module& m, std::span<const ir::NodeId> operands,
                                      const std::vector<analysis::BoundingSphere>& spheres,
                                      const std::vector<double>& lipschitz);

// The grid over `candidates.gridded`; nullopt when a grid is no use: fewer
// than two operands in it, cells too small for 32-bit coordinates there, or
// soft shadows (see UnionGrid::clearance).
std::optional<UnionGrid> build_union_grid(const ir::Module& m, GridCandidates candidates);

}  // namespace sdfc::codegen
