// The one table describing every IR op: its name, operand count and parameter
// layout, generated from the op lists in ir/ir.h (SDFC_OPS). The printer,
// verifier and passes read it instead of switching on ops; ir/node_fields.h
// names the fields' offsets from it at compile time.
#pragma once
#include <span>
#include <string_view>

#include "ir/ir.h"

namespace sdfc::ir {

// A run of `width` consecutive params (1, or 3 for a vector) named `name`.
struct ParamField {
  const char* name;
  int width = 1;
  bool positive = false;  // the verifier requires every component > 0
};

struct OpInfo {
  Op op;
  const char* name;  // IR text name; for primitives also the DSL keyword
  int operands;
  std::span<const ParamField> params;
};

namespace op_fields {
using F = ParamField;
// Primitive parameter layouts (the DSL's full sizes are halved by the lowering
// where the formula wants half extents).
inline constexpr F kSphereFields[] = {{"radius", 1, true}};
inline constexpr F kBoxFields[] = {{"half_size", 3, true}};
inline constexpr F kTorusFields[] = {{"radius", 1, true}, {"tube", 1, true}};
inline constexpr F kPlaneFields[] = {{"normal", 3}};
inline constexpr F kRoundBoxFields[] = {{"half_size", 3, true}, {"rounding"}};
inline constexpr F kBoxFrameFields[] = {{"half_size", 3, true}, {"half_thickness", 1, true}};
// The arc spans ±half_angle about +z; its sine and cosine, so the GPU needs no trigonometry.
inline constexpr F kCappedTorusFields[] = {{"radius", 1, true}, {"tube", 1, true}, {"sin_half_angle"}, {"cos_half_angle"}};
inline constexpr F kLinkFields[] = {{"half_length"}, {"radius", 1, true}, {"tube", 1, true}};
inline constexpr F kInfiniteCylinderFields[] = {{"radius", 1, true}};
inline constexpr F kCylinderFields[] = {{"radius", 1, true}, {"half_height", 1, true}};
// The solid cylinder (core) that, grown by `rounding`, gives the shape.
inline constexpr F kRoundedCylinderFields[] = {{"core_radius"}, {"core_half_height"}, {"rounding"}};
inline constexpr F kConeFields[] = {{"radius", 1, true}, {"height", 1, true}};
inline constexpr F kCappedConeFields[] = {{"half_height", 1, true}, {"bottom_radius"}, {"top_radius"}};
// Spheres at y = bottom_y and bottom_y + length; (side_nx, side_ny) is the
// unit normal of the tangent cone's side in the (radial, y) plane.
inline constexpr F kRoundConeFields[] = {{"bottom_radius", 1, true}, {"top_radius", 1, true}, {"bottom_y"},
                                         {"length", 1, true},        {"side_nx", 1, true},    {"side_ny"}};
inline constexpr F kPrismFields[] = {{"apothem", 1, true}, {"half_height", 1, true}};
inline constexpr F kCapsuleFields[] = {{"half_length"}, {"radius", 1, true}};
inline constexpr F kEllipsoidFields[] = {{"radii", 3, true}};
inline constexpr F kOctahedronFields[] = {{"radius", 1, true}};
// Quilez's pyramid has a unit base; the shader scales it by `base`.
inline constexpr F kPyramidFields[] = {{"base", 1, true}, {"height_over_base", 1, true}};
// Operators.
inline constexpr std::span<const F> kNoFields{};
inline constexpr F kBlendFields[] = {{"k"}};  // k = 0 is allowed: the hard operator (checked in the verifier)
inline constexpr F kChamferFields[] = {{"r", 1, true}};
inline constexpr F kRoundingFields[] = {{"r"}};  // r = 0 (a live parameter at its minimum) leaves the shape as is
inline constexpr F kStairsFields[] = {{"r", 1, true}, {"steps", 1, true}};
inline constexpr F kColumnsFields[] = {{"r", 1, true}, {"columns", 1, true}};
inline constexpr F kGrooveFields[] = {{"depth", 1, true}, {"half_width", 1, true}};
inline constexpr F kTongueFields[] = {{"height", 1, true}, {"half_width", 1, true}};
inline constexpr F kThicknessFields[] = {{"t", 1, true}};
inline constexpr F kElongateFields[] = {{"h", 3}};
inline constexpr F kDisplaceFields[] = {{"amplitude"}, {"frequency", 1, true}};
inline constexpr F kTwistFields[] = {{"rate"}, {"axis"}, {"guard_radius"}};
inline constexpr F kBendFields[] = {{"rate"}, {"guard_radius"}};
inline constexpr F kRepeatFields[] = {{"period", 3}, {"count", 3}};
inline constexpr F kMirrorFields[] = {{"axes", 3}};
inline constexpr F kRepeatPolarFields[] = {{"count", 1, true}, {"axis"}};
inline constexpr F kTransformFields[] = {{"linear", 9}, {"offset", 3}, {"distance_scale", 1, true}};
}  // namespace op_fields

inline constexpr OpInfo kOps[] = {
#define SDFC_OP_INFO_0(op, name, fields) {Op::op, name, 0, op_fields::fields},
#define SDFC_OP_INFO_1(op, name, fields) {Op::op, name, 1, op_fields::fields},
#define SDFC_OP_INFO_2(op, name, fields) {Op::op, name, 2, op_fields::fields},
    SDFC_PRIMITIVE_OPS(SDFC_OP_INFO_0) SDFC_BINARY_OPS(SDFC_OP_INFO_2) SDFC_UNARY_OPS(SDFC_OP_INFO_1)
#undef SDFC_OP_INFO_0
#undef SDFC_OP_INFO_1
#undef SDFC_OP_INFO_2
};

constexpr const OpInfo& op_info(Op op) { return kOps[static_cast<std::size_t>(op)]; }
inline std::span<const OpInfo> all_ops() { return kOps; }

// The offset in Node::params of `op`'s field `name`, at compile time: a name
// the op lacks does not compile.
consteval int field_offset(Op op, std::string_view name) {
  int at = 0;
  for (const ParamField& f : op_info(op).params) {
    if (f.name == name) return at;
    at += f.width;
  }
  throw "no such field";  // not a constant expression: the caller's name is wrong
}

}  // namespace sdfc::ir
