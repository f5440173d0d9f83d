// Large unions as a compile-time grid (codegen/grid_build.h) in the scene
// buffer, beside the scene table. Each evaluation finds its cell and
// evaluates that cell's operands, one shape template at a time, plus the
// operands kept out of the grid; primary rays, shadow rays and normals all
// call the same function.
//
// Layout, in 32-bit words from the grid's first word G (every offset below is
// relative to G, so the data does not depend on where it lands):
//   cells    one word per cell (x fastest): 0 for an empty cell, else the
//            offset of its list
//   a list   [runs] [template << 16 | count] × runs, then the entries, 16-bit
//            record numbers two to a word (low half first), sorted by
//            template, so the loop over a cell calls one template per run
//            and branches once per run, not per entry
//   records  per template, its operands' records back to back: the leaf's
//            numbers (as the table's templates read them), then its material
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "codegen/grid_build.h"
#include "codegen/scene_table.h"
#include "ir/ir.h"

namespace sdfc::codegen {

// Whether large unions become grids (-O). Auto: above the measured crossover
// (kGridAbove in sdf_emitter.cpp); Always: every union of more than 16
// operands (to measure that crossover); Off: scene tables as before.
enum class GridChoice { Off, Auto, Always };

// What the grids of one shader cost (`--emit grid`, the benchmark's columns).
struct GridSummary {
  std::string report;    // per grid: cells, list lengths, memory, build time
  double build_ms = 0;   // every grid's build_union_grid, together
  std::size_t bytes = 0; // the grids' part of the scene buffer
};

class SceneGrids {
 public:
  SceneGrids(const ir::Module& module, const std::vector<analysis::BoundingSphere>& spheres)
      : m_(module), spheres_(spheres) {}

  struct Grid {
    std::uint32_t index = 0;                  // its functions are grid_union_<index>()
    std::vector<ir::NodeId> inline_operands;  // the caller joins these as code
    bool single_materials = true;             // every gridded operand has one material
  };

  // The grid of the union at `root` over `operands` (its non-union leaves the
  // caller does not keep as code), built once per root; nullptr when a grid
  // is no use there (grid_build.h): the caller keeps its scene table.
  const Grid* add_union(ir::NodeId root, std::span<const ir::NodeId> operands,
                        const std::function<LeafCode(ir::NodeId)>& leaf_code);

  // The grid built for `root`, if any.
  const Grid* grid_of(ir::NodeId root) const {
    auto it = by_root_.find(root.index);
    return it == by_root_.end() || it->second < 0 ? nullptr : &grids_[it->second].grid;
  }
  bool empty() const { return grids_.empty(); }
  // The functions, reading the buffer from word `base` (after the scene table).
  std::string glsl(std::uint32_t base, bool material_walk) const;
  // The words to place at `base`, as the floats of the scene buffer (bit for bit).
  std::vector<float> data() const;
  GridSummary summary() const;

 private:
  struct TemplateUse {
    int id = 0;                 // into templates_
    std::uint32_t records = 0;  // offset of its first record (words from G)
    std::uint32_t stride = 0;   // words per record: the numbers, then the material
    std::uint32_t count = 0;
  };
  struct Built {
    Grid grid;
    UnionGrid cells;
    std::uint32_t first_word = 0;   // G, within data()
    std::vector<std::uint32_t> words;
    std::vector<TemplateUse> templates;
  };
  std::string function(const Built& b, std::uint32_t base, bool with_material) const;

  const ir::Module& m_;
  const std::vector<analysis::BoundingSphere>& spheres_;
  std::vector<double> lipschitz_;               // per node, live values at their extremes; made by the first grid
  std::vector<Built> grids_;
  std::map<std::uint32_t, int> by_root_;        // root node index → grids_ index, -1: no grid
  std::map<std::string, int> template_ids_;     // template text → id, in first-seen order
  std::vector<std::string> templates_;
  std::uint32_t words_ = 0;                     // data() size so far
};

}  // namespace sdfc::codegen
