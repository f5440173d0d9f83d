// Conservative extents of every node's shape, in the node's own frame: a
// sphere that encloses it (radius infinity when unbounded).
#pragma once
#include <optional>
#include <span>
#include <vector>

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
BoundingSphere node_bounding_sphere(const ir::Node& node, std::span<const BoundingSphere> computed);

// A sphere around everything bounded in the scene, in the module's frame: the
// root's union operands are taken one by one, so an infinite ground plane
// leaves the objects on it framed; nullopt when nothing is bounded. What a
// camera frames (the viewer's F key, the reflection's "framing").
std::optional<BoundingSphere> bounded_part_extent(const ir::Module& module);
// The same from the module's bounding_spheres(), for a caller that has them.
std::optional<BoundingSphere> bounded_part_extent(const ir::Module& module, std::span<const BoundingSphere> spheres);

// Whether a union operand's value is at least the distance to its bounding
// sphere, so that an early-out on the sphere changes no value: false under
// a transform whose value is a smaller bound than its distance — a
// non-uniform scale (only its smallest factor is kept), or the
// local-step-scale pass's division by a Lipschitz bound. The code generator
// and the interpreter give such an operand no early-out; skipping it would
// return more than the union's value (the differential tester found -O
// disagreeing with -O0 there: tests/differential/found/).
bool sphere_bounds_value(const ir::Module& module, ir::NodeId id);

// Radius of an origin-centred sphere enclosing each node's shape.
std::vector<double> bounding_radii(const ir::Module& module);

// Parameter-driven values are taken at their extremes (ir::extreme_parameter_values),
// so the bounds hold for every value a parameter can take.

// Twist and bend stretch space more the farther a point is from their axis, so
// their field is only evaluated within this radius of a child with bounding
// radius r; beyond it the distance to the bounding sphere (a true lower bound)
// stands in. That keeps their Lipschitz bound finite: see lipschitz.cpp.
inline double distortion_guard_radius(double child_radius) { return 2 * child_radius; }

}  // namespace sdfc::analysis
