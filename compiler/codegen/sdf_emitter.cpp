// The scene's function: the entry point (emit_sdf_functions) and the node
// code of the emitter (emitter.h); unions are in union_*.cpp.
#include "codegen/sdf_emitter.h"

#include "codegen/emitter.h"
#include "ir/node_fields.h"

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

namespace emit {

std::string Emitter::function(const char* name, bool return_material) {
  name_ = name;
  Value v = node(m_.root, "p");
  std::string signature = return_material ? fmt::format("Material {}(vec3 p)", name) : fmt::format("float {}(vec3 p)", name);
  return fmt::format("{}{} {{\n{}  return {};\n}}\n", parts_, signature, body_, return_material ? v.material : v.distance);
}

Value Emitter::node(ir::NodeId id, const std::string& p) {
  auto key = std::make_pair(id.index, p);
  if (auto it = memo_.find(key); it != memo_.end()) return it->second;
  Value v = compute(id, p);
  memo_.emplace(key, v);
  return v;
}

Value Emitter::compute(ir::NodeId id, const std::string& p) {
  const ir::Node& n = m_.node(id);
  const auto& k = n.params;
  using enum ir::Op;
  using ir::at;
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
      if (k[at(SmoothUnion, "k")] == 0 && n.live[0] == ir::kNotLive) return select(n, p, "min({a}, {b})", "{a} <= {b}");
      return smooth(n, p, "smooth_min({a}, {b}, {k})", "smooth_weight({a}, {b}, {k})");
    case ir::Op::SmoothIntersect:
      if (k[at(SmoothIntersect, "k")] == 0 && n.live[0] == ir::kNotLive) return select(n, p, "max({a}, {b})", "{a} >= {b}");
      return smooth(n, p, "-smooth_min(-{a}, -{b}, {k})", "smooth_weight(-{a}, -{b}, {k})");
    case ir::Op::SmoothSubtract:
      if (k[at(SmoothSubtract, "k")] == 0 && n.live[0] == ir::kNotLive) return select(n, p, "max({a}, -{b})", "{a} >= -{b}");
      return smooth(n, p, "-smooth_min(-{a}, {b}, {k})", "smooth_weight(-{a}, {b}, {k})");
    case ir::Op::ChamferUnion:
      snippets.insert("ops/chamfer.glsl");
      return select(n, p, fmt::format("chamfer_union({{a}}, {{b}}, {})", float_literal(k[at(ChamferUnion, "r")])), "{a} <= {b}");
    case ir::Op::StairsUnion:
      snippets.insert("ops/stairs.glsl");
    {
      const std::array<std::string, 2> c{float_literal(k[at(StairsUnion, "r")]), float_literal(k[at(StairsUnion, "steps")])};  // in order (TableCapture)
      return select(n, p, fmt::format("stairs_union({{a}}, {{b}}, {}, {})", c[0], c[1]), "{a} <= {b}");
    }
    case ir::Op::ColumnsUnion:
      snippets.insert("ops/columns.glsl");
    {
      const std::array<std::string, 2> c{float_literal(k[at(ColumnsUnion, "r")]), float_literal(k[at(ColumnsUnion, "columns")])};  // in order (TableCapture)
      return select(n, p, fmt::format("columns_union({{a}}, {{b}}, {}, {})", c[0], c[1]), "{a} <= {b}");
    }
    case ir::Op::GrooveSubtract:
      snippets.insert("ops/groove.glsl");
    {
      const std::array<std::string, 2> c{float_literal(k[at(GrooveSubtract, "depth")]), float_literal(k[at(GrooveSubtract, "half_width")])};
      return shaped_by_second(n, p, fmt::format("groove_subtract({{a}}, {{b}}, {}, {})", c[0], c[1]));
    }
    case ir::Op::TongueUnion:
      snippets.insert("ops/tongue.glsl");
    {
      const std::array<std::string, 2> c{float_literal(k[at(TongueUnion, "height")]), float_literal(k[at(TongueUnion, "half_width")])};
      return shaped_by_second(n, p, fmt::format("tongue_union({{a}}, {{b}}, {}, {})", c[0], c[1]));
    }
    case ir::Op::Round: return distance_op(n, p, fmt::format("{{d}} - {}", value(n, 0)));
    case ir::Op::Onion: return distance_op(n, p, fmt::format("abs({{d}}) - {}", float_literal(k[at(Onion, "t")])));
    case ir::Op::Displace: {
      std::string f = float_literal(k[at(Displace, "frequency")]);
      return distance_op(n, p, fmt::format("{{d}} + {} * (sin({f} * {p}.x) * sin({f} * {p}.y) * sin({f} * {p}.z))",
                                           float_literal(k[at(Displace, "amplitude")]), fmt::arg("f", f), fmt::arg("p", p)));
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

Value Emitter::select(const ir::Node& n, const std::string& p, std::string_view combine, std::string_view choose_a) {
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

Value Emitter::shaped_by_second(const ir::Node& n, const std::string& p, std::string_view combine) {
  std::string comment = comment_;
  Value a = node(n.operands[0], p), b = node(n.operands[1], p);
  return {define("float", "d", substitute(combine, a.distance, b.distance), comment), a.material};
}

Value Emitter::smooth(const ir::Node& n, const std::string& p, std::string_view combine, std::string_view weight_of_a) {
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

Value Emitter::distance_op(const ir::Node& n, const std::string& p, const std::string& pattern) {
  std::string comment = comment_;
  Value c = node(n.operands[0], p);
  return {define("float", "d", fmt::format(fmt::runtime(pattern), fmt::arg("d", c.distance)), comment), c.material};
}

Value Emitter::domain_op(const ir::Node& n, const std::string& q_expr) {
  std::string q = define("vec3", "p", q_expr);
  return node(n.operands[0], q);
}

Value Emitter::rotate_plane(const ir::Node& n, const std::string& p, const char* plane, const std::string& angle) {
  std::string q = define("vec3", "p", p);
  line(fmt::format("{q}.{s} = rotate2({p}.{s}, {a});", fmt::arg("q", q), fmt::arg("s", plane), fmt::arg("p", p), fmt::arg("a", angle)));
  Value v = node(n.operands[0], q);
  const ir::DistortionGuard g = ir::guard(n);
  if (!g.active()) return v;  // unbounded child: no guard (the step-scale pass warned)
  std::string outside = define("float", "b", fmt::format("length({}) - {}", p, float_literal(g.sphere_radius)));
  v.distance = define("float", "d", fmt::format("{} > {} ? {} : {}", outside, float_literal(g.threshold()), outside, v.distance));
  return v;
}

Value Emitter::transform(const ir::Node& n, const std::string& p) {
  std::string comment = comment_;
  std::string q = define("vec3", "p", transformed_point(n, p), comment);
  Value inner = node(n.operands[0], q);
  if (ir::transform_scale(n) == 1) return inner;
  return {define("float", "d", fmt::format("{} * {}", inner.distance, float_literal(ir::transform_scale(n)))), inner.material};
}

std::string Emitter::define(const char* type, const char* prefix, const std::string& expr, const std::string& comment) {
  std::string name = fmt::format("{}{}", prefix, counter_++);
  body_ += fmt::format("  {}{} {} = {};{}\n", indent_, type, name, expr, comment);
  return name;
}


}  // namespace emit

using emit::Emitter;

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
