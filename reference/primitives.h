// The reference formulas for every primitive, written once for double and
// Dual (exact gradients). Independent of the GLSL in shaders/sdf/.
#pragma once
#include <cassert>

#include "ir/ir.h"
#include "vec.h"

namespace sdfc::reference {

template <class T>
T primitive_distance(const ir::Node& n, const Point<T>& p) {
  const auto& k = n.params;
  switch (n.op) {
    case ir::Op::Sphere: return length(p) - k[0];
    case ir::Op::Box: {  // IQ's sdBox
      Point<T> q{abs(p.x) - k[0], abs(p.y) - k[1], abs(p.z) - k[2]};
      Point<T> outside{max(q.x, T(0)), max(q.y, T(0)), max(q.z, T(0))};
      return length(outside) + min(max(q.x, max(q.y, q.z)), T(0));
    }
    case ir::Op::Torus: {
      T ring = length2(p.x, p.z) - k[0];
      return length2(ring, p.y) - k[1];
    }
    case ir::Op::Plane: return p.x * k[0] + p.y * k[1] + p.z * k[2];
    default: break;
  }
  assert(false && "primitive without a reference formula");
  return T(0);
}

}  // namespace sdfc::reference
