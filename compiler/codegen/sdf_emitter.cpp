#include "codegen/sdf_emitter.h"

#include <map>
#include <utility>

#include <fmt/format.h>

#include "codegen/glsl_literals.h"
#include "codegen/primitive_calls.h"

namespace sdfc::codegen {

namespace {

struct Value {
  std::string distance;
  std::string material;  // empty when materials are not tracked
};

class Emitter {
 public:
  Emitter(const ir::Module& m, bool track_materials, const std::function<std::string(ir::NodeId)>& describe)
      : m_(m), track_(track_materials), describe_(describe) {}

  std::string function(const char* signature, bool return_material) {
    body_.clear();
    memo_.clear();
    counter_ = 0;
    Value v = node(m_.root, "p");
    return fmt::format("{} {{\n{}  return {};\n}}\n", signature, body_, return_material ? v.material : v.distance);
  }

  std::set<ir::Op> used;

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
    std::string comment = where.empty() ? "" : fmt::format("  // {}", where);
    if (ir::is_primitive(n.op)) return primitive(n, primitive_call(n, p), comment);
    switch (n.op) {
      case ir::Op::Union: return binary(n, p, "min({a}, {b})", "{a} <= {b}", comment);
      case ir::Op::Intersect: return binary(n, p, "max({a}, {b})", "{a} >= {b}", comment);
      case ir::Op::Subtract: return binary(n, p, "max({a}, -{b})", "{a} >= -{b}", comment);
      case ir::Op::Transform: return transform(n, p, comment);
    }
    return {};
  }

  Value primitive(const ir::Node& n, const std::string& call, const std::string& comment) {
    used.insert(n.op);
    Value v{define("float", "d", call, comment), ""};
    if (track_) v.material = fmt::format("{}u", n.material);
    return v;
  }

  // `select` is true when operand a supplies the surface (and so the material).
  Value binary(const ir::Node& n, const std::string& p, std::string_view combine, std::string_view select,
               const std::string& comment) {
    Value a = node(n.operands[0], p);
    Value b = node(n.operands[1], p);
    Value v{define("float", "d", fmt::format(fmt::runtime(combine), fmt::arg("a", a.distance), fmt::arg("b", b.distance)), comment), ""};
    if (track_) {
      v.material = a.material == b.material
                       ? a.material
                       : define("uint", "m",
                                fmt::format("{} ? {} : {}", fmt::format(fmt::runtime(select), fmt::arg("a", a.distance), fmt::arg("b", b.distance)),
                                            a.material, b.material),
                                "");
    }
    return v;
  }

  Value transform(const ir::Node& n, const std::string& p, const std::string& comment) {
    const auto& k = n.params;
    bool linear_is_identity = k[0] == 1 && k[1] == 0 && k[2] == 0 && k[3] == 0 && k[4] == 1 && k[5] == 0 && k[6] == 0 &&
                              k[7] == 0 && k[8] == 1;
    std::string q;
    if (linear_is_identity) {
      q = define("vec3", "p", fmt::format("{} + {}", p, vec3_literal(k[9], k[10], k[11])), comment);
    } else {
      // GLSL's mat3 constructor takes columns; the IR stores rows.
      q = define("vec3", "p",
                 fmt::format("mat3({}, {}, {}, {}, {}, {}, {}, {}, {}) * {} + {}", float_literal(k[0]), float_literal(k[3]),
                             float_literal(k[6]), float_literal(k[1]), float_literal(k[4]), float_literal(k[7]),
                             float_literal(k[2]), float_literal(k[5]), float_literal(k[8]), p, vec3_literal(k[9], k[10], k[11])),
                 comment);
    }
    Value inner = node(n.operands[0], q);
    if (k[12] == 1) return inner;
    return {define("float", "d", fmt::format("{} * {}", inner.distance, float_literal(k[12])), ""), inner.material};
  }

  std::string define(const char* type, const char* prefix, const std::string& expr, const std::string& comment) {
    std::string name = fmt::format("{}{}", prefix, counter_++);
    body_ += fmt::format("  {} {} = {};{}\n", type, name, expr, comment);
    return name;
  }

  const ir::Module& m_;
  bool track_;
  const std::function<std::string(ir::NodeId)>& describe_;
  std::map<std::pair<std::uint32_t, std::string>, Value> memo_;
  std::string body_;
  int counter_ = 0;
};

}  // namespace

SdfFunctions emit_sdf_functions(const ir::Module& module, const std::function<std::string(ir::NodeId)>& describe) {
  SdfFunctions out;
  Emitter distance(module, false, describe);
  out.distance = distance.function("float scene_distance(vec3 p)", false);
  out.primitives_used = distance.used;
  if (module.materials.size() > 1) {
    Emitter material(module, true, describe);
    out.material_id = material.function("uint scene_material_id(vec3 p)", true);
  }
  return out;
}

}  // namespace sdfc::codegen
