#include "codegen/scene_grid.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/lipschitz.h"
#include "codegen/glsl_literals.h"

namespace sdfc::codegen {

namespace {

constexpr std::uint32_t kMaxRecordNumber = 0xFFFF;  // entries are 16-bit
// A cell word with this bit holds (split − 1) << 29 and the offset of its
// split³ sub-cells' words.
constexpr std::uint32_t kSplitCell = 0x80000000u;
constexpr std::size_t kMaxGridWords = std::size_t{1} << 26;  // 256 MiB: far past any grid kMaxCells allows

}  // namespace

const SceneGrids::Grid* SceneGrids::add_union(ir::NodeId root, std::span<const ir::NodeId> operands,
                                              const std::function<LeafCode(ir::NodeId)>& leaf_code) {
  if (auto it = by_root_.find(root.index); it != by_root_.end()) return it->second < 0 ? nullptr : &grids_[it->second].grid;
  if (lipschitz_.empty()) lipschitz_ = analysis::lipschitz_bounds(ir::bind_at_extremes(m_)).bound;
  std::optional<UnionGrid> cells = build_union_grid(m_, classify_grid_operands(m_, operands, spheres_, lipschitz_));
  if (!cells) {
    by_root_.emplace(root.index, -1);
    return nullptr;
  }
  Built b;
  b.grid.index = static_cast<std::uint32_t>(grids_.size());
  b.grid.inline_operands = cells->inline_operands;
  b.first_word = words_;

  // Each operand's template and record number within it; templates in first-seen order.
  struct Placed {
    std::size_t use = 0;  // into b.templates
    std::uint32_t record = 0;
  };
  std::vector<Placed> placed(cells->operands.size());
  std::vector<std::vector<float>> records;  // per template use, its records' words
  for (std::size_t i = 0; i < cells->operands.size(); ++i) {
    const ir::NodeId id = cells->operands[i].id;
    LeafCode code = leaf_code(id);
    std::string text = fmt::format("{}  return {};\n", code.body, code.distance);
    auto [it, inserted] = template_ids_.emplace(text, static_cast<int>(templates_.size()));
    if (inserted) templates_.push_back(text);
    const int template_id = it->second;
    auto use = std::find_if(b.templates.begin(), b.templates.end(), [&](const TemplateUse& u) { return u.id == template_id; });
    if (use == b.templates.end()) {
      b.templates.push_back({template_id, 0, static_cast<std::uint32_t>(code.values.size() + 1), 0});
      records.emplace_back();
      use = b.templates.end() - 1;
    }
    const std::size_t u = static_cast<std::size_t>(use - b.templates.begin());
    if (use->count >= kMaxRecordNumber) {  // 16-bit record numbers: keep the table
      by_root_.emplace(root.index, -1);
      return nullptr;
    }
    placed[i] = {u, use->count++};
    const int material = single_material(m_, id);
    b.grid.single_materials = b.grid.single_materials && material >= 0;
    records[u].insert(records[u].end(), code.values.begin(), code.values.end());
    records[u].push_back(static_cast<float>(std::max(material, 0)));
  }

  // Cells, then each non-empty cell's list (or its sub-cells' words and
  // lists), then the records.
  const std::size_t cell_count = cells->cell_count();
  b.words.assign(cell_count, 0u);
  std::vector<std::pair<std::size_t, std::uint32_t>> entries;  // (template use, record), sorted
  auto add_list = [&](std::span<const std::uint32_t> list) {
    entries.clear();
    for (std::uint32_t operand : list) entries.emplace_back(placed[operand].use, placed[operand].record);
    std::sort(entries.begin(), entries.end());
    const auto at = static_cast<std::uint32_t>(b.words.size());
    const std::size_t runs_at = b.words.size();
    b.words.push_back(0);
    for (std::size_t k = 0; k < entries.size(); ++k) {
      if (k == 0 || entries[k].first != entries[k - 1].first) {
        b.words.push_back(static_cast<std::uint32_t>(b.templates[entries[k].first].id) << 16);
        ++b.words[runs_at];
      }
      ++b.words.back();  // the run's count, in its low half
    }
    for (std::size_t k = 0; k < entries.size(); k += 2) {
      const std::uint32_t low = entries[k].second, high = k + 1 < entries.size() ? entries[k + 1].second : 0u;
      b.words.push_back(low | high << 16);
    }
    return at;
  };
  for (std::size_t c = 0; c < cell_count; ++c) {
    if (cells->is_empty(c)) continue;
    const std::uint32_t s = cells->split[c], first = cells->first_slot[c];
    if (s == 1) {
      b.words[c] = add_list(cells->slot(first));
      continue;
    }
    const auto block = static_cast<std::uint32_t>(b.words.size());
    b.words.resize(b.words.size() + std::size_t{s} * s * s);
    for (std::uint32_t k = 0; k < s * s * s; ++k) {
      const std::uint32_t list = add_list(cells->slot(first + k));
      b.words[block + k] = list;
    }
    b.words[c] = kSplitCell | (s - 1) << 29 | block;
  }
  for (std::size_t u = 0; u < b.templates.size(); ++u) {
    b.templates[u].records = static_cast<std::uint32_t>(b.words.size());
    for (float value : records[u]) b.words.push_back(std::bit_cast<std::uint32_t>(value));
  }
  if (std::size_t{words_} + b.words.size() > kMaxGridWords || b.words.size() >= (std::size_t{1} << 29)) {
    by_root_.emplace(root.index, -1);  // too large for the buffer's offsets: keep the table
    return nullptr;
  }
  words_ += static_cast<std::uint32_t>(b.words.size());
  b.cells = std::move(*cells);
  by_root_.emplace(root.index, static_cast<int>(grids_.size()));
  grids_.push_back(std::move(b));
  return &grids_.back().grid;
}

std::vector<float> SceneGrids::data() const {
  std::vector<float> out;
  out.reserve(words_);
  for (const Built& b : grids_)
    for (std::uint32_t w : b.words) out.push_back(std::bit_cast<float>(w));
  return out;
}

std::string SceneGrids::function(const Built& b, std::uint32_t base, bool with_material) const {
  const UnionGrid& g = b.cells;
  const std::uint32_t at = base + b.first_word;
  const std::string dims = fmt::format("vec3({}, {}, {})", float_literal(g.dims[0]), float_literal(g.dims[1]), float_literal(g.dims[2]));
  std::string out = fmt::format(
      "// Grid {0}: {1}x{2}x{3} cells of {4}, {5} operands (codegen/scene_grid.h).\n"
      "{6} {{\n"
      "  vec3 g = (p - {7}) * {8};  // in cells\n"
      "  vec3 outside = max(max(-g, g - {9}), vec3(0.0));\n"
      "  if (max(outside.x, max(outside.y, outside.z)) > 0.0) {{\n"
      "    // Every operand is at least the margin inside the box.\n"
      "    d = min(d, length(outside) * {4} + {10});\n"
      "    return;\n"
      "  }}\n"
      "  uvec3 c = uvec3(min(g, {9} - 1.0));\n"
      "  uint list = scene_words[{11}u + c.x + {12}u * (c.y + {13}u * c.z)];\n"
      "  if (list >= 0x80000000u) {{\n"
      "    // A dense cell, split into s^3 sub-cells with a list each.\n"
      "    uint s = ((list >> 29) & 3u) + 1u;\n"
      "    uvec3 k = min(uvec3((g - vec3(c)) * float(s)), uvec3(s - 1u));\n"
      "    list = scene_words[{11}u + (list & 0x1FFFFFFFu) + k.x + s * (k.y + s * k.z)];\n"
      "  }} else if (list == 0u) {{\n"
      "    // An empty cell: every operand is at least the clearance beyond its sides.\n"
      "    vec3 f = g - vec3(c), edge = min(f, 1.0 - f);\n"
      "    d = min(d, {14} + max(min(edge.x, min(edge.y, edge.z)), 0.0) * {4});\n"
      "    return;\n"
      "  }}\n"
      "  list += {11}u;\n"
      "  uint runs = scene_words[list];\n"
      "  uint h = (list + 1u + runs) << 1;  // the first entry, in half words\n"
      "  for (uint r = 0u; r < runs; ++r) {{\n"
      "    uint run = scene_words[list + 1u + r];\n"
      "    uint end = h + (run & 0xFFFFu);\n"
      "    switch (run >> 16) {{\n",
      b.grid.index, g.dims[0], g.dims[1], g.dims[2], float_literal(g.cell), g.operands.size(),
      with_material ? fmt::format("void grid_union_material_{}(vec3 p, inout float d, inout uint m)", b.grid.index)
                    : fmt::format("void grid_union_{}(vec3 p, inout float d)", b.grid.index),
      vec3_literal(g.lo), float_literal(1 / g.cell), dims, float_literal(g.margin), at, g.dims[0], g.dims[1],
      float_literal(g.clearance));
  for (const TemplateUse& u : b.templates) {
    const std::string record = fmt::format("{}u + {}u * grid_entry(h)", at + u.records, u.stride);
    out += fmt::format("      case {}u:\n        for (; h < end; ++h) {{\n", u.id);
    if (with_material)
      out += fmt::format(
          "          uint base = {0};\n"
          "          float leaf = grid_leaf_{1}(p, base);\n"
          "          if (leaf < d) {{\n            d = leaf;\n            m = uint(scene_table[base + {2}u]);\n          }}\n",
          record, u.id, u.stride - 1);
    else
      out += fmt::format("          d = min(d, grid_leaf_{}(p, {}));\n", u.id, record);
    out += "        }\n        break;\n";
  }
  out += "    }\n    h = end;\n  }\n}\n\n";
  return out;
}

std::string SceneGrids::glsl(std::uint32_t base, bool material_walk) const {
  std::string out =
      "// Scene grids (codegen/scene_grid.h): per cell, the operands that can be nearest there.\n"
      "uint grid_entry(uint h) {\n  return (scene_words[h >> 1] >> ((h & 1u) << 4)) & 0xFFFFu;\n}\n\n";
  for (std::size_t i = 0; i < templates_.size(); ++i)
    out += fmt::format("float grid_leaf_{}(vec3 p, uint base) {{\n{}}}\n\n", i, templates_[i]);
  for (const Built& b : grids_) {
    out += function(b, base, false);
    if (material_walk && b.grid.single_materials) out += function(b, base, true);
  }
  return out;
}

GridSummary SceneGrids::summary() const {
  GridSummary summary;
  std::string& out = summary.report;
  for (const Built& b : grids_) {
    summary.build_ms += b.cells.build_ms;
    summary.bytes += 4 * b.words.size();
    const UnionGrid& g = b.cells;
    const std::size_t cells = g.cell_count(), empty = g.empty_cells(), lists = g.slot_count() - empty;
    const double mean = lists == 0 ? 0 : static_cast<double>(g.entries.size()) / static_cast<double>(lists);
    out += fmt::format(
        "grid {}: {} operands in the grid, {} kept inline\n"
        "  box {} + {}x{}x{} cells of {:.6g} (margin {:.4g}, clearance {:.4g})\n"
        "  cells {}: {} empty, {} split into sub-cells; {} lists of operands: mean {:.2f}, max {}\n"
        "  memory {} bytes ({} cells, {} list, {} records); built in {:.2f} ms\n",
        b.grid.index, g.operands.size(), g.inline_operands.size(), vec3_literal(g.lo), g.dims[0], g.dims[1], g.dims[2],
        g.cell, g.margin, g.clearance, cells, empty, g.refined_cells(), lists, mean, g.longest_list(), 4 * b.words.size(), 4 * cells,
        4 * (b.templates.empty() ? b.words.size() : b.templates.front().records) - 4 * cells,
        4 * (b.words.size() - (b.templates.empty() ? b.words.size() : b.templates.front().records)), g.build_ms);
  }
  return summary;
}

}  // namespace sdfc::codegen
