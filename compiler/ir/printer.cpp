#include "ir/printer.h"

#include <fmt/format.h>

#include "ir/op_info.h"

namespace sdfc::ir {

namespace {

// fmt prints the shortest text that reads back as the same double: stable and exact.
std::string vec(const Vec3& v) { return fmt::format("{} {} {}", v.x, v.y, v.z); }

// "name v" or "name x y z" for each parameter field, from the op table.
std::string node_params(const Module& m, const Node& n) {
  std::string out;
  int at = 0;
  for (const ParamField& field : op_info(n.op).params) {
    out += fmt::format(" {}", field.name);
    for (int i = 0; i < field.width; ++i, ++at) {
      if (n.live[at] == kNotLive) out += fmt::format(" {}", n.params[at]);
      else out += fmt::format(" live({})*{}", describe(m.exprs, n.live[at], m.parameters), n.params[at]);
    }
  }
  return out;
}

}  // namespace

std::string print(const Module& m) {
  std::string out;
  const Camera& c = m.camera;
  out += fmt::format("camera position {} target {} up {} fov {}\n", vec(c.position), vec(c.target), vec(c.up), c.fov_degrees);
  if (m.world_origin != Vec3{}) out += fmt::format("world_origin {}\n", vec(m.world_origin));
  const RenderSettings& s = m.settings;
  out += "render";  // every quality knob of the table, then the look
  for (const KnobInfo& k : kKnobs)
    out += fmt::format(" {} {}{}", k.name, knob_value_text(s, k.knob), s.set_by_user(k.knob) ? " (user)" : "");
  out += fmt::format(" background {}\n", vec(s.background));
  out += fmt::format("ambient {}\n", vec(m.ambient));
  for (std::size_t i = 0; i < m.materials.size(); ++i) {
    const Material& mat = m.materials[i];
    out += fmt::format("material #{} {} diffuse {} specular {} shininess {}\n", i, mat.name, vec(mat.diffuse), mat.specular,
                       mat.shininess);
  }
  for (std::size_t i = 0; i < m.parameters.size(); ++i) {
    const Parameter& p = m.parameters[i];
    out += fmt::format("param #{} {} default {} min {} max {}\n", i, p.name, p.value, p.min, p.max);
  }
  for (std::size_t i = 0; i < m.lights.size(); ++i) {
    const Light& l = m.lights[i];
    std::string where = l.kind == LightKind::Directional ? fmt::format("directional direction {}", vec(l.direction))
                                                         : fmt::format("point position {}", vec(l.position));
    out += fmt::format("light #{} {} color {} intensity {} shadows {}\n", i, where, vec(l.color), l.intensity,
                       l.shadows ? "on" : "off");
  }
  for (std::size_t i = 0; i < m.nodes().size(); ++i) {
    const Node& n = m.nodes()[i];
    out += fmt::format("%{} = {}", i, op_name(n.op));
    for (int k = 0; k < operand_count(n.op); ++k) out += fmt::format(" %{}", n.operands[k].index);
    out += node_params(m, n);
    if (is_primitive(n.op)) out += fmt::format(" material #{}", n.material);
    out += '\n';
  }
  out += m.root.valid() ? fmt::format("root %{}\n", m.root.index) : "root none\n";
  return out;
}

}  // namespace sdfc::ir
