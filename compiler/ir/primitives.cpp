#include "ir/primitives.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace sdfc::ir {

namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

double norm3(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }

// Each is the farthest point of the shape from the origin (see op_info.cpp for the layouts).
double sphere_radius(const Node& n) { return n.params[0]; }
double box_radius(const Node& n) { return norm3(n.params[0], n.params[1], n.params[2]); }  // a corner
// The rounding replaces the corner by a ball about the shrunk box's corner.
double round_box_radius(const Node& n) {
  const auto& k = n.params;
  return norm3(k[0] - k[3], k[1] - k[3], k[2] - k[3]) + k[3];
}
double torus_radius(const Node& n) { return n.params[0] + n.params[1]; }
double link_radius(const Node& n) { return n.params[0] + n.params[1] + n.params[2]; }  // top of the upper arc
double cylinder_radius(const Node& n) { return std::hypot(n.params[0], n.params[1]); }  // a rim point
// The core cylinder grown by the rounding: the core's farthest point plus it.
double rounded_cylinder_radius(const Node& n) { return std::hypot(n.params[0], n.params[1]) + n.params[2]; }
double cone_radius(const Node& n) { return std::max(n.params[0], n.params[1]); }  // base rim or apex
double capped_cone_radius(const Node& n) { return std::hypot(std::max(n.params[1], n.params[2]), n.params[0]); }
// The hull of the two spheres: the farther sphere's far side.
double round_cone_radius(const Node& n) {
  const auto& k = n.params;
  return std::max(std::abs(k[2]) + k[0], std::abs(k[2] + k[3]) + k[1]);
}
// The corners of the polygon are 2/√3 (hexagon) and 2 (triangle) apothems out.
double hex_prism_radius(const Node& n) { return std::hypot(n.params[0] * 2 / std::sqrt(3.0), n.params[1]); }
double tri_prism_radius(const Node& n) { return std::hypot(n.params[0] * 2, n.params[1]); }
double capsule_radius(const Node& n) { return n.params[0] + n.params[1]; }
double ellipsoid_radius(const Node& n) { return std::max({n.params[0], n.params[1], n.params[2]}); }
double octahedron_radius(const Node& n) { return n.params[0]; }
// A base corner (half the base diagonal) or the apex.
double pyramid_radius(const Node& n) { return std::max(n.params[0] / std::sqrt(2.0), n.params[0] * n.params[1]); }
double unbounded(const Node&) { return kUnbounded; }

// One row per primitive, in enum order (checked below). `exact` follows
// Quilez's catalogue. The two bounds are 1-Lipschitz: the triangular prism is
// a maximum of unit-normal planes, and the ellipsoid is not Quilez's
// k0(k0-1)/k1 (whose gradient is unbounded: see shaders/sdf/ellipsoid.glsl).
// The prism's planes fall short of the distance off its edges and corners:
// at a corner of the triangle and a cap, by the cosine between the nearest
// direction and the closest of the three face normals, at worst 1/sqrt(5)
// (0.447); the ellipsoid's bound is at least the distance to its sphere.
// tests/reference/primitive_catalogue_test.cpp checks every number here.
constexpr PrimitiveFacts kFacts[] = {
    {Op::Sphere, true, 1, sphere_radius, true, 1},
    {Op::Box, true, 1, box_radius, true, 1},
    {Op::RoundBox, true, 1, round_box_radius, true, 1},
    {Op::BoxFrame, true, 1, box_radius, false, 1},
    {Op::Torus, true, 1, torus_radius, true, 1},
    {Op::CappedTorus, true, 1, torus_radius, false, 1},
    {Op::Link, true, 1, link_radius, false, 1},
    {Op::InfiniteCylinder, true, 1, unbounded, true, 1},
    {Op::Cylinder, true, 1, cylinder_radius, true, 1},
    {Op::RoundedCylinder, true, 1, rounded_cylinder_radius, false, 1},
    {Op::Cone, true, 1, cone_radius, false, 1},
    {Op::CappedCone, true, 1, capped_cone_radius, false, 1},
    {Op::RoundCone, true, 1, round_cone_radius, false, 1},
    {Op::Plane, true, 1, unbounded, true, 1},
    {Op::HexPrism, true, 1, hex_prism_radius, false, 1},
    {Op::TriPrism, false, 1, tri_prism_radius, false, 0.44},
    {Op::Capsule, true, 1, capsule_radius, true, 1},
    {Op::Ellipsoid, false, 1, ellipsoid_radius, false, 1},
    {Op::Octahedron, true, 1, octahedron_radius, true, 1},
    {Op::Pyramid, true, 1, pyramid_radius, false, 1},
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
