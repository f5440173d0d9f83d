#include "ir/node_fields.h"
#include "codegen/sdf_emitter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "analysis/bounds.h"
#include "codegen/glsl_literals.h"
#include "codegen/point_expressions.h"
#include "codegen/primitive_calls.h"
#include "codegen/scene_table.h"

namespace sdfc::codegen {

namespace {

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
  std::string function(const char* name, bool return_material) {
    name_ = name;
    Value v = node(m_.root, "p");
    std::string signature = return_material ? fmt::format("Material {}(vec3 p)", name) : fmt::format("float {}(vec3 p)", name);
    return fmt::format("{}{} {{\n{}  return {};\n}}\n", parts_, signature, body_, return_material ? v.material : v.distance);
  }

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
  LeafCode table_leaf(ir::NodeId id) {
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

 private:
  // A node under a different point variable is a different evaluation.
  Value node(ir::NodeId id, const std::string& p) {
    auto key = std::make_pair(id.index, p);
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    Value v = compute(id, p);
    memo_.emplace(key, v);
    return v;
  }

  Value compute(ir::NodeId id, const std::string& p) {
    const ir::Node& n = m_.node(id);
    const auto& k = n.params;
    std::string where = describe_(id);
    comment_ = where.empty() ? "" : fmt::format("  // {}", where);
    if (ir::is_primitive(n.op)) {
      snippets.insert(primitive_snippet(n.op));
      if (instrument_ && !track_) line("g_primitive_evaluations += 1u;");
      return {define("float", "d", primitive_call(n, p), comment_), track_ ? material_name_(n.material) : ""};
    }
    if (n.op == ir::Op::Union && early_outs_) return union_with_early_outs(id, p);
    switch (n.op) {
      case ir::Op::Union: return select(n, p, "min({a}, {b})", "{a} <= {b}");
      case ir::Op::Intersect: return select(n, p, "max({a}, {b})", "{a} >= {b}");
      case ir::Op::Subtract: return select(n, p, "max({a}, -{b})", "{a} >= -{b}");
      // k = 0 is the hard operator exactly: the blend would divide by k.
      case ir::Op::SmoothUnion:
        if (k[0] == 0 && n.live[0] == ir::kNotLive) return select(n, p, "min({a}, {b})", "{a} <= {b}");
        return smooth(n, p, "smooth_min({a}, {b}, {k})", "smooth_weight({a}, {b}, {k})");
      case ir::Op::SmoothIntersect:
        if (k[0] == 0 && n.live[0] == ir::kNotLive) return select(n, p, "max({a}, {b})", "{a} >= {b}");
        return smooth(n, p, "-smooth_min(-{a}, -{b}, {k})", "smooth_weight(-{a}, -{b}, {k})");
      case ir::Op::SmoothSubtract:
        if (k[0] == 0 && n.live[0] == ir::kNotLive) return select(n, p, "max({a}, -{b})", "{a} >= -{b}");
        return smooth(n, p, "-smooth_min(-{a}, {b}, {k})", "smooth_weight(-{a}, {b}, {k})");
      case ir::Op::ChamferUnion:
        snippets.insert("ops/chamfer.glsl");
        return select(n, p, fmt::format("chamfer_union({{a}}, {{b}}, {})", float_literal(k[0])), "{a} <= {b}");
      case ir::Op::StairsUnion:
        snippets.insert("ops/stairs.glsl");
      {
        const std::array<std::string, 2> c{float_literal(k[0]), float_literal(k[1])};  // in order (TableCapture)
        return select(n, p, fmt::format("stairs_union({{a}}, {{b}}, {}, {})", c[0], c[1]), "{a} <= {b}");
      }
      case ir::Op::ColumnsUnion:
        snippets.insert("ops/columns.glsl");
      {
        const std::array<std::string, 2> c{float_literal(k[0]), float_literal(k[1])};  // in order (TableCapture)
        return select(n, p, fmt::format("columns_union({{a}}, {{b}}, {}, {})", c[0], c[1]), "{a} <= {b}");
      }
      case ir::Op::GrooveSubtract:
        snippets.insert("ops/groove.glsl");
      {
        const std::array<std::string, 2> c{float_literal(k[0]), float_literal(k[1])};
        return shaped_by_second(n, p, fmt::format("groove_subtract({{a}}, {{b}}, {}, {})", c[0], c[1]));
      }
      case ir::Op::TongueUnion:
        snippets.insert("ops/tongue.glsl");
      {
        const std::array<std::string, 2> c{float_literal(k[0]), float_literal(k[1])};
        return shaped_by_second(n, p, fmt::format("tongue_union({{a}}, {{b}}, {}, {})", c[0], c[1]));
      }
      case ir::Op::Round: return distance_op(n, p, fmt::format("{{d}} - {}", value(n, 0)));
      case ir::Op::Onion: return distance_op(n, p, fmt::format("abs({{d}}) - {}", float_literal(k[0])));
      case ir::Op::Displace: {
        std::string f = float_literal(k[1]);
        return distance_op(n, p, fmt::format("{{d}} + {} * (sin({f} * {p}.x) * sin({f} * {p}.y) * sin({f} * {p}.z))",
                                             float_literal(k[0]), fmt::arg("f", f), fmt::arg("p", p)));
      }
      case ir::Op::Elongate: {
        std::string h = elongation(n);
        return domain_op(n, fmt::format("{p} - clamp({p}, -{h}, {h})", fmt::arg("p", p), fmt::arg("h", h)));
      }
      case ir::Op::Twist: {
        snippets.insert("ops/rotate2.glsl");
        // The point turns by +angle in these planes, so each slice of the shape
        // turns as `rotate` turns about the axis: x from +y towards +z, y from
        // +z towards +x, z from +x towards +y (the reference turns the point back by -angle).
        static constexpr const char* kPlane[3] = {"zy", "xz", "yx"};
        static constexpr const char* kAxis[3] = {"x", "y", "z"};
        int axis = ir::twist_axis(n);
        return rotate_plane(n, p, kPlane[axis], fmt::format("{} * {}.{}", float_literal(k[ir::kTwistRate]), p, kAxis[axis]));
      }
      case ir::Op::Bend:
        snippets.insert("ops/rotate2.glsl");
        // The slice at x turns by +rate·x from +x towards +y, as twist about z: a bar curves up.
        return rotate_plane(n, p, "yx", fmt::format("{} * {}.x", value(n, ir::kBendRate), p));
      case ir::Op::Repeat:
        snippets.insert("ops/repeat.glsl");
        return domain_op(n, repeated_point(n, p));
      case ir::Op::Mirror: return domain_op(n, mirrored_point(n, p));
      case ir::Op::RepeatPolar: {
        snippets.insert("ops/polar.glsl");
        snippets.insert("ops/rotate2.glsl");
        std::string q = define("vec3", "p", p);
        line(fmt::format("{q}.{s} = rotate2({p}.{s}, {a});", fmt::arg("q", q), fmt::arg("s", polar_plane(n)), fmt::arg("p", p),
                         fmt::arg("a", polar_turn(n, p))));
        return node(n.operands[0], q);
      }
      case ir::Op::Transform: return transform(n, p);
      SDFC_PRIMITIVE_CASES break;
    }
    throw std::logic_error(fmt::format("internal compiler error: no GLSL for '{}'", ir::op_name(n.op)));
  }

  // A tree of unions as a running minimum (distance, and material) that each
  // operand only joins when its bounding sphere is nearer than the minimum so
  // far: the rest of that subtree cannot win, so its code is skipped. With the
  // union-bvh pass the tree is a sphere hierarchy and most of it is skipped.
  Value union_with_early_outs(ir::NodeId root, const std::string& p) {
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

  struct Running {
    std::string distance, material;  // mutable locals; empty until the first operand
  };

  void join_union(ir::NodeId id, const std::string& p, Running& acc, const std::string& comment) {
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

  // Whether the subtree at `id` holds a union of more than kTableAbove operands.
  bool holds_large_union(ir::NodeId id) {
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

  // The operands of the union tree at `root` that `wanted` picks, in order.
  void collect_operands(ir::NodeId id, const std::function<bool(ir::NodeId)>& wanted, std::vector<ir::NodeId>& out) {
    const ir::Node& n = m_.node(id);
    if (n.op == ir::Op::Union) {
      collect_operands(n.operands[0], wanted, out);
      collect_operands(n.operands[1], wanted, out);
    } else if (wanted(id)) {
      out.push_back(id);
    }
  }

  // The union at `root` as a scene table walk, then the operands `kept` as
  // code. nullopt when its material cannot come from the table.
  std::optional<Value> table_union(ir::NodeId root, const std::string& p, const std::function<bool(ir::NodeId)>& kept_out,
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

  // The union at `root` as a grid (scene_grid.h): its cell's operands, then
  // those the grid keeps inline and those `kept` as code. nullopt when no
  // grid is of use there, or when its material cannot come from the grid.
  std::optional<Value> grid_union(ir::NodeId root, const std::string& p, const std::function<bool(ir::NodeId)>& kept_out,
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

  // Operands of the union tree rooted at `id` (1 for any other node).
  int union_leaves(ir::NodeId id) {
    if (!leaves_) leaves_ = std::make_shared<std::vector<int>>(m_.nodes().size(), 0);
    int& count = (*leaves_)[id.index];
    if (count == 0) {
      const ir::Node& n = m_.node(id);
      count = n.op == ir::Op::Union ? union_leaves(n.operands[0]) + union_leaves(n.operands[1]) : 1;
    }
    return count;
  }

  // Emits the union subtree `id` as `void NAME_partK(vec3 p, inout float d[, inout Material m])`
  // joining into the running minimum, and calls it with the current point.
  void call_part(ir::NodeId id, const std::string& p, Running& acc, const std::string& comment) {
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

  void open_guard(const analysis::BoundingSphere& s, double floor, const std::string& p, const std::string& best) {
    if (instrument_ && !track_) line("g_bound_tests += 1u;");
    line(fmt::format("if ({}) {{", sphere_may_beat(s, floor, p, best)));
    saved_memo_.push_back(memo_);  // values made inside the block are not visible after it
    indent_ += "  ";
  }

  void close_guard() {
    indent_.resize(indent_.size() - 2);
    line("}");
    memo_ = std::move(saved_memo_.back());
    saved_memo_.pop_back();
  }

  void line(const std::string& text) { body_ += fmt::format("  {}{}\n", indent_, text); }

  // A binary op whose material is one operand's: `choose_a` true picks a's.
  Value select(const ir::Node& n, const std::string& p, std::string_view combine, std::string_view choose_a) {
    std::string comment = comment_;
    Value a = node(n.operands[0], p), b = node(n.operands[1], p);
    Value v{define("float", "d", substitute(combine, a.distance, b.distance), comment), ""};
    if (track_)
      v.material = a.material == b.material ? a.material
                                            : define("Material", "m",
                                                     fmt::format("{} ? {} : {}", substitute(choose_a, a.distance, b.distance),
                                                                 a.material, b.material));
    return v;
  }

  // Groove and tongue: the second operand only shapes the first, whose material stays.
  Value shaped_by_second(const ir::Node& n, const std::string& p, std::string_view combine) {
    std::string comment = comment_;
    Value a = node(n.operands[0], p), b = node(n.operands[1], p);
    return {define("float", "d", substitute(combine, a.distance, b.distance), comment), a.material};
  }

  // A smooth binary op: materials mix with the same weight as the distances.
  Value smooth(const ir::Node& n, const std::string& p, std::string_view combine, std::string_view weight_of_a) {
    snippets.insert("ops/smooth.glsl");
    std::string comment = comment_, k = param_text(n, 0);
    Value a = node(n.operands[0], p), b = node(n.operands[1], p);
    auto with_k = [&](std::string_view pattern) {
      return fmt::format(fmt::runtime(pattern), fmt::arg("a", a.distance), fmt::arg("b", b.distance), fmt::arg("k", k));
    };
    Value v{define("float", "d", with_k(combine), comment), ""};
    if (track_) {
      if (a.material == b.material) {
        v.material = a.material;
      } else {
        snippets.insert("material_mix.glsl");
        v.material = define("Material", "m", fmt::format("mix_material({}, {}, {})", b.material, a.material, with_k(weight_of_a)));
      }
    }
    return v;
  }

  // A unary op on the child's distance; {d} is the child's distance.
  Value distance_op(const ir::Node& n, const std::string& p, const std::string& pattern) {
    std::string comment = comment_;
    Value c = node(n.operands[0], p);
    return {define("float", "d", fmt::format(fmt::runtime(pattern), fmt::arg("d", c.distance)), comment), c.material};
  }

  // A unary op that moves the point: the child is evaluated at `q`.
  Value domain_op(const ir::Node& n, const std::string& q_expr) {
    std::string q = define("vec3", "p", q_expr);
    return node(n.operands[0], q);
  }

  // Twist and bend: the child at the rotated point, guarded by its bounding
  // sphere (analysis::distortion_guard_radius) so the field stays bounded.
  Value rotate_plane(const ir::Node& n, const std::string& p, const char* plane, const std::string& angle) {
    std::string q = define("vec3", "p", p);
    line(fmt::format("{q}.{s} = rotate2({p}.{s}, {a});", fmt::arg("q", q), fmt::arg("s", plane), fmt::arg("p", p), fmt::arg("a", angle)));
    Value v = node(n.operands[0], q);
    const ir::DistortionGuard g = ir::guard(n);
    if (!g.active()) return v;  // unbounded child: no guard (the step-scale pass warned)
    std::string outside = define("float", "b", fmt::format("length({}) - {}", p, float_literal(g.sphere_radius)));
    v.distance = define("float", "d", fmt::format("{} > {} ? {} : {}", outside, float_literal(g.threshold()), outside, v.distance));
    return v;
  }

  Value transform(const ir::Node& n, const std::string& p) {
    std::string comment = comment_;
    std::string q = define("vec3", "p", transformed_point(n, p), comment);
    Value inner = node(n.operands[0], q);
    if (ir::transform_scale(n) == 1) return inner;
    return {define("float", "d", fmt::format("{} * {}", inner.distance, float_literal(ir::transform_scale(n)))), inner.material};
  }

  // params[i] as GLSL: a literal, or the live parameter times its factor.
  static std::string value(const ir::Node& n, int i) { return param_text(n, i); }

  static std::string substitute(std::string_view pattern, const std::string& a, const std::string& b) {
    return fmt::format(fmt::runtime(pattern), fmt::arg("a", a), fmt::arg("b", b));
  }

  std::string define(const char* type, const char* prefix, const std::string& expr, const std::string& comment = "") {
    std::string name = fmt::format("{}{}", prefix, counter_++);
    body_ += fmt::format("  {}{} {} = {};{}\n", indent_, type, name, expr, comment);
    return name;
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

}  // namespace

SdfFunctions emit_sdf_functions(const ir::Module& module, const std::function<std::string(ir::NodeId)>& describe,
                                const std::function<std::string(std::uint32_t)>& material_name, const SdfOptions& options) {
  SdfFunctions out;
  std::shared_ptr<const std::vector<analysis::BoundingSphere>> spheres;
  std::shared_ptr<const std::vector<double>> floors;
  if (options.early_outs) {
    spheres = std::make_shared<const std::vector<analysis::BoundingSphere>>(analysis::bounding_spheres(module));
    floors = std::make_shared<const std::vector<double>>(analysis::sphere_value_floors(module));
  }
  std::optional<SceneTable> table;
  std::optional<SceneGrids> grids;
  if (options.early_outs && options.tables != TableWalk::Off) table.emplace(module, *spheres);
  if (table && options.grids != GridChoice::Off) grids.emplace(module, *spheres);
  auto use_layouts = [&](Emitter& e) {
    if (options.early_outs) e.early_outs(spheres, floors);
    if (table) e.use_table(&*table);
    if (grids) e.use_grids(&*grids, options.grids);
  };

  Emitter distance(module, false, describe, material_name);
  if (options.instrument) distance.instrument();
  use_layouts(distance);
  out.distance = distance.function("scene_distance", false);
  out.snippets = distance.snippets;
  bool table_material_walk = false, grid_material_walk = false;
  if (module.materials.size() > 1) {
    Emitter material(module, true, describe, material_name);
    use_layouts(material);
    out.material = material.function("scene_material", true);
    out.snippets.insert(material.snippets.begin(), material.snippets.end());
    table_material_walk = material.used_table_material_walk();
    grid_material_walk = material.used_grid_material_walk();
  }
  const bool has_table = table && !table->empty(), has_grids = grids && !grids->empty();
  if (has_table || has_grids) {
    out.table = scene_buffer_views();
    if (has_table) {
      out.table += table->glsl(options.tables, table_material_walk);
      out.table_data = table->data();
    }
    if (has_grids) {
      out.table += grids->glsl(static_cast<std::uint32_t>(out.table_data.size()), grid_material_walk);
      const std::vector<float> words = grids->data();
      out.table_data.insert(out.table_data.end(), words.begin(), words.end());
      out.grids = grids->summary();
    }
    if (table_material_walk || grid_material_walk) out.table += material_by_index(module.materials.size(), material_name);
  }
  return out;
}

}  // namespace sdfc::codegen
