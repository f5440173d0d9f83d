// An upper bound L on the gradient magnitude of every node's field: 1 for an
// exact distance; twist, bend, displacement and some blends raise it. Sphere
// tracing with steps d / L never passes through a surface.
#pragma once
#include <vector>

#include "ir/ir.h"

namespace sdfc::analysis {

struct LipschitzBounds {
  std::vector<double> bound;      // indexed by NodeId::index; infinity = cannot be bounded
  std::vector<double> own_factor;  // what the node itself multiplies (or adds to) its operands' bound by
};

LipschitzBounds lipschitz_bounds(const ir::Module& module);

// One node's bound from its operands' bounds a, b and its first operand's
// bounding radius (for twist and bend), with parameters already bound.
struct NodeLipschitz {
  double bound = 1;
  double own_factor = 1;
};
NodeLipschitz node_lipschitz(const ir::Node& node, double a, double b, double child_radius);

// ‖J‖ of a rotation by angle rate·s at distance r from its axis:
// rate·r/2 + sqrt(1 + (rate·r/2)²), the largest singular value of the map's Jacobian.
double rotation_rate_stretch(double rate, double radius);

}  // namespace sdfc::analysis
