// Conservative extents of every node's shape, in the node's own frame: a
// sphere that encloses it (radius infinity when unbounded).
#pragma once
#include <optional>
#include <span>
#include <vector>

#include "ir/node_fields.h"
#include "ir/ir.h"

namespace sdfc::analysis {

struct BoundingSphere {
  ir::Vec3 center;
  double radius = 0;  // infinity: unbounded
  bool bounded() const;
};

// Indexed by NodeId::index.
std::vector<BoundingSphere> bounding_spheres(const ir::Module& module);

// One node's sphere from its operands' (`computed` indexed by NodeId::index),
// for passes that build nodes and need their bounds as they go.
// Live values are taken over their ranges (the module's parameters): a pass
// that drops or regroups nodes by their spheres needs the module, or it
// reads a live field's factor as its value (the differential tester found
// eliminate-dead-subtrees dropping a cutter from a live-placed shape).
BoundingSphere node_bounding_sphere(const ir::Module& module, const ir::Node& node, std::span<const BoundingSphere> computed);

// A sphere around everything bounded in the scene, in the module's frame: the
// root's union operands are taken one by one, so an infinite ground plane
// leaves the objects on it framed; nullopt when nothing is bounded. What a
// camera frames (the viewer's F key, the reflection's "framing").
std::optional<BoundingSphere> bounded_part_extent(const ir::Module& module);
// The same from the module's bounding_spheres(), for a caller that has them.
std::optional<BoundingSphere> bounded_part_extent(const ir::Module& module, std::span<const BoundingSphere> spheres);

// Per node, the factor f in [0, 1] with value(p) >= f * (distance from p to
// the node's bounding sphere) wherever p is outside that sphere; 0 where no
// such factor follows. An early-out on the sphere is sound when it skips an
// operand only where f times that distance is at least the union's minimum
// so far: f = 1 is the plain test; a non-uniform scale (which keeps only its
// smallest factor), local-step-scale's division by a Lipschitz bound and a
// prism's planes make f < 1; a blend, rounding or displacement over such an
// operand (whose sphere grew by a constant) has no factor. The differential
// tester found -O returning more than the union's value where the plain test
// skipped such operands (tests/differential/found/).
std::vector<double> sphere_value_floors(const ir::Module& module);

// Radius of an origin-centred sphere enclosing each node's shape.
std::vector<double> bounding_radii(const ir::Module& module);
// How far a union or blended union's surface can reach beyond its operands'
// (0 for a union, k/4 for a smooth one, ...); infinity for any other op.
double union_growth(const ir::Node& n);

// Parameter-driven values are taken at their extremes (ir::extreme_parameter_values),
// so the bounds hold for every value a parameter can take.

// Twist and bend stretch space more the farther a point is from their axis, so
// their field is only evaluated within this radius of a child with bounding
// radius r; beyond it the distance to the bounding sphere (a true lower bound)
// stands in. That keeps their Lipschitz bound finite: see lipschitz.cpp.
inline double distortion_guard_radius(double child_radius) { return ir::kGuardPerReach * child_radius; }

}  // namespace sdfc::analysis
