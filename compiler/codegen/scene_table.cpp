#include "codegen/scene_table.h"

#include <algorithm>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

namespace sdfc::codegen {

namespace {

constexpr std::size_t kMaxTableFloats = std::size_t{1} << 24;  // indices stay exact as floats
// The nearest-first walk pushes at most one record per level; deeper
// hierarchies (union-bvh keeps them near log2 of the operands) walk in preorder.
constexpr int kWalkStack = 32;

}  // namespace

const SceneTable::Range& SceneTable::add_union(ir::NodeId root, const std::function<LeafCode(ir::NodeId)>& leaf_code,
                                               const std::function<bool(ir::NodeId)>& kept_out) {
  if (auto it = ranges_.find(root.index); it != ranges_.end()) return it->second;
  if (all_kept_out(root, kept_out)) throw std::logic_error("internal compiler error: a scene table with no operand");
  Range range;
  range.first = static_cast<std::uint32_t>(data_.size());
  add(root, leaf_code, kept_out, range, 0);
  if (data_.size() > kMaxTableFloats) throw std::length_error("internal compiler error: scene table too large");
  range.end = static_cast<std::uint32_t>(data_.size());
  return ranges_.emplace(root.index, range).first->second;
}

bool SceneTable::all_kept_out(ir::NodeId id, const std::function<bool(ir::NodeId)>& kept_out) const {
  const ir::Node& n = m_.node(id);
  if (n.op != ir::Op::Union) return kept_out(id);
  return all_kept_out(n.operands[0], kept_out) && all_kept_out(n.operands[1], kept_out);
}

void SceneTable::add(ir::NodeId id, const std::function<LeafCode(ir::NodeId)>& leaf_code,
                     const std::function<bool(ir::NodeId)>& kept_out, Range& range, int depth) {
  const ir::Node& n = m_.node(id);
  // A union with one side kept out is its other side (its own sphere was only looser).
  if (n.op == ir::Op::Union && all_kept_out(n.operands[0], kept_out)) return add(n.operands[1], leaf_code, kept_out, range, depth);
  if (n.op == ir::Op::Union && all_kept_out(n.operands[1], kept_out)) return add(n.operands[0], leaf_code, kept_out, range, depth);
  const analysis::BoundingSphere& s = spheres_[id.index];
  const std::size_t at = data_.size();
  data_.resize(at + kTableRecordHeader, 0.0f);
  data_[at + 0] = static_cast<float>(s.center.x);
  data_[at + 1] = static_cast<float>(s.center.y);
  data_[at + 2] = static_cast<float>(s.center.z);
  data_[at + 3] = s.bounded() ? static_cast<float>(s.radius) : kUnboundedRadius;
  if (n.op == ir::Op::Union) {
    data_[at + 5] = -1;
    data_[at + 6] = -1;
    max_depth_ = std::max(max_depth_, depth + 1);
    add(n.operands[0], leaf_code, kept_out, range, depth + 1);
    data_[at + 7] = static_cast<float>(data_.size());
    add(n.operands[1], leaf_code, kept_out, range, depth + 1);
  } else {
    LeafCode code = leaf_code(id);
    std::string text = fmt::format("{}  return {};\n", code.body, code.distance);
    auto [it, inserted] = template_ids_.emplace(text, static_cast<int>(templates_.size()));
    if (inserted) templates_.push_back(text);
    const int material = single_material(m_, id);
    range.single_materials = range.single_materials && material >= 0;
    data_[at + 5] = static_cast<float>(it->second);
    data_[at + 6] = static_cast<float>(material);
    data_.insert(data_.end(), code.values.begin(), code.values.end());
    data_.resize((data_.size() + 3) / 4 * 4, 0.0f);  // records start on a vec4
  }
  data_[at + 4] = static_cast<float>(data_.size());
}

int single_material(const ir::Module& m, ir::NodeId id) {
  std::set<std::uint32_t> seen, materials;
  std::vector<ir::NodeId> todo{id};
  while (!todo.empty()) {
    ir::NodeId at = todo.back();
    todo.pop_back();
    if (!seen.insert(at.index).second) continue;
    const ir::Node& n = m.node(at);
    if (ir::is_primitive(n.op)) materials.insert(n.material);
    for (int i = 0; i < ir::operand_count(n.op); ++i) todo.push_back(n.operands[i]);
  }
  return materials.size() == 1 ? static_cast<int>(*materials.begin()) : -1;
}

std::string scene_buffer_views() {
  return "// Views of the scene buffer (codegen/scene_table.h, scene_grid.h): records' headers\n"
         "// as vec4 (one load each), leaves' numbers as floats, grid cells and lists as words.\n"
         "layout(std430, binding = kSceneBinding) readonly buffer SceneTable {\n"
         "  float scene_table[];\n"
         "};\n"
         "layout(std430, binding = kSceneBinding) readonly buffer SceneRecords {\n"
         "  vec4 scene_records[];\n"
         "};\n"
         "layout(std430, binding = kSceneBinding) readonly buffer SceneWords {\n"
         "  uint scene_words[];\n"
         "};\n\n";
}

std::string material_by_index(std::size_t materials, const std::function<std::string(std::uint32_t)>& material_name) {
  std::string out = "Material table_material(uint m) {\n  switch (m) {\n";
  for (std::size_t i = 1; i < materials; ++i)
    out += fmt::format("    case {}u: return {};\n", i, material_name(static_cast<std::uint32_t>(i)));
  out += fmt::format("  }}\n  return {};\n}}\n\n", material_name(0));
  return out;
}

std::string SceneTable::glsl(TableWalk order, bool material_walk) const {
  if (order == TableWalk::NearestFirst && max_depth_ > kWalkStack) order = TableWalk::Preorder;
  std::string out =
      "// The scene table (codegen/scene_table.h): large unions as records, each leaf's\n"
      "// numbers read by the template of its shape.\n";
  for (std::size_t i = 0; i < templates_.size(); ++i)
    out += fmt::format("float table_leaf_{}(vec3 p, uint base) {{\n{}}}\n\n", i, templates_[i]);
  out += "float table_leaf(uint kind, vec3 p, uint base) {\n  switch (kind) {\n";
  for (std::size_t i = 0; i < templates_.size(); ++i)
    out += fmt::format("    case {0}u: return table_leaf_{0}(p, base);\n", i);
  out += "  }\n  return 1e30;\n}\n\n";
  // The walk: a record whose sphere is no nearer than d is skipped with its
  // subtree, as the straight-line code's early-outs do.
  // Pieces the two walks share. The material walk (once per shaded pixel)
  // counts no sphere tests in instrumented builds; the distance walk does.
  const std::string header = std::to_string(kTableRecordHeader);
  auto signature = [](bool with_material) -> std::string {
    return with_material ? "void table_union_material(vec3 p, inout float d, inout uint m, uint i, uint end) {\n"
                         : "void table_union(vec3 p, inout float d, uint i, uint end) {\n";
  };
  auto count_tests = [](bool with_material, int tests, const std::string& indent) {
    if (with_material) return std::string();
    return fmt::format("#ifdef SDFC_INSTRUMENTED\n{}g_bound_tests += {}u;\n#endif\n", indent, tests);
  };
  auto join_leaf = [&](bool with_material, const std::string& indent) {
    const std::string leaf = "table_leaf(uint(header.y), p, i + " + header + "u)";
    if (!with_material) return indent + "d = min(d, " + leaf + ");\n";
    return indent + "float leaf = " + leaf + ";\n" + indent + "if (leaf < d) {\n" + indent + "  d = leaf;\n" + indent +
           "  m = uint(header.z);\n" + indent + "}\n";
  };
  auto preorder = [&](bool with_material) {
    return signature(with_material) +
           "  while (i < end) {\n"
           "    vec4 sphere = scene_records[i >> 2];\n"
           "    vec4 header = scene_records[(i >> 2) + 1u];  // skip, template, material\n" +
           count_tests(with_material, 1, "    ") +
           "    if (length(p - sphere.xyz) - sphere.w >= d) {\n      i = uint(header.x);\n      continue;\n    }\n"
           "    if (header.y < 0.0) {\n      i += " + header + "u;\n      continue;\n    }\n" +
           join_leaf(with_material, "    ") + "    i = uint(header.x);\n  }\n}\n\n";
  };
  auto nearest_first = [&](bool with_material) {
    const std::string stack = std::to_string(kWalkStack);
    return signature(with_material) + "  uint stack[" + stack + "];\n  float stack_d[" + stack + "];\n  int top = 0;\n" +
           "  vec4 sphere = scene_records[i >> 2];\n"
           "  float ds = length(p - sphere.xyz) - sphere.w;\n" +
           count_tests(with_material, 1, "  ") +
           "  while (true) {\n"
           "    if (ds < d) {\n"
           "      vec4 header = scene_records[(i >> 2) + 1u];  // skip, template, material, second child\n"
           "      if (header.y >= 0.0) {\n" +
           join_leaf(with_material, "        ") +
           "      } else {\n"
           "        uint a = i + " + header + "u, b = uint(header.w);\n"
           "        vec4 sa = scene_records[a >> 2], sb = scene_records[b >> 2];\n" +
           count_tests(with_material, 2, "        ") +
           "        float da = length(p - sa.xyz) - sa.w, db = length(p - sb.xyz) - sb.w;\n"
           "        if (db < da) {\n          uint t = a; a = b; b = t;\n          float td = da; da = db; db = td;\n        }\n"
           "        if (db < d) {\n          stack[top] = b;\n          stack_d[top] = db;\n          ++top;\n        }\n"
           "        i = a;\n        ds = da;\n        continue;\n"
           "      }\n"
           "    }\n"
           "    if (top == 0) break;\n"
           "    --top;\n    i = stack[top];\n    ds = stack_d[top];\n"
           "  }\n}\n\n";
  };
  auto walk = [&](bool with_material) { return order == TableWalk::NearestFirst ? nearest_first(with_material) : preorder(with_material); };
  out += walk(false);
  if (material_walk) out += walk(true);
  return out;
}

}  // namespace sdfc::codegen
