#include "ir/node_fields.h"
#include "passes/distortion_guards.h"

#include <cmath>

#include "analysis/bounds.h"

namespace sdfc::passes {

ir::Module set_distortion_guards(const ir::Module& module) {
  std::vector<double> radii = analysis::bounding_radii(module);
  ir::Module out = module;
  out.rebind_nodes([&](ir::Node& n) {
    if (n.op != ir::Op::Twist && n.op != ir::Op::Bend) return;
    double r = radii[n.operands[0].index];
    ir::set_guard(n, std::isfinite(r) ? analysis::distortion_guard_radius(r) : 0);
  });
  return out;
}

}  // namespace sdfc::passes
