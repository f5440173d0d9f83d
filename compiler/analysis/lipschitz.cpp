#include "analysis/lipschitz.h"

#include <algorithm>
#include <cmath>

#include "analysis/bounds.h"
#include "ir/affine.h"
#include "ir/primitives.h"

namespace sdfc::analysis {

double rotation_rate_stretch(double rate, double radius) {
  double h = std::abs(rate) * radius / 2;
  return h + std::sqrt(1 + h * h);
}

LipschitzBounds lipschitz_bounds(const ir::Module& m) {
  if (!m.parameters.empty()) return lipschitz_bounds(ir::bind_parameters(m, ir::extreme_parameter_values(m)));
  std::vector<double> radii = bounding_radii(m);
  LipschitzBounds out;
  out.bound.assign(m.nodes().size(), 1);
  out.own_factor.assign(m.nodes().size(), 1);
  for (std::size_t i = 0; i < m.nodes().size(); ++i) {
    const ir::Node& n = m.nodes()[i];
    const auto& k = n.params;
    if (ir::is_primitive(n.op)) {
      out.bound[i] = ir::primitive_facts(n.op).lipschitz;
      continue;
    }
    double a = out.bound[n.operands[0].index];
    double b = ir::operand_count(n.op) == 2 ? out.bound[n.operands[1].index] : 0;
    double& own = out.own_factor[i];
    switch (n.op) {
      // min, max and the polynomial blends are convex combinations of the operands' gradients.
      case ir::Op::Union: case ir::Op::Intersect: case ir::Op::Subtract:
      case ir::Op::SmoothUnion: case ir::Op::SmoothIntersect: case ir::Op::SmoothSubtract:
      case ir::Op::StairsUnion:
        out.bound[i] = std::max(a, b);
        break;
      case ir::Op::ChamferUnion:  // the chamfer plane (a + b - r)/√2
        out.bound[i] = std::max({a, b, (a + b) / std::sqrt(2.0)});
        own = out.bound[i] / std::max(a, b);
        break;
      case ir::Op::Round: case ir::Op::Onion: case ir::Op::Elongate: case ir::Op::Repeat: case ir::Op::Mirror:
        out.bound[i] = a;
        break;
      case ir::Op::Displace:  // |∇ sin(fx)sin(fy)sin(fz)| ≤ f
        out.bound[i] = a + std::abs(k[0]) * k[1];
        own = out.bound[i] / a;
        break;
      case ir::Op::Twist:
      case ir::Op::Bend: {
        // Within the guard radius the stretch is at most that at the guard;
        // beyond it the 1-Lipschitz bounding-sphere distance is used.
        double radius = radii[n.operands[0].index];
        own = std::isfinite(radius) ? rotation_rate_stretch(k[0], distortion_guard_radius(radius)) : INFINITY;
        out.bound[i] = a * own;
        break;
      }
      case ir::Op::Transform: {
        Mat3 l;
        for (int j = 0; j < 9; ++j) l[j] = k[j];
        own = k[12] * singular_values(l).largest;
        out.bound[i] = a * own;
        break;
      }
      default: out.bound[i] = INFINITY; break;
    }
  }
  return out;
}

}  // namespace sdfc::analysis
