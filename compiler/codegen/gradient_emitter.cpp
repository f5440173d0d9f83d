#include "ir/node_fields.h"
#include "codegen/gradient_emitter.h"

#include <array>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "analysis/bounds.h"
#include "codegen/glsl_literals.h"
#include "codegen/point_expressions.h"
#include "codegen/primitive_calls.h"

namespace sdfc::codegen {

namespace {

// A point variable and its Jacobian d point / d world point; "" is the identity.
struct Point {
  std::string p, jacobian;
};

// The tetrahedron's corners, as normals/tetrahedral.glsl samples them.
constexpr std::array<const char*, 4> kCorners = {"vec3(1.0, -1.0, -1.0)", "vec3(-1.0, -1.0, 1.0)", "vec3(-1.0, 1.0, -1.0)",
                                                 "vec3(1.0, 1.0, 1.0)"};

class GradientEmitter {
 public:
  GradientEmitter(const ir::Module& m, const std::function<std::string(ir::NodeId)>& describe, const GradientOptions& options)
      : m_(m), describe_(describe), options_(options) {
    if (options.early_outs) spheres_ = analysis::bounding_spheres(m), floors_ = analysis::sphere_value_floors(m);
  }

  GradientFunction function() {
    std::string g = node(m_.root, {"p", ""});
    std::string text = "vec4 scene_gradient(vec3 p, float h) {\n";
    if (uses_tap_) text += "  float tap = h * 0.57735027;  // the tetrahedral step (normals/tetrahedral.glsl)\n";
    text += fmt::format("{}  return {};\n}}\n", body_, g);
    return {std::move(text), std::move(snippets_)};
  }

 private:
  std::string node(ir::NodeId id, const Point& at) {
    auto key = std::make_pair(id.index, at.p);
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    std::string v = compute(id, at);
    memo_.emplace(key, v);
    return v;
  }

  std::string compute(ir::NodeId id, const Point& at) {
    const ir::Node& n = m_.node(id);
    const auto& k = n.params;
    std::string where = describe_(id);
    comment_ = where.empty() ? "" : fmt::format("  // {}", where);
    if (ir::is_primitive(n.op)) return primitive(n, at);
    if (n.op == ir::Op::Union && options_.early_outs) {
      std::string acc;
      join_union(id, at, acc);
      return acc;
    }
    switch (n.op) {
      // GLSL's min(a, b) is b < a ? b : a, max(a, b) is a < b ? b : a: ties pick as they do.
      case ir::Op::Union: return binary(n, at, "{b}.x < {a}.x ? {b} : {a}");
      case ir::Op::Intersect: return binary(n, at, "{a}.x < {b}.x ? {b} : {a}");
      case ir::Op::Subtract: return binary(n, at, "{a}.x < -{b}.x ? -{b} : {a}");
      case ir::Op::SmoothUnion:
        if (k[ir::at(ir::Op::SmoothUnion, "k")] == 0 && n.live[0] == ir::kNotLive) return binary(n, at, "{b}.x < {a}.x ? {b} : {a}");
        return smooth(n, at, "smooth_min_gradient({a}, {b}, {k})");
      case ir::Op::SmoothIntersect:
        if (k[ir::at(ir::Op::SmoothIntersect, "k")] == 0 && n.live[0] == ir::kNotLive) return binary(n, at, "{a}.x < {b}.x ? {b} : {a}");
        return smooth(n, at, "-smooth_min_gradient(-{a}, -{b}, {k})");
      case ir::Op::SmoothSubtract:
        if (k[ir::at(ir::Op::SmoothSubtract, "k")] == 0 && n.live[0] == ir::kNotLive) return binary(n, at, "{a}.x < -{b}.x ? -{b} : {a}");
        return smooth(n, at, "-smooth_min_gradient(-{a}, {b}, {k})");
      case ir::Op::ChamferUnion:
        snippets_.insert("gradients/chamfer.glsl");
        return binary(n, at, fmt::format("chamfer_union_gradient({{a}}, {{b}}, {})", float_literal(k[ir::at(ir::Op::ChamferUnion, "r")])));
      case ir::Op::StairsUnion:
        snippets_.insert("gradients/stairs.glsl");
        return binary(n, at, fmt::format("stairs_union_gradient({{a}}, {{b}}, {}, {})", float_literal(k[ir::at(ir::Op::StairsUnion, "r")]), float_literal(k[ir::at(ir::Op::StairsUnion, "steps")])));
      case ir::Op::ColumnsUnion:
        snippets_.insert("gradients/columns.glsl");
        return binary(n, at, fmt::format("columns_union_gradient({{a}}, {{b}}, {}, {})", float_literal(k[ir::at(ir::Op::ColumnsUnion, "r")]), float_literal(k[ir::at(ir::Op::ColumnsUnion, "columns")])));
      case ir::Op::GrooveSubtract:
        snippets_.insert("gradients/groove.glsl");
        return binary(n, at, fmt::format("groove_subtract_gradient({{a}}, {{b}}, {}, {})", float_literal(k[ir::at(ir::Op::GrooveSubtract, "depth")]), float_literal(k[ir::at(ir::Op::GrooveSubtract, "half_width")])));
      case ir::Op::TongueUnion:
        snippets_.insert("gradients/tongue.glsl");
        return binary(n, at, fmt::format("tongue_union_gradient({{a}}, {{b}}, {}, {})", float_literal(k[ir::at(ir::Op::TongueUnion, "height")]), float_literal(k[ir::at(ir::Op::TongueUnion, "half_width")])));
      case ir::Op::Round: {
        std::string c = node(n.operands[0], at);
        return define("vec4", "g", fmt::format("{} - vec4({}, 0.0, 0.0, 0.0)", c, param_text(n, 0)));
      }
      case ir::Op::Onion: {
        std::string c = node(n.operands[0], at);
        return define("vec4", "g", fmt::format("({c}.x < 0.0 ? -{c} : {c}) - vec4({t}, 0.0, 0.0, 0.0)", fmt::arg("c", c),
                                               fmt::arg("t", float_literal(k[ir::at(ir::Op::Onion, "t")]))));
      }
      case ir::Op::Displace: return displace(n, at);
      case ir::Op::Elongate: {
        std::string h = elongation(n);
        std::string q = define("vec3", "p", fmt::format("{p} - clamp({p}, -{h}, {h})", fmt::arg("p", at.p), fmt::arg("h", h)));
        // Inside the stretch the point stands still: slope 0 there, 1 outside.
        std::string slope = define("vec3", "s", fmt::format("vec3(greaterThan(abs({}), {}))", at.p, h));
        return node(n.operands[0], {q, scale_rows(slope, at.jacobian)});
      }
      case ir::Op::Mirror: {
        std::string c[3];
        for (int i = 0; i < 3; ++i) c[i] = k[ir::kMirrorAxes + i] != 0 ? fmt::format("sign_or_one({}.{})", at.p, "xyz"[i]) : "1.0";
        std::string slope = define("vec3", "s", fmt::format("vec3({}, {}, {})", c[0], c[1], c[2]));
        std::string q = define("vec3", "p", mirrored_point(n, at.p));
        return node(n.operands[0], {q, scale_rows(slope, at.jacobian)});
      }
      // Repetition moves the point by whole periods: its Jacobian stays.
      case ir::Op::Repeat: return node(n.operands[0], {define("vec3", "p", repeated_point(n, at.p)), at.jacobian});
      case ir::Op::Twist: {
        int axis = ir::twist_axis(n);
        static constexpr std::array<std::array<int, 2>, 3> kPlane = {{{2, 1}, {0, 2}, {1, 0}}};  // as sdf_emitter.cpp's
        return rotate_plane(n, at, kPlane[axis][0], kPlane[axis][1], axis, float_literal(k[ir::kTwistRate]));
      }
      case ir::Op::Bend: return rotate_plane(n, at, 1, 0, 0, param_text(n, ir::kBendRate));  // (y, x), as sdf_emitter.cpp's
      case ir::Op::RepeatPolar: return repeat_polar(n, at);
      case ir::Op::Transform: return transform(n, at);
      SDFC_PRIMITIVE_CASES break;
    }
    throw std::logic_error(fmt::format("internal compiler error: no gradient GLSL for '{}'", ir::op_name(n.op)));
  }

  std::string primitive(const ir::Node& n, const Point& at) {
    std::string comment = comment_;
    if (const char* snippet = gradient_snippet(n.op)) {
      snippets_.insert(snippet);
      count(1);
      std::string g = define("vec4", "g", gradient_call(n, at.p), comment);
      return at.jacobian.empty() ? g : define("vec4", "g", fmt::format("vec4({0}.x, {0}.yzw * {1})", g, at.jacobian));
    }
    // No analytic gradient: this primitive alone, differenced at world steps
    // mapped into its space (its Jacobian times the tetrahedron's corners).
    count(5);
    uses_tap_ = true;
    std::string d = define("float", "d", primitive_call(n, at.p), comment);
    std::string sum = define("vec3", "s", "vec3(0.0)");
    for (const char* corner : kCorners) {
      std::string offset = at.jacobian.empty() ? fmt::format("{} * tap", corner) : fmt::format("{} * ({} * tap)", at.jacobian, corner);
      line(fmt::format("{} += {} * {};", sum, corner, primitive_call(n, fmt::format("{} + {}", at.p, offset))));
    }
    // sum_k k d(p + tap k) = 4 tap grad d + O(tap^3): the corners' k k^T sum to 4 I.
    return define("vec4", "g", fmt::format("vec4({}, {} / (4.0 * tap))", d, sum));
  }

  // A union as a running nearest (distance, gradient), each operand joining
  // only when its bounding sphere is nearer than the nearest so far, as in
  // sdf_emitter.cpp: the gradient is the nearest operand's.
  void join_union(ir::NodeId id, const Point& at, std::string& acc) {
    const ir::Node& n = m_.node(id);
    const analysis::BoundingSphere& sphere = spheres_[id.index];
    const double floor = floors_[id.index];
    bool guard = !acc.empty() && sphere.bounded() && floor > 0 && !ir::is_cheap_placed_primitive(m_, id);
    if (guard) {
      if (options_.instrument) line("g_bound_tests += 1u;");
      line(fmt::format("if ({}) {{", sphere_may_beat(sphere, floor, at.p, acc + ".x")));
      saved_memo_.push_back(memo_);  // values made inside the block are not visible after it
      indent_ += "  ";
    }
    if (n.op == ir::Op::Union) {
      join_union(n.operands[0], at, acc);
      join_union(n.operands[1], at, acc);
    } else {
      std::string v = node(id, at);
      if (acc.empty()) acc = define("vec4", "g", v);
      else line(fmt::format("if ({v}.x < {a}.x) {a} = {v};", fmt::arg("v", v), fmt::arg("a", acc)));
    }
    if (guard) {
      indent_.resize(indent_.size() - 2);
      line("}");
      memo_ = std::move(saved_memo_.back());
      saved_memo_.pop_back();
    }
  }

  std::string binary(const ir::Node& n, const Point& at, std::string_view pattern) {
    std::string comment = comment_;
    std::string a = node(n.operands[0], at), b = node(n.operands[1], at);
    return define("vec4", "g", fmt::format(fmt::runtime(pattern), fmt::arg("a", a), fmt::arg("b", b)), comment);
  }

  std::string smooth(const ir::Node& n, const Point& at, std::string_view pattern) {
    snippets_.insert("gradients/smooth.glsl");
    std::string comment = comment_, k = param_text(n, 0);
    std::string a = node(n.operands[0], at), b = node(n.operands[1], at);
    return define("vec4", "g", fmt::format(fmt::runtime(pattern), fmt::arg("a", a), fmt::arg("b", b), fmt::arg("k", k)), comment);
  }

  // d + amplitude * sin(f x) sin(f y) sin(f z), the product rule in the child's space.
  std::string displace(const ir::Node& n, const Point& at) {
    std::string c = node(n.operands[0], at);
    std::string f = float_literal(n.params[ir::at(ir::Op::Displace, "frequency")]);
    std::string w = define("vec3", "w", fmt::format("{} * {}", f, at.p));
    std::string s = define("vec3", "s", fmt::format("sin({})", w));
    std::string co = define("vec3", "c", fmt::format("cos({})", w));
    std::string local = fmt::format("{f} * vec3({c}.x * {s}.y * {s}.z, {s}.x * {c}.y * {s}.z, {s}.x * {s}.y * {c}.z)",
                                    fmt::arg("f", f), fmt::arg("c", co), fmt::arg("s", s));
    return define("vec4", "g", fmt::format("{} + {} * vec4({s}.x * {s}.y * {s}.z, {})", c, float_literal(n.params[ir::at(ir::Op::Displace, "amplitude")]),
                                           to_world(local, at.jacobian), fmt::arg("s", s)));
  }

  // Twist and bend: the plane (u, v) turned by angle = rate * p[w], as
  // ops/rotate2.glsl turns it, and bounded by the same guard as sdf_emitter.cpp.
  // d q / d p: the rotation, plus rate * (-q_v, q_u) in column w.
  std::string rotate_plane(const ir::Node& n, const Point& at, int u, int v, int w, const std::string& rate) {
    static constexpr const char* kAxis = "xyz";
    std::string angle = fmt::format("{} * {}.{}", rate, at.p, kAxis[w]);
    std::string c = define("float", "c", fmt::format("cos({})", angle));
    std::string s = define("float", "s", fmt::format("sin({})", angle));
    std::string q = define("vec3", "p", at.p);
    line(fmt::format("{q}.{u}{v} = vec2({c} * {p}.{u} - {s} * {p}.{v}, {s} * {p}.{u} + {c} * {p}.{v});", fmt::arg("q", q),
                     fmt::arg("p", at.p), fmt::arg("u", kAxis[u]), fmt::arg("v", kAxis[v]), fmt::arg("c", c), fmt::arg("s", s)));
    Rows l = plane_rotation(u, v, c, s);
    l[u][w] = fmt::format("{} - {} * {}.{}", l[u][w], rate, q, kAxis[v]);
    l[v][w] = fmt::format("{} + {} * {}.{}", l[v][w], rate, q, kAxis[u]);
    std::string value = node(n.operands[0], {q, compose(mat3_text(l), at.jacobian)});
    const ir::DistortionGuard g = ir::guard(n);
    if (!g.active()) return value;
    std::string outside =
        define("vec4", "g", fmt::format("vec4(length({0}) - {1}, {2})", at.p, float_literal(g.sphere_radius),
                                        to_world(fmt::format("unit_or_zero({})", at.p), at.jacobian)));
    return define("vec4", "g", fmt::format("{0}.x > {1} ? {0} : {2}", outside, float_literal(g.threshold()), value));
  }

  // Polar repetition turns p by whole sectors (ops/polar.glsl, spliced with
  // the distance function): d q / d p is that rotation, constant in a sector.
  std::string repeat_polar(const ir::Node& n, const Point& at) {
    const char* plane = polar_plane(n);
    std::string angle = define("float", "a", polar_turn(n, at.p), comment_);
    std::string c = define("float", "c", fmt::format("cos({})", angle));
    std::string s = define("float", "s", fmt::format("sin({})", angle));
    std::string q = define("vec3", "p", at.p);
    line(fmt::format("{q}.{s} = rotate2({p}.{s}, {a});", fmt::arg("q", q), fmt::arg("s", plane), fmt::arg("p", at.p), fmt::arg("a", angle)));
    std::string local = mat3_text(plane_rotation(plane[0] - 'x', plane[1] - 'x', c, s));
    return node(n.operands[0], {q, compose(local, at.jacobian)});
  }

  std::string transform(const ir::Node& n, const Point& at) {
    std::string comment = comment_;
    std::string q = define("vec3", "p", transformed_point(n, at.p), comment);
    std::string jacobian = linear_part_is_identity(n) ? at.jacobian : compose(linear_part(n), at.jacobian);
    std::string inner = node(n.operands[0], {q, jacobian});
    if (ir::transform_scale(n) == 1) return inner;
    return define("vec4", "g", fmt::format("{} * {}", inner, float_literal(ir::transform_scale(n))));
  }

  using Rows = std::array<std::array<std::string, 3>, 3>;  // a matrix's entries, [row][column]
  // The rotation of the plane (u, v) by the angle whose cosine and sine these are.
  static Rows plane_rotation(int u, int v, const std::string& c, const std::string& s) {
    Rows l{{{"1.0", "0.0", "0.0"}, {"0.0", "1.0", "0.0"}, {"0.0", "0.0", "1.0"}}};
    l[u][u] = c, l[u][v] = "-" + s, l[v][u] = s, l[v][v] = c;
    return l;
  }
  // GLSL takes a mat3's columns.
  static std::string mat3_text(const Rows& l) {
    return fmt::format("mat3({}, {}, {}, {}, {}, {}, {}, {}, {})", l[0][0], l[1][0], l[2][0], l[0][1], l[1][1], l[2][1], l[0][2],
                       l[1][2], l[2][2]);
  }

  // L J, as a local: the Jacobian after a step whose own Jacobian is L.
  std::string compose(const std::string& local, const std::string& jacobian) {
    return define("mat3", "j", jacobian.empty() ? local : fmt::format("{} * {}", local, jacobian));
  }
  // diag(slope) J: each row of J times one component of `slope`.
  std::string scale_rows(const std::string& slope, const std::string& jacobian) {
    return define("mat3", "j", fmt::format("matrixCompMult(mat3({0}, {0}, {0}), {1})", slope, jacobian.empty() ? "mat3(1.0)" : jacobian));
  }
  // A gradient in a child's space, in world space: g J (J's transpose times g).
  static std::string to_world(const std::string& local, const std::string& jacobian) {
    return jacobian.empty() ? local : fmt::format("{} * {}", local, jacobian);
  }

  void count(int evaluations) {
    if (options_.instrument) line(fmt::format("g_primitive_evaluations += {}u;", evaluations));
  }
  void line(const std::string& text) { body_ += fmt::format("  {}{}\n", indent_, text); }
  std::string define(const char* type, const char* prefix, const std::string& expr, const std::string& comment = "") {
    std::string name = fmt::format("{}{}", prefix, counter_++);
    body_ += fmt::format("  {}{} {} = {};{}\n", indent_, type, name, expr, comment);
    return name;
  }

  const ir::Module& m_;
  const std::function<std::string(ir::NodeId)>& describe_;
  GradientOptions options_;
  std::vector<analysis::BoundingSphere> spheres_;  // per node, for the union early-outs
  std::vector<double> floors_;                     // analysis::sphere_value_floors
  std::map<std::pair<std::uint32_t, std::string>, std::string> memo_;
  std::vector<std::map<std::pair<std::uint32_t, std::string>, std::string>> saved_memo_;
  std::set<std::string> snippets_{"gradients/box_field.glsl"};
  std::string body_, indent_, comment_;
  int counter_ = 0;
  bool uses_tap_ = false;
};

}  // namespace

GradientFunction emit_gradient_function(const ir::Module& module, const std::function<std::string(ir::NodeId)>& describe,
                                        const GradientOptions& options) {
  return GradientEmitter(module, describe, options).function();
}

}  // namespace sdfc::codegen
