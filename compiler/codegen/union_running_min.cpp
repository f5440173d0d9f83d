// Unions as a running minimum whose operands join only where their bounding
// sphere may beat it (emitter.h), and the dispatch to a grid or a table.
#include "codegen/emitter.h"

#include <fmt/format.h>

#include "analysis/bounds.h"
#include "codegen/glsl_literals.h"
#include "codegen/point_expressions.h"
#include "codegen/primitive_calls.h"
#include "ir/node_fields.h"

namespace sdfc::codegen::emit {

Value Emitter::union_with_early_outs(ir::NodeId root, const std::string& p) {
  // Operands that hold a large union of their own stay code, joined after
  // the table: as a table leaf, that union would be one function of
  // straight-line code (blend10000: 61 s to compile), as code it gets its own table.
  auto kept_out = [this](ir::NodeId leaf) { return holds_large_union(leaf); };
  // So do, from a table, operands whose value may be less than their
  // sphere's distance: the table's walk tests spheres plainly. (A grid
  // evaluates each cell's operands, pruned by grid_build's own bounds.)
  auto kept_out_of_table = [&](ir::NodeId leaf) { return kept_out(leaf) || (*floors_)[leaf.index] < 1; };
  const int leaves = union_leaves(root);
  const bool as_grid = grids_ && !in_table_ && leaves > (grid_choice_ == GridChoice::Always ? kAlwaysGridAbove : kGridAbove);
  const bool as_table = table_ && !in_table_ && leaves > kTableAbove;
  std::vector<ir::NodeId> kept, kept_from_table;
  if (as_grid) collect_operands(root, kept_out, kept);
  if (as_grid && kept.size() < static_cast<std::size_t>(leaves)) {
    std::string comment = comment_;
    if (std::optional<Value> v = grid_union(root, p, kept_out, kept, comment)) return *v;
  }
  if (as_table) collect_operands(root, kept_out_of_table, kept_from_table);
  // A grid's operands of several materials: its material stays code (in parts).
  if (as_table && kept_from_table.size() < static_cast<std::size_t>(leaves) && (!grids_ || !grids_->grid_of(root))) {
    std::string comment = comment_;
    if (std::optional<Value> v = table_union(root, p, kept_out_of_table, kept_from_table, comment)) return *v;
  }
  std::string comment = comment_;
  Running acc;
  const bool outer_split = split_;
  split_ = split_ || union_leaves(root) > kSplitAbove;
  join_union(root, p, acc, comment);
  split_ = outer_split;
  return {acc.distance, acc.material};
}

void Emitter::join_union(ir::NodeId id, const std::string& p, Running& acc, const std::string& comment) {
  const ir::Node& n = m_.node(id);
  const analysis::BoundingSphere& sphere = (*spheres_)[id.index];
  const double floor = (*floors_)[id.index];
  bool guard = !acc.distance.empty() && sphere.bounded() && floor > 0 && !ir::is_cheap_placed_primitive(m_, id);
  if (guard) open_guard(sphere, floor, p, acc.distance);
  if (guard && split_ && n.op == ir::Op::Union && !in_part_ && !in_table_ && union_leaves(id) <= kLeavesPerPart) {
    call_part(id, p, acc, comment);
  } else if (n.op == ir::Op::Union) {
    join_union(n.operands[0], p, acc, comment);
    join_union(n.operands[1], p, acc, comment);
  } else {
    Value v = node(id, p);
    if (acc.distance.empty()) {
      acc.distance = define("float", "d", v.distance, comment);
      if (track_) acc.material = define("Material", "m", v.material);
    } else if (track_) {
      // Strictly less: on a tie the earlier operand keeps the surface, as min() does.
      line(fmt::format("if ({} < {}) {{ {} = {}; {} = {}; }}", v.distance, acc.distance, acc.distance, v.distance, acc.material,
                       v.material));
    } else {
      line(fmt::format("{} = min({}, {});", acc.distance, acc.distance, v.distance));
    }
  }
  if (guard) close_guard();
}

void Emitter::call_part(ir::NodeId id, const std::string& p, Running& acc, const std::string& comment) {
  std::string part = fmt::format("{}_part{}", name_, part_counter_++);
  std::string outer_body = std::move(body_), outer_indent = std::move(indent_);
  auto outer_memo = std::move(memo_);
  auto outer_saved = std::move(saved_memo_);
  body_.clear(), indent_.clear(), memo_.clear(), saved_memo_.clear();
  in_part_ = true;
  Running inner{"d", track_ ? "m" : ""};  // generated names always end in digits: no clash
  // The caller has tested this subtree's sphere: the part starts at its operands.
  const ir::Node& n = m_.node(id);
  join_union(n.operands[0], "p", inner, comment);
  join_union(n.operands[1], "p", inner, comment);
  in_part_ = false;
  std::string signature = track_ ? fmt::format("void {}(vec3 p, inout float d, inout Material m)", part)
                                 : fmt::format("void {}(vec3 p, inout float d)", part);
  parts_ += fmt::format("{} {{\n{}}}\n\n", signature, body_);
  body_ = std::move(outer_body), indent_ = std::move(outer_indent);
  memo_ = std::move(outer_memo), saved_memo_ = std::move(outer_saved);
  line(track_ ? fmt::format("{}({}, {}, {});", part, p, acc.distance, acc.material)
              : fmt::format("{}({}, {});", part, p, acc.distance));
}

void Emitter::open_guard(const analysis::BoundingSphere& s, double floor, const std::string& p, const std::string& best) {
  if (instrument_ && !track_) line("g_bound_tests += 1u;");
  line(fmt::format("if ({}) {{", sphere_may_beat(s, floor, p, best)));
  saved_memo_.push_back(memo_);  // values made inside the block are not visible after it
  indent_ += "  ";
}

void Emitter::close_guard() {
  indent_.resize(indent_.size() - 2);
  line("}");
  memo_ = std::move(saved_memo_.back());
  saved_memo_.pop_back();
}

int Emitter::union_leaves(ir::NodeId id) {
  if (!leaves_) leaves_ = std::make_shared<std::vector<int>>(m_.nodes().size(), 0);
  int& count = (*leaves_)[id.index];
  if (count == 0) {
    const ir::Node& n = m_.node(id);
    count = n.op == ir::Op::Union ? union_leaves(n.operands[0]) + union_leaves(n.operands[1]) : 1;
  }
  return count;
}

bool Emitter::holds_large_union(ir::NodeId id) {
  if (large_union_.empty()) large_union_.assign(m_.nodes().size(), -1);
  std::int8_t& known = large_union_[id.index];
  if (known < 0) {
    const ir::Node& n = m_.node(id);
    bool large = n.op == ir::Op::Union && union_leaves(id) > kTableAbove;
    for (ir::NodeId operand : n.operands) large = large || (operand.valid() && holds_large_union(operand));
    known = large ? 1 : 0;
  }
  return known == 1;
}

void Emitter::collect_operands(ir::NodeId id, const std::function<bool(ir::NodeId)>& wanted, std::vector<ir::NodeId>& out) {
  const ir::Node& n = m_.node(id);
  if (n.op == ir::Op::Union) {
    collect_operands(n.operands[0], wanted, out);
    collect_operands(n.operands[1], wanted, out);
  } else if (wanted(id)) {
    out.push_back(id);
  }
}

}  // namespace sdfc::codegen::emit
