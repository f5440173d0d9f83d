#include "ir/primitives.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "ir/affine.h"
#include "ir/node_fields.h"

namespace sdfc::ir {

namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

double norm3(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }

// Each is the farthest point of the shape from the origin (see op_info.cpp for the layouts).
double sphere_radius(const Node& n) { return n.params[at(Op::Sphere, "radius")]; }
double box_radius(const Node& n) { return length(vec3_at(n, at(Op::Box, "half_size"))); }  // a corner
// The rounding replaces the corner by a ball about the shrunk box's corner.
double round_box_radius(const Node& n) {
  const Vec3 h = vec3_at(n, at(Op::RoundBox, "half_size"));
  const double r = n.params[at(Op::RoundBox, "rounding")];
  return norm3(h.x - r, h.y - r, h.z - r) + r;
}
double torus_radius(const Node& n) { return n.params[at(Op::Torus, "radius")] + n.params[at(Op::Torus, "tube")]; }
double link_radius(const Node& n) {  // top of the upper arc
  return n.params[at(Op::Link, "half_length")] + n.params[at(Op::Link, "radius")] + n.params[at(Op::Link, "tube")];
}
double cylinder_radius(const Node& n) {  // a rim point
  return std::hypot(n.params[at(Op::Cylinder, "radius")], n.params[at(Op::Cylinder, "half_height")]);
}
// The core cylinder grown by the rounding: the core's farthest point plus it.
double rounded_cylinder_radius(const Node& n) {
  return std::hypot(n.params[at(Op::RoundedCylinder, "core_radius")], n.params[at(Op::RoundedCylinder, "core_half_height")]) +
         n.params[at(Op::RoundedCylinder, "rounding")];
}
double cone_radius(const Node& n) {  // base rim or apex
  return std::max(n.params[at(Op::Cone, "radius")], n.params[at(Op::Cone, "height")]);
}
double capped_cone_radius(const Node& n) {
  return std::hypot(std::max(n.params[at(Op::CappedCone, "bottom_radius")], n.params[at(Op::CappedCone, "top_radius")]),
                    n.params[at(Op::CappedCone, "half_height")]);
}
// The hull of the two spheres: the farther sphere's far side.
double round_cone_radius(const Node& n) {
  const double bottom_y = n.params[at(Op::RoundCone, "bottom_y")];
  return std::max(std::abs(bottom_y) + n.params[at(Op::RoundCone, "bottom_radius")],
                  std::abs(bottom_y + n.params[at(Op::RoundCone, "length")]) + n.params[at(Op::RoundCone, "top_radius")]);
}
// The corners of the polygon are 2/√3 (hexagon) and 2 (triangle) apothems out.
double hex_prism_radius(const Node& n) {
  return std::hypot(n.params[at(Op::HexPrism, "apothem")] * 2 / std::sqrt(3.0), n.params[at(Op::HexPrism, "half_height")]);
}
double tri_prism_radius(const Node& n) {
  return std::hypot(n.params[at(Op::TriPrism, "apothem")] * 2, n.params[at(Op::TriPrism, "half_height")]);
}
double capsule_radius(const Node& n) { return n.params[at(Op::Capsule, "half_length")] + n.params[at(Op::Capsule, "radius")]; }
double ellipsoid_radius(const Node& n) {
  const Vec3 r = vec3_at(n, at(Op::Ellipsoid, "radii"));
  return std::max({r.x, r.y, r.z});
}
double octahedron_radius(const Node& n) { return n.params[at(Op::Octahedron, "radius")]; }
// A base corner (half the base diagonal) or the apex.
double pyramid_radius(const Node& n) {
  const double base = n.params[at(Op::Pyramid, "base")];
  return std::max(base / std::sqrt(2.0), base * n.params[at(Op::Pyramid, "height_over_base")]);
}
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
