#include "analysis/lipschitz.h"

#include <algorithm>
#include <cmath>

#include "ir/node_fields.h"
#include "analysis/bounds.h"
#include "ir/affine.h"
#include "ir/primitives.h"

namespace sdfc::analysis {

double rotation_rate_stretch(double rate, double radius) {
  double h = std::abs(rate) * radius / 2;
  return h + std::sqrt(1 + h * h);
}

NodeLipschitz node_lipschitz(const ir::Node& n, double a, double b, double child_radius) {
  const auto& k = n.params;
  if (ir::is_primitive(n.op)) return {ir::primitive_facts(n.op).lipschitz, 1};
  switch (n.op) {
    // min, max and the polynomial blends are convex combinations of the operands' gradients.
    case ir::Op::Union: case ir::Op::Intersect: case ir::Op::Subtract:
    case ir::Op::SmoothUnion: case ir::Op::SmoothIntersect: case ir::Op::SmoothSubtract:
    case ir::Op::StairsUnion:
    // Groove and tongue are min and max of the operands shifted, and of |b|.
    case ir::Op::GrooveSubtract: case ir::Op::TongueUnion:
      return {std::max(a, b), 1};
    // A column's distance is |q| - c, q the point (a, b) turned by 45° (and
    // repeated along the seam): for a unit q/|q| its gradient is at most
    // √(La² + Lb²) long. Like hg_sdf's, the field is min(a, b) outside
    // a, b < r, and it jumps there; the bound covers each piece, not the jump.
    case ir::Op::ColumnsUnion: {
      double bound = std::max({a, b, std::hypot(a, b)});
      return {bound, bound / std::max(a, b)};
    }
    case ir::Op::ChamferUnion: {  // the chamfer plane (a + b - r)/√2
      double bound = std::max({a, b, (a + b) / std::sqrt(2.0)});
      return {bound, bound / std::max(a, b)};
    }
    case ir::Op::Round: case ir::Op::Onion: case ir::Op::Elongate: case ir::Op::Repeat: case ir::Op::Mirror:
      return {a, 1};
    // A rotation in each sector. Like repetition, this assumes the child fits
    // in its sector: the field jumps where sectors meet unless it is the same
    // (the nearest copy's distance) on both sides.
    case ir::Op::RepeatPolar:
      return {a, 1};
    case ir::Op::Displace: {  // |∇ sin(fx)sin(fy)sin(fz)| ≤ f
      double bound = a + std::abs(k[ir::at(ir::Op::Displace, "amplitude")]) * k[ir::at(ir::Op::Displace, "frequency")];
      return {bound, bound / a};
    }
    case ir::Op::Twist:
    case ir::Op::Bend: {
      // Within the guard radius the stretch is at most that at the guard;
      // beyond it the 1-Lipschitz bounding-sphere distance is used.
      double own = std::isfinite(child_radius) ? rotation_rate_stretch(k[n.op == ir::Op::Twist ? ir::kTwistRate : ir::kBendRate], distortion_guard_radius(child_radius)) : INFINITY;
      return {a * own, own};
    }
    case ir::Op::Transform: {
      Mat3 l;
      l = ir::transform_linear(n);
      double own = ir::transform_scale(n) * singular_values(l).largest;
      return {a * own, own};
    }
    SDFC_PRIMITIVE_CASES return {INFINITY, INFINITY};
  }
  ir::unhandled_op(n.op);
}

LipschitzBounds lipschitz_bounds(const ir::Module& m) {
  if (!m.parameters.empty()) return lipschitz_bounds(ir::bind_at_extremes(m));
  std::vector<double> radii = bounding_radii(m);
  LipschitzBounds out;
  out.bound.assign(m.nodes().size(), 1);
  out.own_factor.assign(m.nodes().size(), 1);
  for (std::size_t i = 0; i < m.nodes().size(); ++i) {
    const ir::Node& n = m.nodes()[i];
    double a = ir::is_primitive(n.op) ? 1 : out.bound[n.operands[0].index];
    double b = ir::operand_count(n.op) == 2 ? out.bound[n.operands[1].index] : 0;
    double radius = ir::is_primitive(n.op) ? 0 : radii[n.operands[0].index];
    NodeLipschitz l = node_lipschitz(n, a, b, radius);
    out.bound[i] = l.bound;
    out.own_factor[i] = l.own_factor;
  }
  return out;
}

}  // namespace sdfc::analysis
