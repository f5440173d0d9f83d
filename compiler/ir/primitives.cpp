#include "ir/primitives.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace sdfc::ir {

namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

double sphere_radius(const Node& n) { return n.params[0]; }
double box_radius(const Node& n) { return std::sqrt(n.params[0] * n.params[0] + n.params[1] * n.params[1] + n.params[2] * n.params[2]); }
double torus_radius(const Node& n) { return n.params[0] + n.params[1]; }
double unbounded(const Node&) { return kUnbounded; }

// One row per primitive, in enum order (checked below).
constexpr PrimitiveFacts kFacts[] = {
    {Op::Sphere, true, 1, sphere_radius},
    {Op::Box, true, 1, box_radius},
    {Op::RoundBox, true, 1, unbounded},
    {Op::BoxFrame, true, 1, unbounded},
    {Op::Torus, true, 1, torus_radius},
    {Op::CappedTorus, true, 1, unbounded},
    {Op::Link, true, 1, unbounded},
    {Op::InfiniteCylinder, true, 1, unbounded},
    {Op::Cylinder, true, 1, unbounded},
    {Op::RoundedCylinder, true, 1, unbounded},
    {Op::Cone, true, 1, unbounded},
    {Op::CappedCone, true, 1, unbounded},
    {Op::RoundCone, true, 1, unbounded},
    {Op::Plane, true, 1, unbounded},
    {Op::HexPrism, true, 1, unbounded},
    {Op::TriPrism, false, 1, unbounded},
    {Op::Capsule, true, 1, unbounded},
    {Op::Ellipsoid, false, 1, unbounded},
    {Op::Octahedron, true, 1, unbounded},
    {Op::Pyramid, true, 1, unbounded},
};

constexpr bool in_enum_order() {
  for (std::size_t i = 0; i < std::size(kFacts); ++i)
    if (static_cast<std::size_t>(kFacts[i].op) != i) return false;
  return std::size(kFacts) == static_cast<std::size_t>(Op::Pyramid) + 1;
}
static_assert(in_enum_order(), "kFacts must list every primitive once, in enum order");

}  // namespace

const PrimitiveFacts& primitive_facts(Op op) {
  assert(static_cast<std::size_t>(op) < std::size(kFacts));
  return kFacts[static_cast<std::size_t>(op)];
}

std::span<const PrimitiveFacts> all_primitive_facts() { return kFacts; }

}  // namespace sdfc::ir
