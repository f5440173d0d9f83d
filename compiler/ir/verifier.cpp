#include "ir/verifier.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "ir/op_info.h"

namespace sdfc::ir {

namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
double length(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
bool unit(const Vec3& v) { return std::abs(length(v) - 1.0) < 1e-9; }

class Verifier {
 public:
  explicit Verifier(const Module& m) : m_(m) {}

  std::vector<std::string> run() {
    settings();
    for (std::size_t i = 0; i < m_.materials.size(); ++i) material(i);
    for (std::size_t i = 0; i < m_.lights.size(); ++i) light(i);
    live_expressions();
    for (std::uint32_t i = 0; i < m_.nodes().size(); ++i) node(i);
    if (!m_.root.valid() || m_.root.index >= m_.nodes().size()) fail("root is not a node");
    if (m_.materials.empty()) fail("no materials (the default material must exist)");
    return std::move(errors_);
  }

 private:
  // Arguments precede users; a parameter exists; nothing constant is left unfolded
  // at the root of an expression (a field would then hold the number itself).
  void live_expressions() {
    for (ExprId i = 0; i < static_cast<ExprId>(m_.exprs.size()); ++i) {
      const Expr& e = m_.exprs.at(i);
      for (int k = 0; k < expr_arity(e.op); ++k)
        if (e.args[k] < 0 || e.args[k] >= i) fail(fmt::format("live#{}: argument {} does not precede it", i, k));
      if (e.op == ExprOp::Parameter && (e.slot < 0 || static_cast<std::size_t>(e.slot) >= m_.parameters.size()))
        fail(fmt::format("live#{}: parameter #{} does not exist", i, e.slot));
    }
  }
  bool live_expression_valid(ExprId id) const {
    return id >= 0 && static_cast<std::size_t>(id) < m_.exprs.size() && m_.exprs.at(id).op != ExprOp::Constant;
  }
  void settings() {
    const RenderSettings& s = m_.settings;
    if (s.max_steps == 0) fail("max_steps is 0");
    if (!(s.epsilon > 0) || !std::isfinite(s.epsilon)) fail("epsilon must be positive and finite");
    if (!(s.max_distance > s.epsilon) || !std::isfinite(s.max_distance)) fail("max_distance must exceed epsilon");
    if (!finite(s.background)) fail("background is not finite");
    if (!(s.step_scale > 0 && s.step_scale <= 1)) fail("step_scale must be in (0, 1]");
    const Camera& c = m_.camera;
    if (!finite(c.position) || !finite(c.target) || !finite(c.up)) fail("camera is not finite");
    if (!(c.fov_degrees > 0 && c.fov_degrees < 180)) fail("camera fov outside (0, 180)");
    if (!finite(m_.ambient)) fail("ambient is not finite");
    for (const auto* live : {&m_.ambient_live, &m_.background_live})
      for (ExprId e : *live)
        if (e != kNotLive && !live_expression_valid(e)) fail(fmt::format("ambient or background: live value #{} is not a valid expression", e));
  }
  void material(std::size_t i) {
    const Material& mat = m_.materials[i];
    if (!finite(mat.diffuse) || !std::isfinite(mat.specular) || !(mat.shininess > 0) || !std::isfinite(mat.shininess))
      fail(fmt::format("material #{} has a bad value", i));
    for (ExprId live : mat.live)
      if (live != kNotLive && !live_expression_valid(live)) fail(fmt::format("material #{}: live value #{} is not a valid expression", i, live));
  }
  void light(std::size_t i) {
    const Light& l = m_.lights[i];
    const bool live_direction = l.live[kLightVector] != kNotLive || l.live[kLightVector + 1] != kNotLive || l.live[kLightVector + 2] != kNotLive;
    if (l.kind == LightKind::Directional && !live_direction && !unit(l.direction))
      fail(fmt::format("light #{} direction is not unit length", i));
    if (!finite(l.position) || !finite(l.color) || !std::isfinite(l.intensity))
      fail(fmt::format("light #{} has a non-finite value", i));
    for (ExprId live : l.live)
      if (live != kNotLive && !live_expression_valid(live)) fail(fmt::format("light #{}: live value #{} is not a valid expression", i, live));
  }
  void node(std::uint32_t i) {
    const Node& n = m_.nodes()[i];
    for (double p : n.params)
      if (!std::isfinite(p)) fail(fmt::format("%{}: non-finite parameter", i));
    for (int k = 0; k < operand_count(n.op); ++k) {
      // Operands precede their users: the arena is in topological order.
      if (!n.operands[k].valid() || n.operands[k].index >= i) fail(fmt::format("%{}: operand {} does not precede it", i, k));
    }
    int at = 0;
    for (const ParamField& field : op_info(n.op).params)
      for (int c = 0; c < field.width; ++c, ++at) {
        ExprId live = n.live[at];
        if (live != kNotLive && !live_expression_valid(live)) {
          fail(fmt::format("%{}: live value #{} is not a valid expression of the parameters", i, live));
          continue;
        }
        // A live value must be valid over the parameters' whole ranges.
        Interval r = field_range(m_, n, at);
        if (field.positive && !(r.low > 0)) fail(fmt::format("%{}: {} {} is not positive", i, field.name, n.params[at]));
      }
    for (; at < kMaxParams; ++at)
      if (n.params[at] != 0 || n.live[at] != kNotLive) fail(fmt::format("%{}: parameter {} is unused but not 0", i, at));
    const auto& p = n.params;
    switch (n.op) {
      case Op::Plane:
        if (!unit({p[0], p[1], p[2]})) fail(fmt::format("%{}: plane normal is not unit length", i));
        break;
      case Op::SmoothUnion:
      case Op::SmoothIntersect:
      case Op::SmoothSubtract:
        if (!(p[0] >= 0)) fail(fmt::format("%{}: blend radius k must not be negative", i));
        break;
      case Op::ColumnsUnion:  // the formula places the columns by n's parity
        if (p[1] != std::floor(p[1])) fail(fmt::format("%{}: the number of columns must be whole", i));
        break;
      case Op::Twist:
        if (p[1] != 0 && p[1] != 1 && p[1] != 2) fail(fmt::format("%{}: twist axis must be 0, 1 or 2", i));
        break;
      case Op::Repeat:
        for (int c = 0; c < 3; ++c)
          if (p[c] < 0 || p[3 + c] < 0 || p[3 + c] != std::floor(p[3 + c]) || (p[3 + c] > 0 && p[c] == 0))
            fail(fmt::format("%{}: repeat axis {} has a bad period or count", i, c));
        break;
      case Op::Mirror:
        for (int c = 0; c < 3; ++c)
          if (p[c] != 0 && p[c] != 1) fail(fmt::format("%{}: mirror flags must be 0 or 1", i));
        break;
      case Op::RepeatPolar:
        if (p[0] != std::floor(p[0]) || p[0] < 2 || p[0] > kMaxPolarCount)
          fail(fmt::format("%{}: polar repetition needs a whole number of sectors from 2 to {}", i, kMaxPolarCount));
        if (n.live[0] != kNotLive) fail(fmt::format("%{}: the number of sectors cannot be a live parameter", i));
        if (p[1] != 0 && p[1] != 1 && p[1] != 2) fail(fmt::format("%{}: polar repetition axis must be 0, 1 or 2", i));
        break;
      case Op::Sphere: case Op::Box: case Op::RoundBox: case Op::BoxFrame: case Op::Torus:
      case Op::CappedTorus: case Op::Link: case Op::InfiniteCylinder: case Op::Cylinder:
      case Op::RoundedCylinder: case Op::Cone: case Op::CappedCone: case Op::RoundCone: case Op::HexPrism:
      case Op::TriPrism: case Op::Capsule: case Op::Ellipsoid: case Op::Octahedron: case Op::Pyramid:
      case Op::Union: case Op::Intersect: case Op::Subtract: case Op::ChamferUnion: case Op::StairsUnion:
      case Op::GrooveSubtract: case Op::TongueUnion: case Op::Round: case Op::Onion: case Op::Elongate:
      case Op::Displace: case Op::Bend: case Op::Transform: break;
    }
    if (is_primitive(n.op) && n.material >= m_.materials.size()) fail(fmt::format("%{}: material #{} does not exist", i, n.material));
  }
  void fail(std::string message) { errors_.push_back(std::move(message)); }

  const Module& m_;
  std::vector<std::string> errors_;
};

}  // namespace

std::vector<std::string> verify(const Module& module) { return Verifier(module).run(); }

}  // namespace sdfc::ir
