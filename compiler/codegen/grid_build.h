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
//
// Cells are grown by a float margin only (1e-3 of a cell and 64 float
// spacings at the box's reach), for the shader's rounding of the point and
// of the fields: a normal's samples and a shadow ray's start each look up
// their own cell, so no cell needs to cover its neighbours' points.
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
  // Cells go x fastest, then y, then z. A cell of a long list is split into
  // split³ sub-cells (x fastest), each with its own list: the cell's slots.
  // A list is a range of `entries` (indices into `operands`, ascending); an
  // empty cell has one slot, with nothing in it.
  std::vector<std::uint8_t> split;        // per cell: sub-cells per axis (1: not split)
  std::vector<std::uint32_t> first_slot;  // per cell, and one past the last
  std::vector<std::uint32_t> slot_first;  // per slot, and one past the last: into entries
  std::vector<std::uint32_t> entries;
  double build_ms = 0;

  std::size_t cell_count() const { return std::size_t{dims[0]} * dims[1] * dims[2]; }
  std::size_t slot_count() const { return slot_first.size() - 1; }
  std::span<const std::uint32_t> slot(std::size_t s) const {
    return {entries.data() + slot_first[s], entries.data() + slot_first[s + 1]};
  }
  bool is_empty(std::size_t cell) const { return split[cell] == 1 && slot(first_slot[cell]).empty(); }
  bool contains(ir::Vec3 p) const;
  std::size_t cell_of(ir::Vec3 p) const;  // the cell at p, clamped into the box
  std::span<const std::uint32_t> list_at(ir::Vec3 p) const;  // what the shader evaluates at p (in the box)
  std::size_t empty_cells() const;
  std::size_t refined_cells() const;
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
