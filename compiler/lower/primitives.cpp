#include "lower/primitives.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "ir/affine.h"
#include "ir/node_fields.h"
#include "ir/op_info.h"

namespace sdfc {

namespace {

// Each reader writes its op's fields by the op table's names (ir::at).
using ir::at;
using enum ir::Op;

using Reader = void (*)(PropertyReader&, ir::Node&);

struct PrimitiveSyntax {
  ir::Op op;
  Reader read;
};

// A size that is the only one of its primitive, or that bounds no other
// property, may be live (an expression of params): its formula takes it as
// given, or by a factor. Sizes that bound another property (a rounding by the
// size it rounds) stay constants, so that bound holds.
void sphere(PropertyReader& r, ir::Node& n) { set_param(n, at(Sphere, "radius"), r.scalar("radius", 1, Constraint::Positive)); }

// `size` as half extents (a box's half_size, an ellipsoid's radii: field
// `offset`), each component possibly live.
void live_half_size(PropertyReader& r, ir::Node& n, int offset, ir::Vec3 fallback) {
  std::array<Scalar, 3> size = r.live_vec3("size", fallback, Constraint::Positive, true);
  for (int i = 0; i < 3; ++i) set_param(n, offset + i, size[i], 0.5);
}

// `size` is the full extent along each axis; the IR holds half extents in
// field `offset`. Returns `size`.
ir::Vec3 half_size(PropertyReader& r, ir::Node& n, int offset) {
  ir::Vec3 size = r.vec3("size", {1, 1, 1}, Constraint::Positive, true);
  ir::set_vec3_at(n, offset, {size.x / 2, size.y / 2, size.z / 2});
  return size;
}

void box(PropertyReader& r, ir::Node& n) { live_half_size(r, n, at(Box, "half_size"), {1, 1, 1}); }

void torus(PropertyReader& r, ir::Node& n) {
  set_param(n, at(Torus, "radius"), r.scalar("radius", 1, Constraint::Positive));
  set_param(n, at(Torus, "tube"), r.scalar("tube", 0.25, Constraint::Positive));
}

void plane(PropertyReader& r, ir::Node& n) {
  ir::Vec3 normal = normalize(r.vec3("normal", {0, 1, 0}, Constraint::NonZero));
  ir::set_vec3_at(n, at(Plane, "normal"), normal);
}

// Readers for the catalogue below. Sizes are full sizes and angles degrees in
// the DSL; the IR holds what each formula wants (op_info.cpp). A property
// bounded by another (a rounding by the size it rounds) is read after it, and
// its default scales with it, so a default is never out of range.
constexpr double kRadiansPerDegree = std::numbers::pi / 180;

double smallest(const ir::Vec3& v) { return std::min({v.x, v.y, v.z}); }

// Rounding the box's edges by more than half its smallest size leaves nothing to round.
void round_box(PropertyReader& r, ir::Node& n) {
  double limit = smallest(half_size(r, n, at(RoundBox, "half_size"))) / 2;
  n.params[at(RoundBox, "rounding")] = r.number_in("rounding", limit / 5, 0, limit, false, false);
}

// Bars of `thickness` along the 12 edges; at half the smallest size or more they fill the faces.
void box_frame(PropertyReader& r, ir::Node& n) {
  double limit = smallest(half_size(r, n, at(BoxFrame, "half_size"))) / 2;
  n.params[at(BoxFrame, "half_thickness")] = r.number_in("thickness", limit / 5, 0, limit, true, true) / 2;
}

// A tube at least as thick as the ring's radius closes the hole and overlaps itself.
double tube(PropertyReader& r, double radius) { return r.number_in("tube", radius / 4, 0, radius, true, true); }

void capped_torus(PropertyReader& r, ir::Node& n) {
  double radius = r.number("radius", 1, Constraint::Positive);
  n.params[at(CappedTorus, "radius")] = radius;
  n.params[at(CappedTorus, "tube")] = tube(r, radius);
  double half_angle = r.number_in("angle", 270, 0, 360, true, false) / 2 * kRadiansPerDegree;
  n.params[at(CappedTorus, "sin_half_angle")] = std::sin(half_angle);
  n.params[at(CappedTorus, "cos_half_angle")] = std::cos(half_angle);
}

void link(PropertyReader& r, ir::Node& n) {
  n.params[at(Link, "half_length")] = r.number("length", 1, Constraint::NonNegative) / 2;
  double radius = r.number("radius", 0.4, Constraint::Positive);
  n.params[at(Link, "radius")] = radius;
  n.params[at(Link, "tube")] = tube(r, radius);
}

void infinite_cylinder(PropertyReader& r, ir::Node& n) {
  set_param(n, at(InfiniteCylinder, "radius"), r.scalar("radius", 0.5, Constraint::Positive));
}

void cylinder(PropertyReader& r, ir::Node& n) {
  set_param(n, at(Cylinder, "radius"), r.scalar("radius", 0.5, Constraint::Positive));
  set_param(n, at(Cylinder, "half_height"), r.scalar("height", 1, Constraint::Positive), 0.5);
}

void rounded_cylinder(PropertyReader& r, ir::Node& n) {
  double radius = r.number("radius", 0.5, Constraint::Positive);
  double half_height = r.number("height", 1, Constraint::Positive) / 2;
  double limit = std::min(radius, half_height);
  double rounding = r.number_in("rounding", limit / 5, 0, limit, false, false);
  n.params[at(RoundedCylinder, "core_radius")] = radius - rounding;
  n.params[at(RoundedCylinder, "core_half_height")] = half_height - rounding;
  n.params[at(RoundedCylinder, "rounding")] = rounding;
}

void cone(PropertyReader& r, ir::Node& n) {
  set_param(n, at(Cone, "radius"), r.scalar("radius", 0.5, Constraint::Positive));
  set_param(n, at(Cone, "height"), r.scalar("height", 1, Constraint::Positive));
}

// Either end may be a point, not both (that is a line, with no inside).
void capped_cone(PropertyReader& r, ir::Node& n) {
  n.params[at(CappedCone, "half_height")] = r.number("height", 1, Constraint::Positive) / 2;
  double bottom = r.number("bottom_radius", 0.5, Constraint::NonNegative);
  n.params[at(CappedCone, "bottom_radius")] = bottom;
  n.params[at(CappedCone, "top_radius")] =
      r.number("top_radius", 0.25, bottom > 0 ? Constraint::NonNegative : Constraint::Positive);
}

// `height` is the whole height; each sphere must be narrower than it, or one
// sphere swallows the other and the cone between them does not exist.
void round_cone(PropertyReader& r, ir::Node& n) {
  double height = r.number("height", 1, Constraint::Positive);
  double r1 = r.number_in("bottom_radius", 0.3 * height, 0, height / 2, true, true);
  double r2 = r.number_in("top_radius", 0.15 * height, 0, height / 2, true, true);
  double length = height - r1 - r2;  // between the centres
  double ny = (r1 - r2) / length;    // sine of the side's slope
  n.params[at(RoundCone, "bottom_radius")] = r1;
  n.params[at(RoundCone, "top_radius")] = r2;
  n.params[at(RoundCone, "bottom_y")] = -height / 2 + r1;
  n.params[at(RoundCone, "length")] = length;
  n.params[at(RoundCone, "side_nx")] = std::sqrt(1 - ny * ny);
  n.params[at(RoundCone, "side_ny")] = ny;
}

// `radius` is from the axis to a corner; the formulas want the apothem (to a side's middle).
void prism(PropertyReader& r, ir::Node& n, double apothem_per_radius) {
  set_param(n, at(HexPrism, "apothem"), r.scalar("radius", 0.5, Constraint::Positive), apothem_per_radius);
  set_param(n, at(HexPrism, "half_height"), r.scalar("height", 1, Constraint::Positive), 0.5);
}
static_assert(at(HexPrism, "apothem") == at(TriPrism, "apothem") && at(HexPrism, "half_height") == at(TriPrism, "half_height"));
void hex_prism(PropertyReader& r, ir::Node& n) { prism(r, n, std::sqrt(3.0) / 2); }
void tri_prism(PropertyReader& r, ir::Node& n) { prism(r, n, 0.5); }

// `height` is tip to tip, so the caps take up 2 × radius of it.
void capsule(PropertyReader& r, ir::Node& n) {
  double height = r.number("height", 1, Constraint::Positive);
  double radius = r.number_in("radius", height / 4, 0, height / 2, true, false);
  n.params[at(Capsule, "half_length")] = height / 2 - radius;
  n.params[at(Capsule, "radius")] = radius;
}

void ellipsoid(PropertyReader& r, ir::Node& n) { live_half_size(r, n, at(Ellipsoid, "radii"), {1, 0.5, 0.75}); }

void octahedron(PropertyReader& r, ir::Node& n) {
  set_param(n, at(Octahedron, "radius"), r.scalar("size", 1, Constraint::Positive), 0.5);
}

void pyramid(PropertyReader& r, ir::Node& n) {
  double base = r.number("size", 1, Constraint::Positive);
  n.params[at(Pyramid, "base")] = base;
  n.params[at(Pyramid, "height_over_base")] = r.number("height", 1, Constraint::Positive) / base;
}

const PrimitiveSyntax kSyntax[] = {
    {ir::Op::Sphere, sphere},
    {ir::Op::Box, box},
    {ir::Op::RoundBox, round_box},
    {ir::Op::BoxFrame, box_frame},
    {ir::Op::Torus, torus},
    {ir::Op::CappedTorus, capped_torus},
    {ir::Op::Link, link},
    {ir::Op::InfiniteCylinder, infinite_cylinder},
    {ir::Op::Cylinder, cylinder},
    {ir::Op::RoundedCylinder, rounded_cylinder},
    {ir::Op::Cone, cone},
    {ir::Op::CappedCone, capped_cone},
    {ir::Op::RoundCone, round_cone},
    {ir::Op::Plane, plane},
    {ir::Op::HexPrism, hex_prism},
    {ir::Op::TriPrism, tri_prism},
    {ir::Op::Capsule, capsule},
    {ir::Op::Ellipsoid, ellipsoid},
    {ir::Op::Octahedron, octahedron},
    {ir::Op::Pyramid, pyramid},
};

}  // namespace

const std::vector<std::string>& primitive_keywords() {
  static const std::vector<std::string> keywords = [] {
    std::vector<std::string> k;
    for (const PrimitiveSyntax& s : kSyntax) k.emplace_back(ir::op_name(s.op));
    return k;
  }();
  return keywords;
}

std::optional<ir::Op> lower_primitive(std::string_view keyword, PropertyReader& reader, ir::Node& node) {
  for (const PrimitiveSyntax& s : kSyntax) {
    if (keyword != ir::op_name(s.op)) continue;
    node.op = s.op;
    s.read(reader, node);
    return s.op;
  }
  return std::nullopt;
}

}  // namespace sdfc
