#include "ir/ir.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cstdio>
#include <cstdlib>

#include "ir/affine.h"
#include "ir/node_fields.h"
#include "ir/op_info.h"
#include "ir/primitives.h"

namespace sdfc::ir {

int operand_count(Op op) { return op_info(op).operands; }

bool is_primitive(Op op) { return operand_count(op) == 0; }

const char* op_name(Op op) { return op_info(op).name; }

void unhandled_op(Op op) {
  std::fprintf(stderr, "sdfc: internal error: op %d is not one of the IR's ops\n", static_cast<int>(op));
  std::abort();
}

std::size_t Module::NodeHash::operator()(const Node& n) const {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
  mix(static_cast<std::uint64_t>(n.op));
  mix(n.material);
  for (double p : n.params) mix(std::bit_cast<std::uint64_t>(p));
  for (NodeId o : n.operands) mix(o.index);
  for (ExprId e : n.live) mix(static_cast<std::uint64_t>(e + 1));
  return static_cast<std::size_t>(h);
}

NodeId Module::add(const Node& node, Span origin) {
  Node canonical = node;
  // -0.0 and 0.0 mean the same thing here; make them hash alike.
  for (double& p : canonical.params) if (p == 0.0) p = 0.0;
  if (is_primitive(canonical.op)) canonical.operands = {};
  else canonical.material = 0;
  for (int i = operand_count(canonical.op); i < 2; ++i) canonical.operands[i] = {};
  if (auto it = interned_.find(canonical); it != interned_.end()) return it->second;
  NodeId id{static_cast<std::uint32_t>(nodes_.size())};
  nodes_.push_back(canonical);
  origins_.push_back(origin);
  interned_.emplace(canonical, id);
  return id;
}

Module copy_without_nodes(const Module& m) {
  Module out;
  out.materials = m.materials;
  out.parameters = m.parameters;
  out.animation = m.animation;
  out.exprs = m.exprs;
  out.lights = m.lights;
  out.camera = m.camera;
  out.settings = m.settings;
  out.ambient = m.ambient;
  out.ambient_live = m.ambient_live;
  out.background_live = m.background_live;
  out.world_origin = m.world_origin;
  return out;
}

double& material_field(Material& m, int i) {
  if (i < kMaterialSpecular) return i == 0 ? m.diffuse.x : i == 1 ? m.diffuse.y : m.diffuse.z;
  return i == kMaterialSpecular ? m.specular : m.shininess;
}

double& light_field(Light& l, int i) {
  Vec3& v = i < kLightColor ? (l.kind == LightKind::Directional ? l.direction : l.position) : l.color;
  if (i == kLightIntensity) return l.intensity;
  const int c = i % 3;
  return c == 0 ? v.x : c == 1 ? v.y : v.z;
}

namespace {
// Each live field of a material or light to its value; a live direction is normalized as the shader does.
template <class T, class Field>
void bind_fields(T& t, Field field, const Module& m, const std::vector<double>& values) {
  for (int i = 0; i < static_cast<int>(t.live.size()); ++i)
    if (t.live[i] != kNotLive) {
      field(t, i) = evaluate(m.exprs, t.live[i], values);
      t.live[i] = kNotLive;
    }
}
}  // namespace

Module bind_parameters(const Module& m, const std::vector<double>& values) {
  Module out = m;
  out.parameters.clear();  // nothing is live any more
  out.rebind_nodes([&](Node& n) {
    for (int i = 0; i < kMaxParams; ++i)
      if (n.live[i] != kNotLive) {
        n.params[i] *= evaluate(m.exprs, n.live[i], values);
        n.live[i] = kNotLive;
      }
  });
  for (Material& mat : out.materials) bind_fields(mat, material_field, m, values);
  auto bind_vec3 = [&](Vec3& v, std::array<ExprId, 3>& live) {
    double* c[3] = {&v.x, &v.y, &v.z};
    for (int i = 0; i < 3; ++i)
      if (live[i] != kNotLive) *c[i] = evaluate(m.exprs, live[i], values), live[i] = kNotLive;
  };
  bind_vec3(out.ambient, out.ambient_live);
  bind_vec3(out.settings.background, out.background_live);
  for (Light& l : out.lights) {
    const bool live_direction = l.kind == LightKind::Directional &&
                                std::any_of(l.live.begin(), l.live.begin() + 3, [](ExprId e) { return e != kNotLive; });
    bind_fields(l, light_field, m, values);
    if (live_direction) l.direction = sdfc::normalize(l.direction);  // never 0: the lowering checks its range
  }
  return out;
}

Interval field_range(const Module& m, const Node& n, int i) {
  if (n.live[i] == kNotLive) return {n.params[i], n.params[i]};
  Interval r = range(m.exprs, n.live[i], m.parameters);
  double a = r.low * n.params[i], b = r.high * n.params[i];
  return {std::min(a, b), std::max(a, b)};
}

Module bind_at_extremes(const Module& m) {
  Module out = m;
  out.parameters.clear();
  out.rebind_nodes([&](Node& n) {
    for (int i = 0; i < kMaxParams; ++i)
      if (n.live[i] != kNotLive) {
        Interval r = field_range(m, n, i);
        n.params[i] = std::abs(r.high) >= std::abs(r.low) ? r.high : r.low;
        n.live[i] = kNotLive;
      }
  });
  return out;
}

std::vector<bool> reachable_nodes(const Module& m) {
  std::vector<bool> reachable(m.nodes().size(), false);
  if (!m.root.valid()) return reachable;
  reachable[m.root.index] = true;
  for (std::size_t i = m.nodes().size(); i-- > 0;) {
    if (!reachable[i]) continue;
    const Node& n = m.nodes()[i];
    for (int k = 0; k < operand_count(n.op); ++k) reachable[n.operands[k].index] = true;
  }
  return reachable;
}

bool is_cheap_placed_primitive(const Module& m, NodeId id) {
  while (m.node(id).op == Op::Transform) {
    const Node& t = m.node(id);
    for (int i = 0; i < 9; ++i)
      if (t.live[kTransformLinear + i] != kNotLive) return false;
    if (transform_linear(t) != identity3() || transform_scale(t) != 1) return false;
    id = t.operands[0];
  }
  return is_primitive(m.node(id).op) && primitive_facts(m.node(id).op).cheap;
}

std::vector<double> default_parameter_values(const Module& m) {
  std::vector<double> v;
  for (const Parameter& p : m.parameters) v.push_back(p.value);
  return v;
}

void Module::rebind_nodes(const std::function<void(Node&)>& edit) {
  interned_.clear();
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    edit(nodes_[i]);
    interned_.emplace(nodes_[i], NodeId{static_cast<std::uint32_t>(i)});  // keeps the first of any duplicates
  }
}

}  // namespace sdfc::ir
