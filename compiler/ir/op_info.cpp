#include "ir/op_info.h"

#include <array>
#include <cassert>

namespace sdfc::ir {

namespace {

using F = ParamField;

// Primitive parameter layouts (the DSL's full sizes are halved by the lowering
// where the formula wants half extents).
constexpr F kSphere[] = {{"radius", 1, true}};
constexpr F kBox[] = {{"half_size", 3, true}};
constexpr F kTorus[] = {{"radius", 1, true}, {"tube", 1, true}};
constexpr F kPlane[] = {{"normal", 3}};
constexpr F kRoundBox[] = {{"half_size", 3, true}, {"rounding"}};
constexpr F kBoxFrame[] = {{"half_size", 3, true}, {"half_thickness", 1, true}};
// The arc spans ±half_angle about +z; its sine and cosine, so the GPU needs no trigonometry.
constexpr F kCappedTorus[] = {{"radius", 1, true}, {"tube", 1, true}, {"sin_half_angle"}, {"cos_half_angle"}};
constexpr F kLink[] = {{"half_length"}, {"radius", 1, true}, {"tube", 1, true}};
constexpr F kInfiniteCylinder[] = {{"radius", 1, true}};
constexpr F kCylinder[] = {{"radius", 1, true}, {"half_height", 1, true}};
// The solid cylinder (core) that, grown by `rounding`, gives the shape.
constexpr F kRoundedCylinder[] = {{"core_radius"}, {"core_half_height"}, {"rounding"}};
constexpr F kCone[] = {{"radius", 1, true}, {"height", 1, true}};
constexpr F kCappedCone[] = {{"half_height", 1, true}, {"bottom_radius"}, {"top_radius"}};
// Spheres at y = bottom_y and bottom_y + length; (side_nx, side_ny) is the
// unit normal of the tangent cone's side in the (radial, y) plane.
constexpr F kRoundCone[] = {{"bottom_radius", 1, true}, {"top_radius", 1, true}, {"bottom_y"},
                            {"length", 1, true},        {"side_nx", 1, true},    {"side_ny"}};
constexpr F kPrism[] = {{"apothem", 1, true}, {"half_height", 1, true}};
constexpr F kCapsule[] = {{"half_length"}, {"radius", 1, true}};
constexpr F kEllipsoid[] = {{"radii", 3, true}};
constexpr F kOctahedron[] = {{"radius", 1, true}};
// Quilez's pyramid has a unit base; the shader scales it by `base`.
constexpr F kPyramid[] = {{"base", 1, true}, {"height_over_base", 1, true}};
// Operators.
constexpr F kBlend[] = {{"k"}};  // k = 0 is allowed: the hard operator (checked in the verifier)
constexpr F kRadius[] = {{"r", 1, true}};
constexpr F kRounding[] = {{"r"}};  // r = 0 (a live parameter at its minimum) leaves the shape as is
constexpr F kStairs[] = {{"r", 1, true}, {"steps", 1, true}};
constexpr F kColumns[] = {{"r", 1, true}, {"columns", 1, true}};
constexpr F kGroove[] = {{"depth", 1, true}, {"half_width", 1, true}};
constexpr F kTongue[] = {{"height", 1, true}, {"half_width", 1, true}};
constexpr F kThickness[] = {{"t", 1, true}};
constexpr F kElongate[] = {{"h", 3}};
constexpr F kDisplace[] = {{"amplitude"}, {"frequency", 1, true}};
constexpr F kTwist[] = {{"rate"}, {"axis"}, {"guard_radius"}};
constexpr F kBend[] = {{"rate"}, {"guard_radius"}};
constexpr F kRepeat[] = {{"period", 3}, {"count", 3}};
constexpr F kMirror[] = {{"axes", 3}};
constexpr F kRepeatPolar[] = {{"count", 1, true}, {"axis"}};
constexpr F kTransform[] = {{"linear", 9}, {"offset", 3}, {"distance_scale", 1, true}};

// Every Op must appear exactly once, in enum order.
constexpr OpInfo kOps[] = {
    {Op::Sphere, "sphere", 0, kSphere},
    {Op::Box, "box", 0, kBox},
    {Op::RoundBox, "round_box", 0, kRoundBox},
    {Op::BoxFrame, "box_frame", 0, kBoxFrame},
    {Op::Torus, "torus", 0, kTorus},
    {Op::CappedTorus, "capped_torus", 0, kCappedTorus},
    {Op::Link, "link", 0, kLink},
    {Op::InfiniteCylinder, "infinite_cylinder", 0, kInfiniteCylinder},
    {Op::Cylinder, "cylinder", 0, kCylinder},
    {Op::RoundedCylinder, "rounded_cylinder", 0, kRoundedCylinder},
    {Op::Cone, "cone", 0, kCone},
    {Op::CappedCone, "capped_cone", 0, kCappedCone},
    {Op::RoundCone, "round_cone", 0, kRoundCone},
    {Op::Plane, "plane", 0, kPlane},
    {Op::HexPrism, "hex_prism", 0, kPrism},
    {Op::TriPrism, "tri_prism", 0, kPrism},
    {Op::Capsule, "capsule", 0, kCapsule},
    {Op::Ellipsoid, "ellipsoid", 0, kEllipsoid},
    {Op::Octahedron, "octahedron", 0, kOctahedron},
    {Op::Pyramid, "pyramid", 0, kPyramid},
    {Op::Union, "union", 2, {}},
    {Op::Intersect, "intersect", 2, {}},
    {Op::Subtract, "subtract", 2, {}},
    {Op::SmoothUnion, "smooth_union", 2, kBlend},
    {Op::SmoothIntersect, "smooth_intersect", 2, kBlend},
    {Op::SmoothSubtract, "smooth_subtract", 2, kBlend},
    {Op::ChamferUnion, "chamfer_union", 2, kRadius},
    {Op::StairsUnion, "stairs_union", 2, kStairs},
    {Op::ColumnsUnion, "columns_union", 2, kColumns},
    {Op::GrooveSubtract, "groove_subtract", 2, kGroove},
    {Op::TongueUnion, "tongue_union", 2, kTongue},
    {Op::Round, "round", 1, kRounding},
    {Op::Onion, "onion", 1, kThickness},
    {Op::Elongate, "elongate", 1, kElongate},
    {Op::Displace, "displace", 1, kDisplace},
    {Op::Twist, "twist", 1, kTwist},
    {Op::Bend, "bend", 1, kBend},
    {Op::Repeat, "repeat", 1, kRepeat},
    {Op::Mirror, "mirror", 1, kMirror},
    {Op::RepeatPolar, "repeat_polar", 1, kRepeatPolar},
    {Op::Transform, "transform", 1, kTransform},
};

constexpr bool table_in_enum_order() {
  for (std::size_t i = 0; i < std::size(kOps); ++i)
    if (static_cast<std::size_t>(kOps[i].op) != i) return false;
  return std::size(kOps) == static_cast<std::size_t>(Op::Transform) + 1;
}
static_assert(table_in_enum_order(), "kOps must list every Op once, in enum order");

}  // namespace

const OpInfo& op_info(Op op) { return kOps[static_cast<std::size_t>(op)]; }
std::span<const OpInfo> all_ops() { return kOps; }

}  // namespace sdfc::ir
