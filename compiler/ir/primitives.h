// Facts about each primitive that passes and back ends need: exactness,
// Lipschitz bound and extent. Parameter layouts are in op_info.cpp.
#pragma once
#include <span>
#include <string_view>

#include "ir/ir.h"

namespace sdfc::ir {

struct PrimitiveFacts {
  Op op;
  bool exact;        // the Euclidean distance; otherwise a bound (never larger than it)
  double lipschitz;  // upper bound on the gradient magnitude of the field
  // Radius of an origin-centred sphere enclosing the shape; infinity when unbounded.
  double (*bounding_radius)(const Node& node);
  // Its distance costs about what a bounding-sphere test does (a length or
  // two): not worth testing a sphere first when it is only translated.
  bool cheap;
  // The factor f in (0, 1] with value(p) >= f * (distance from p to the
  // bounding sphere) wherever p is outside it: 1 for an exact distance; a
  // bound that falls short of the distance far off (a maximum of planes)
  // has less. What makes an early-out on the sphere sound (analysis/bounds.h).
  double sphere_value_floor;
};

const PrimitiveFacts& primitive_facts(Op op);
std::span<const PrimitiveFacts> all_primitive_facts();

}  // namespace sdfc::ir
