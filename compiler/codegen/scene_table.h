// Large unions as data. A union of more than a few dozen operands becomes
// records in a storage buffer (the bounding-sphere hierarchy of the union-bvh
// pass, flattened in pre-order with skip indices) walked by one loop; each
// operand's code is a template shared by every operand of the same shape,
// reading its numbers from its record.
//
// Why (H100, 1920x1080, bench/results/nvidia-h100): as straight-line code the
// 1025-object grid is a 1.5 MB shader that ran 60 ms a frame, 210x the
// 17-object grid while evaluating about as many primitives per pixel (the
// code outgrows the instruction caches); its pipeline took 42 s to build and
// it took 2.9 s to compile. As a table: 8.6 ms, 0.13 s, 30 ms, and 24 KB of
// SPIR-V: the shader's size depends on the shapes, not on their number. Below
// the threshold (sdf_emitter.cpp) straight-line code with literal constants is
// faster (65 objects: 1.58 ms as code, 2.45 ms as a table) and stays.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "analysis/bounds.h"
#include "ir/ir.h"

namespace sdfc::codegen {

// How the table's hierarchy is walked.
enum class TableWalk {
  Off,           // no tables: every union is straight-line code
  Preorder,      // records in order, skipping subtrees whose sphere cannot win (stackless)
  NearestFirst,  // the nearer child first, the other on a small stack: d shrinks sooner, more is skipped
};

// A record: 8 floats of header, then the leaf's values (none for an inner node),
// padded to a multiple of 4 so that every header is two aligned vec4 loads.
//   [0..3] bounding sphere centre and radius (kUnboundedRadius: always entered)
//   [4]    index of the record after this subtree (skip)
//   [5]    template of a leaf, -1 for an inner union node
//   [6]    the leaf's material, -1 when it has several
//   [7]    an inner node's second child (its first is the next record)
// Indices are stored as floats: exact below 2^24 floats (a 64 MiB table).
constexpr std::uint32_t kTableRecordHeader = 8;
constexpr float kUnboundedRadius = 1e30f;

// One leaf's distance code, emitted with a TableCapture: `body` and
// `distance` read `scene_table[base + n]` for values[n].
struct LeafCode {
  std::string body;      // statements, two-space indented
  std::string distance;  // expression of the leaf's distance
  std::vector<float> values;
};

// The one material of the shape at `id`, or -1 when it has several.
int single_material(const ir::Module& m, ir::NodeId id);

// The buffer's views, declared once for the scene table and the grids:
// scene_table[] (floats), scene_records[] (vec4) and scene_words[] (uint).
std::string scene_buffer_views();

// Material table_material(uint m): material_name(i) for i < materials.
std::string material_by_index(std::size_t materials, const std::function<std::string(std::uint32_t)>& material_name);

class SceneTable {
 public:
  SceneTable(const ir::Module& module, const std::vector<analysis::BoundingSphere>& spheres)
      : m_(module), spheres_(spheres) {}

  struct Range {
    std::uint32_t first = 0, end = 0;  // the union's records, [first, end)
    bool single_materials = true;      // every leaf has one material: a material walk is possible
  };

  // The records of the union tree at `root` (appended once; later calls
  // return the same range), without the operands `kept_out` says stay code
  // (the caller joins those itself); at least one operand must go in.
  const Range& add_union(ir::NodeId root, const std::function<LeafCode(ir::NodeId)>& leaf_code,
                         const std::function<bool(ir::NodeId)>& kept_out);

  bool empty() const { return data_.empty(); }
  const std::vector<float>& data() const { return data_; }

  // The templates, table_leaf() and table_union(); with `material_walk`
  // also table_union_material().
  std::string glsl(TableWalk walk, bool material_walk) const;

 private:
  void add(ir::NodeId id, const std::function<LeafCode(ir::NodeId)>& leaf_code, const std::function<bool(ir::NodeId)>& kept_out,
           Range& range, int depth);
  // Whether nothing of the union tree at `id` goes in the table.
  bool all_kept_out(ir::NodeId id, const std::function<bool(ir::NodeId)>& kept_out) const;

  const ir::Module& m_;
  const std::vector<analysis::BoundingSphere>& spheres_;
  std::vector<float> data_;
  std::map<std::uint32_t, Range> ranges_;      // by root node index
  std::map<std::string, int> template_ids_;    // template text → id, ids in first-seen order
  std::vector<std::string> templates_;         // by id
  int max_depth_ = 0;                          // of inner nodes, for the nearest-first walk's stack
};

}  // namespace sdfc::codegen
