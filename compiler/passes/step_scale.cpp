#include "passes/step_scale.h"

#include <cmath>

#include <fmt/format.h>

#include "analysis/lipschitz.h"

namespace sdfc::passes {

ir::Module set_step_scale(const ir::Module& module, PassContext& context) {
  ir::Module out = module;
  analysis::LipschitzBounds l = analysis::lipschitz_bounds(module);
  // Blame the nodes that push the bound over the line themselves, once each.
  for (std::size_t i = 0; i < module.nodes().size(); ++i) {
    const ir::Node& n = module.nodes()[i];
    double before = l.bound[i] / l.own_factor[i];
    Span at = module.origin(ir::NodeId{static_cast<std::uint32_t>(i)});
    if (!std::isfinite(l.own_factor[i])) {
      context.diagnostics.warning(DiagnosticCode::UnboundedDistortion, 
          at, fmt::format("this {} acts on an unbounded shape, so its distortion of the distance field cannot be bounded; "
                          "the march uses step_scale {} (choose one with 'render {{ step_scale ... }}')",
                          ir::op_name(n.op), kUnboundedStepScale));
    } else if (l.bound[i] > kSlowLipschitz && before <= kSlowLipschitz) {
      context.diagnostics.warning(DiagnosticCode::SlowDistortion, at, fmt::format("this {} raises the distance field's Lipschitz bound to {:.3g}: "
                                                  "rays near it take steps {:.3g}x shorter and slow down accordingly",
                                                  ir::op_name(n.op), l.bound[i], l.bound[i]));
    }
  }
  if (!out.settings.set_by_user(ir::Knob::step_scale)) {
    double root = l.bound[module.root.index];
    out.settings.step_scale = std::isfinite(root) ? std::min(1.0, 1.0 / root) : kUnboundedStepScale;
  }
  return out;
}

}  // namespace sdfc::passes
