#include "analysis/bounds.h"

#include <algorithm>
#include <cmath>

#include "ir/affine.h"
#include "ir/primitives.h"

namespace sdfc::analysis {

std::vector<double> bounding_radii(const ir::Module& m) {
  std::vector<double> r(m.nodes().size());
  // Operands precede users, so one forward sweep sees every operand first.
  for (std::size_t i = 0; i < m.nodes().size(); ++i) {
    const ir::Node& n = m.nodes()[i];
    const auto& k = n.params;
    if (ir::is_primitive(n.op)) {
      r[i] = ir::primitive_facts(n.op).bounding_radius(n);
      continue;
    }
    double a = r[n.operands[0].index];
    double b = ir::operand_count(n.op) == 2 ? r[n.operands[1].index] : 0;
    switch (n.op) {
      case ir::Op::Union: r[i] = std::max(a, b); break;
      // A blend lowers the distance by at most k/4 (the polynomial's peak), so
      // the surface grows by at most that much.
      case ir::Op::SmoothUnion: r[i] = std::max(a, b) + k[0] / 4; break;
      case ir::Op::ChamferUnion: r[i] = std::max(a, b) + k[0] / 2; break;
      case ir::Op::StairsUnion: r[i] = std::max(a, b) + k[0]; break;
      case ir::Op::Intersect:
      case ir::Op::SmoothIntersect: r[i] = std::min(a, b); break;
      case ir::Op::Subtract:
      case ir::Op::SmoothSubtract: r[i] = a; break;
      case ir::Op::Round:
      case ir::Op::Onion: r[i] = a + k[0]; break;
      case ir::Op::Elongate: r[i] = a + length({k[0], k[1], k[2]}); break;
      case ir::Op::Displace: r[i] = a + std::abs(k[0]); break;
      // Rotations about axes through the origin and reflections keep |p|.
      case ir::Op::Twist:
      case ir::Op::Bend:
      case ir::Op::Mirror: r[i] = a; break;
      case ir::Op::Repeat: {
        double span2 = 0;
        for (int axis = 0; axis < 3; ++axis) {
          if (k[axis] == 0) continue;
          if (k[3 + axis] == 0) span2 = INFINITY;
          double half = k[axis] * (k[3 + axis] - 1) / 2;
          span2 += half * half;
        }
        r[i] = a + std::sqrt(span2);
        break;
      }
      case ir::Op::Transform: {
        // The child's origin sits at -L⁻¹o in this frame; L⁻¹ stretches by at most 1/σmin(L).
        Mat3 l;
        for (int j = 0; j < 9; ++j) l[j] = k[j];
        Mat3 inv = inverse(l);
        ir::Vec3 centre = mat_vec(inv, {-k[9], -k[10], -k[11]});
        r[i] = length(centre) + a / singular_values(l).smallest;
        break;
      }
      default: r[i] = INFINITY; break;
    }
  }
  return r;
}

}  // namespace sdfc::analysis
