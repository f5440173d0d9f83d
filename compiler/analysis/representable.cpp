#include "analysis/representable.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "analysis/bounds.h"
#include "ir/op_info.h"

namespace sdfc::analysis {

namespace {

constexpr double kSmallestNormal = std::numeric_limits<float>::min();  // 1.18e-38: below it floats are subnormal

// Empty when v is fine; else what is wrong with it.
std::string problem(double v) {
  if (!std::isfinite(v)) return "is not a finite number";
  if (std::abs(v) > ir::kLargestMagnitude)
    return fmt::format("is {:.3g}, beyond the ±{:.0e} that the GPU's 32-bit float arithmetic (the squares in its distance "
                       "formulas) can handle",
                       v, ir::kLargestMagnitude);
  if (v != 0 && std::abs(v) < kSmallestNormal)
    return fmt::format("is {:.3g}, below the smallest normal 32-bit float ({:.3g}); it would be flushed to zero", v,
                       kSmallestNormal);
  return {};
}

// "offset" for params[10] of a transform: the op table's field holding index i.
const char* field_name(ir::Op op, int i) {
  int at = 0;
  for (const ir::ParamField& field : ir::op_info(op).params) {
    if (i < at + field.width) return field.name;
    at += field.width;
  }
  return "parameter";
}

int field_count(ir::Op op) {
  int n = 0;
  for (const ir::ParamField& field : ir::op_info(op).params) n += field.width;
  return n;
}

}  // namespace

void check_representable(const ir::Module& m, Diagnostics& diagnostics) {
  if (!m.root.valid()) return;
  const std::vector<bool> reachable = ir::reachable_nodes(m);
  // One error per node: its first bad number says what to change.
  std::vector<bool> reported(m.nodes().size(), false);
  auto report = [&](std::size_t i, const std::string& what, const std::string& why) {
    if (reported[i]) return;
    reported[i] = true;
    const ir::Node& n = m.nodes()[i];
    diagnostics.error(DiagnosticCode::NotRepresentable, m.origin(ir::NodeId{static_cast<std::uint32_t>(i)}),
                      fmt::format("this object's {} {} {} (from its properties, its parents' and the camera's position); "
                                  "make the scene smaller, nearer the camera, or less extremely scaled",
                                  ir::op_name(n.op), what, why));
  };
  // A bad number spoils what is built on it: report the root cause only.
  std::vector<bool> spoiled(m.nodes().size(), false);
  for (std::size_t i = 0; i < m.nodes().size(); ++i) {
    if (!reachable[i]) continue;
    const ir::Node& n = m.nodes()[i];
    for (int k = 0; k < ir::operand_count(n.op); ++k) spoiled[i] = spoiled[i] || spoiled[n.operands[k].index];
    if (spoiled[i]) continue;
    for (int k = 0; k < field_count(n.op); ++k) {
      double v = n.params[k];
      if (n.live[k] != ir::kNotLive) {
        const ir::Interval r = ir::field_range(m, n, k);
        v = std::max(std::abs(r.low), std::abs(r.high));
      }
      if (std::string why = problem(v); !why.empty()) {
        report(i, fmt::format("'{}'", field_name(n.op, k)), why);
        spoiled[i] = true;
        break;
      }
    }
  }
  // The early-outs' spheres: length(p - centre) - radius in the shader.
  const std::vector<BoundingSphere> spheres = bounding_spheres(m);
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    if (!reachable[i]) continue;
    const ir::Node& n = m.nodes()[i];
    for (int k = 0; k < ir::operand_count(n.op); ++k) spoiled[i] = spoiled[i] || spoiled[n.operands[k].index];
    if (spoiled[i] || !spheres[i].bounded()) continue;
    const BoundingSphere& s = spheres[i];
    for (double v : {s.center.x, s.center.y, s.center.z, s.radius}) {
      if (std::abs(v) > ir::kLargestMagnitude) {
        report(i, "bounding sphere", problem(v));
        spoiled[i] = true;
        break;
      }
    }
  }
  // The global step: 1 / L of what is left at the root (step-scale pass).
  if (std::string why = problem(m.settings.step_scale); !why.empty() || m.settings.step_scale <= 0)
    diagnostics.error(DiagnosticCode::NotRepresentable, {}, fmt::format("the march's step scale {} (1 / the Lipschitz bound of the scene's distortions); "
                                      "make the twist, bend or displacement at the root milder",
                                      why.empty() ? "is not positive" : why));
  const ir::Camera& c = m.camera;
  for (double v : {c.position.x, c.position.y, c.position.z, c.target.x, c.target.y, c.target.z}) {
    if (std::string why = problem(v); !why.empty()) {
      diagnostics.error(DiagnosticCode::NotRepresentable, {}, fmt::format("the camera's position or target {}", why));
      break;
    }
  }
}

}  // namespace sdfc::analysis
