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
// Operators.
constexpr F kBlend[] = {{"k", 1, true}};
constexpr F kRadius[] = {{"r", 1, true}};
constexpr F kStairs[] = {{"r", 1, true}, {"steps", 1, true}};
constexpr F kThickness[] = {{"t", 1, true}};
constexpr F kElongate[] = {{"h", 3}};
constexpr F kDisplace[] = {{"amplitude"}, {"frequency", 1, true}};
constexpr F kTwist[] = {{"rate"}, {"axis"}};
constexpr F kBend[] = {{"rate"}};
constexpr F kRepeat[] = {{"period", 3}, {"count", 3}};
constexpr F kMirror[] = {{"axes", 3}};
constexpr F kTransform[] = {{"linear", 9}, {"offset", 3}, {"distance_scale", 1, true}};

// Filled in by the primitive catalogue work; every Op must appear exactly once, in enum order.
constexpr OpInfo kOps[] = {
    {Op::Sphere, "sphere", 0, kSphere},
    {Op::Box, "box", 0, kBox},
    {Op::RoundBox, "round_box", 0, {}},
    {Op::BoxFrame, "box_frame", 0, {}},
    {Op::Torus, "torus", 0, kTorus},
    {Op::CappedTorus, "capped_torus", 0, {}},
    {Op::Link, "link", 0, {}},
    {Op::InfiniteCylinder, "infinite_cylinder", 0, {}},
    {Op::Cylinder, "cylinder", 0, {}},
    {Op::RoundedCylinder, "rounded_cylinder", 0, {}},
    {Op::Cone, "cone", 0, {}},
    {Op::CappedCone, "capped_cone", 0, {}},
    {Op::RoundCone, "round_cone", 0, {}},
    {Op::Plane, "plane", 0, kPlane},
    {Op::HexPrism, "hex_prism", 0, {}},
    {Op::TriPrism, "tri_prism", 0, {}},
    {Op::Capsule, "capsule", 0, {}},
    {Op::Ellipsoid, "ellipsoid", 0, {}},
    {Op::Octahedron, "octahedron", 0, {}},
    {Op::Pyramid, "pyramid", 0, {}},
    {Op::Union, "union", 2, {}},
    {Op::Intersect, "intersect", 2, {}},
    {Op::Subtract, "subtract", 2, {}},
    {Op::SmoothUnion, "smooth_union", 2, kBlend},
    {Op::SmoothIntersect, "smooth_intersect", 2, kBlend},
    {Op::SmoothSubtract, "smooth_subtract", 2, kBlend},
    {Op::ChamferUnion, "chamfer_union", 2, kRadius},
    {Op::StairsUnion, "stairs_union", 2, kStairs},
    {Op::Round, "round", 1, kRadius},
    {Op::Onion, "onion", 1, kThickness},
    {Op::Elongate, "elongate", 1, kElongate},
    {Op::Displace, "displace", 1, kDisplace},
    {Op::Twist, "twist", 1, kTwist},
    {Op::Bend, "bend", 1, kBend},
    {Op::Repeat, "repeat", 1, kRepeat},
    {Op::Mirror, "mirror", 1, kMirror},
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
