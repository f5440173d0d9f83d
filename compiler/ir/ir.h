// The scene IR: plain structs in an arena, referred to by integer ids.
// SDF nodes are hash-consed, so identical subtrees are one node. Everything
// downstream of the lowering (passes, codegen, the CPU reference) sees only this.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "diag/source.h"
#include "ir/live_expr.h"
#include "ir/render_quality.h"

namespace sdfc::ir {

struct NodeId {
  std::uint32_t index = std::numeric_limits<std::uint32_t>::max();
  bool valid() const { return index != std::numeric_limits<std::uint32_t>::max(); }
  friend bool operator==(NodeId, NodeId) = default;
};

struct Vec3 {
  double x = 0, y = 0, z = 0;
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

// THE TABLE of IR ops, by kind: X(Op, IR text name, parameter fields).
// The fields (ir/op_info.h) are runs of Node::params with names; the enum,
// the op table (ir/op_info.h), the named field offsets (ir/node_fields.h)
// and the case groups below are generated from these lists. No switch over
// ops has a `default:`: adding an op fails to compile (-Werror=switch) in
// every switch that must handle it.
//
// Primitives (leaves), in local coordinates. Parameter layouts and exactness
// are in ir/primitives.cpp, the one table of them; names are also the DSL's keywords.
#define SDFC_PRIMITIVE_OPS(X)                              \
  X(Sphere, "sphere", kSphereFields)                       \
  X(Box, "box", kBoxFields)                                \
  X(RoundBox, "round_box", kRoundBoxFields)                \
  X(BoxFrame, "box_frame", kBoxFrameFields)                \
  X(Torus, "torus", kTorusFields)                          \
  X(CappedTorus, "capped_torus", kCappedTorusFields)       \
  X(Link, "link", kLinkFields)                             \
  X(InfiniteCylinder, "infinite_cylinder", kInfiniteCylinderFields) \
  X(Cylinder, "cylinder", kCylinderFields)                 \
  X(RoundedCylinder, "rounded_cylinder", kRoundedCylinderFields) \
  X(Cone, "cone", kConeFields)                             \
  X(CappedCone, "capped_cone", kCappedConeFields)          \
  X(RoundCone, "round_cone", kRoundConeFields)             \
  X(Plane, "plane", kPlaneFields)                          \
  X(HexPrism, "hex_prism", kPrismFields)                   \
  X(TriPrism, "tri_prism", kPrismFields)                   \
  X(Capsule, "capsule", kCapsuleFields)                    \
  X(Ellipsoid, "ellipsoid", kEllipsoidFields)              \
  X(Octahedron, "octahedron", kOctahedronFields)           \
  X(Pyramid, "pyramid", kPyramidFields)
// Binary CSG: operands[0] is the shape so far, operands[1] the joining one.
// Blends take k (0: the hard operator); chamfer a radius r; stairs and
// columns r and a count; hg_sdf's fOpGroove and fOpTongue follow
// operands[1]'s surface across operands[0], which alone stays.
#define SDFC_HARD_BINARY_OPS(X)                            \
  X(Union, "union", kNoFields)                             \
  X(Intersect, "intersect", kNoFields)                     \
  X(Subtract, "subtract", kNoFields)
#define SDFC_BLEND_BINARY_OPS(X)                           \
  X(SmoothUnion, "smooth_union", kBlendFields)             \
  X(SmoothIntersect, "smooth_intersect", kBlendFields)     \
  X(SmoothSubtract, "smooth_subtract", kBlendFields)       \
  X(ChamferUnion, "chamfer_union", kChamferFields)         \
  X(StairsUnion, "stairs_union", kStairsFields)            \
  X(ColumnsUnion, "columns_union", kColumnsFields)         \
  X(GrooveSubtract, "groove_subtract", kGrooveFields)      \
  X(TongueUnion, "tongue_union", kTongueFields)
#define SDFC_BINARY_OPS(X) SDFC_HARD_BINARY_OPS(X) SDFC_BLEND_BINARY_OPS(X)
// Unary: operands[0] is the shape being altered.
//   Round: d - r. Onion: |d| - t. Elongate: the child at p - clamp(p, -h, h).
//   Displace: d + a·sin(f x)·sin(f y)·sin(f z).
//   Twist: the slice at c along `axis` turned by rate·c as `rotate` turns.
//   Bend: the slice at x turned by rate·x about z (a bar along x curves up).
//   Twist and bend: beyond guard_radius from the origin, the distance to the
//   child's bounding sphere stands in (0 = no guard); set by the
//   distortion-guards pass (analysis/bounds.h; ir/node_fields.h, guard()).
//   Repeat: period.xyz (0 = axis not repeated), count.xyz (0 = infinite).
//   Mirror: p.axis = |p.axis| where flagged.
//   RepeatPolar: hg_sdf's pModPolar, the plane across `axis` ((y, z) for x,
//   (x, z) for y, (x, y) for z) cut into `count` equal sectors, the point
//   turned into the one centred on the plane's first axis (angle 0).
//   Transform: operands[0] at q = L p + o, its distance multiplied by s; a
//   non-uniform scale keeps s conservative (the smallest scale), so the
//   result is a distance bound.
#define SDFC_UNARY_OPS(X)                                  \
  X(Round, "round", kRoundingFields)                       \
  X(Onion, "onion", kThicknessFields)                      \
  X(Elongate, "elongate", kElongateFields)                 \
  X(Displace, "displace", kDisplaceFields)                 \
  X(Twist, "twist", kTwistFields)                          \
  X(Bend, "bend", kBendFields)                             \
  X(Repeat, "repeat", kRepeatFields)                       \
  X(Mirror, "mirror", kMirrorFields)                       \
  X(RepeatPolar, "repeat_polar", kRepeatPolarFields)       \
  X(Transform, "transform", kTransformFields)
#define SDFC_OPS(X) SDFC_PRIMITIVE_OPS(X) SDFC_BINARY_OPS(X) SDFC_UNARY_OPS(X)

enum class Op : std::uint8_t {
#define SDFC_OP_ENUM(op, ...) op,
  SDFC_OPS(SDFC_OP_ENUM)
#undef SDFC_OP_ENUM
};

// Case labels for every op of a kind, for switches that treat them alike:
//   switch (n.op) { SDFC_PRIMITIVE_CASES return leaf(n); ... }
#define SDFC_OP_CASE(op, ...) case ::sdfc::ir::Op::op:
#define SDFC_PRIMITIVE_CASES SDFC_PRIMITIVE_OPS(SDFC_OP_CASE)
#define SDFC_BINARY_CASES SDFC_BINARY_OPS(SDFC_OP_CASE)
#define SDFC_UNARY_CASES SDFC_UNARY_OPS(SDFC_OP_CASE)

constexpr int kMaxParams = 13;
using Params = std::array<double, kMaxParams>;  // a node's fields, laid out by its op (op_info.h)

// The spacing of 32-bit floats in [1, 2): x's float neighbours are about
// |x| · kFloatSpacing away. The shader's hit tolerance never goes below
// kHitSpacings of them at the point (shaders/tolerances.glsl, which spells
// the same numbers in GLSL).
constexpr double kFloatSpacing = 0x1p-23;
constexpr double kHitSpacings = 16;

// The largest magnitude a number the shader computes with may have: the
// distance formulas square coordinates and sizes (length(), dot()), and a
// 32-bit float overflows above 3.4e38, so 1e18 leaves room for a sum of
// three squares and more. Checked where values combine (analysis/representable.h).
constexpr double kLargestMagnitude = 1e18;

struct Node {
  Op op = Op::Sphere;
  std::uint32_t material = 0;  // primitives only: index into Module::materials
  Params params{};
  // A live value drives params[i] when live[i] != kNotLive: its value is then
  // (the expression Module::exprs[live[i]]) × params[i], so the lowering's unit
  // conversions (full size → half size, degrees → radians) stay factors.
  std::array<ExprId, kMaxParams> live = filled_not_live();
  std::array<NodeId, 2> operands{};
  friend bool operator==(const Node&, const Node&) = default;

  bool has_parameters() const {
    for (ExprId e : live)
      if (e != kNotLive) return true;
    return false;
  }

 private:
  static constexpr std::array<ExprId, kMaxParams> filled_not_live() {
    std::array<ExprId, kMaxParams> a{};
    for (auto& e : a) e = kNotLive;
    return a;
  }
};

// A `param` declaration: a value that stays a push constant, so it can change
// without recompiling (the viewer's sliders). Everything else is baked in.
// What drives a parameter: the user (a `param`, or a viewer's slider), or the
// clock (`time` in seconds and `frame`, from the scene's `animation`).
enum class ParameterRole : std::uint8_t { User, Time, Frame };

struct Parameter {
  std::string name;
  double value = 0;  // the default; the runtime may push another in [min, max]
  double min = 0, max = 0;
  ParameterRole role = ParameterRole::User;
  friend bool operator==(const Parameter&, const Parameter&) = default;
};

// `animation { duration 4; fps 30; loop on }`: the interval `time` takes,
// which every analysis of a value that reads it covers, and the frames a
// renderer steps through.
struct Animation {
  double duration = 0;  // seconds; 0: no animation block (`time` is then an unknown name)
  double fps = 30;
  bool loop = true;  // the last instant is the first again: left out of the frames
  bool declared() const { return duration > 0; }
  // Frames to render, at time frame / fps.
  std::uint32_t frames() const {
    const auto n = static_cast<std::uint32_t>(std::llround(duration * fps));
    return loop ? std::max(n, 1u) : n + 1;
  }
  friend bool operator==(const Animation&, const Animation&) = default;
};
constexpr double kMaxAnimationSeconds = 86'400;  // a day
constexpr double kMaxAnimationFps = 1'000;

constexpr std::size_t kMaxParameters = 16;  // floats in the push-constant block (interface.h)
// Beyond these a scene is refused with an error, before it can take minutes
// to compile (grammar/reference.md's limits). Objects count every block that
// is one, groups included, so they bound every list too.
constexpr std::size_t kMaxObjects = 100'000;
constexpr std::size_t kMaxLights = 1'024;  // each is straight-line shading code
// The most sectors of one polar repetition (grammar/reference.md's limit): at
// 1 024 a sector is 0.006 radians, past what a ring of objects needs.
constexpr double kMaxPolarCount = 1'024;
// The most copies `repeat_count` may ask for on one axis: repeat_axis_limited's
// (n - 1) / 2 stays exact in a 32-bit float, and a million copies reach beyond
// any view.
constexpr double kMaxRepeatCount = 1'000'000;

int operand_count(Op op);
bool is_primitive(Op op);
const char* op_name(Op op);
// After a switch that handles every op: reached only for a value outside the
// enum (memory corruption), so it stops the program with the op's number.
[[noreturn]] void unhandled_op(Op op);

struct Material {
  std::string name;
  Vec3 diffuse{0.8, 0.8, 0.8};
  double specular = 0.5;   // weight of the specular highlight
  double shininess = 32;   // Phong exponent
  // Where a field is live, the expression the shader computes for it (the
  // value above is then the one at the parameters' defaults): diffuse x y z,
  // specular, shininess (kMaterialDiffuse, ...).
  std::array<ExprId, 5> live{kNotLive, kNotLive, kNotLive, kNotLive, kNotLive};
  friend bool operator==(const Material&, const Material&) = default;
};
inline constexpr int kMaterialDiffuse = 0, kMaterialSpecular = 3, kMaterialShininess = 4;
// Field i of a material or light, in the order of its `live` array.
double& material_field(Material& m, int i);
double& light_field(struct Light& l, int i);

enum class LightKind : std::uint8_t { Directional, Point };

struct Light {
  LightKind kind = LightKind::Directional;
  Vec3 direction{0, -1, 0};  // directional: unit vector the light travels along (a live one: any length, normalized by the shader)
  Vec3 position;             // point
  Vec3 color{1, 1, 1};
  double intensity = 1;
  bool shadows = true;
  // Live fields, as Material::live: the direction (or the position) x y z,
  // the colour x y z, the intensity (kLightVector, ...).
  std::array<ExprId, 7> live{kNotLive, kNotLive, kNotLive, kNotLive, kNotLive, kNotLive, kNotLive};
};
inline constexpr int kLightVector = 0, kLightColor = 3, kLightIntensity = 6;

struct Camera {
  Vec3 position{0, 1, -5};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fov_degrees = 60;  // vertical
  friend bool operator==(const Camera&, const Camera&) = default;
};

// The defaults are the `balanced` preset's (ir/render_quality.cpp).
struct RenderSettings {
  // The quality knobs (ir/render_quality.h, SDFC_QUALITY_KNOBS), at their
  // defaults: the `balanced` preset's. `quality` is the preset the knobs
  // started from. Hits: d < max(epsilon, epsilon_pixels · t · (the pixel's
  // angle)). `omega`: over-relaxed sphere tracing (Keinert et al. 2014), each
  // step omega × the safe one. `ao_samples` field samples along the normal up
  // to `ao_distance`. `step_scale`: each march step is distance × step_scale,
  // 1 / (the Lipschitz bound of the field) unless the user chose one.
#define SDFC_KNOB_MEMBER(member, name, type, fallback, ...) type member = fallback;
  SDFC_QUALITY_KNOBS(SDFC_KNOB_MEMBER)
#undef SDFC_KNOB_MEMBER
  // The knobs the file's render {} or a flag set (bit i: Knob i); an unset
  // length follows the view (passes/fit_to_view.h), an unset step_scale the
  // Lipschitz bound.
  std::uint32_t set_by_user_bits = 0;
  bool set_by_user(Knob k) const { return set_by_user_bits >> static_cast<unsigned>(k) & 1; }
  Vec3 background{0.05, 0.05, 0.08};
};
static_assert(kKnobCount <= 32, "RenderSettings::set_by_user_bits holds a bit per knob");

// Where a node first came from, for diagnostics and generated-code comments.
struct NodeOrigin {
  Span span;
};

class Module {
 public:
  // Returns the existing id when an identical node exists (hash-consing).
  NodeId add(const Node& node, Span origin = {});
  const Node& node(NodeId id) const { return nodes_[id.index]; }
  const std::vector<Node>& nodes() const { return nodes_; }
  // Edits every node in place, keeping ids (no merging): for binding parameters.
  void rebind_nodes(const std::function<void(Node&)>& edit);
  Span origin(NodeId id) const { return origins_[id.index]; }

  NodeId root;
  std::vector<Material> materials;
  std::vector<Parameter> parameters;  // slot i is the push constant params[i]
  Animation animation;
  LiveExprs exprs;                    // what the nodes' live fields compute from the parameters
  std::vector<Light> lights;
  Camera camera;
  RenderSettings settings;
  Vec3 ambient{0.1, 0.1, 0.1};
  // Live components of the ambient light and of settings.background (as
  // Material::live: the values are then those at the parameters' defaults).
  std::array<ExprId, 3> ambient_live{kNotLive, kNotLive, kNotLive};
  std::array<ExprId, 3> background_live{kNotLive, kNotLive, kNotLive};
  // World coordinates = these coordinates + world_origin. The camera-relative
  // pass moves the origin to the camera, so the shader's floats are small
  // where the picture needs them; zero straight from the front end.
  Vec3 world_origin;

 private:
  struct NodeHash {
    std::size_t operator()(const Node& n) const;
  };
  std::vector<Node> nodes_;
  std::vector<Span> origins_;
  std::unordered_map<Node, NodeId, NodeHash> interned_;  // lookup only, never iterated
};

// Copies everything but the SDF nodes, which passes rebuild.
Module copy_without_nodes(const Module& m);

// The module with every parameter-driven value replaced by a constant: the
// parameter's value from `values` (by slot) times the node's factor. Node ids
// are kept, so per-node analyses of the result index the original.
Module bind_parameters(const Module& m, const std::vector<double>& values);
// Every value node field i can take over the parameters' ranges (a
// constant's interval is the constant).
Interval field_range(const Module& m, const Node& n, int i);
// Every live field at whichever end of its range has the larger magnitude:
// the conservative values for the Lipschitz analyses.
Module bind_at_extremes(const Module& m);

// Which nodes the root reaches, by NodeId::index (all false without a root).
// Operands precede users in the arena, so one backward sweep finds them.
std::vector<bool> reachable_nodes(const Module& m);

// A cheap primitive (PrimitiveFacts::cheap) under nothing but translations:
// the union early-outs evaluate it rather than test its bounding sphere
// first, which would cost about as much. Camera-relative compilation places
// every object, so this decides most leaves. Measured on the H200
// (compare-builds-on-device.sh): a guard per translated sphere or box cost
// up to 30 % on small scenes; rotated or dearer shapes keep theirs.
bool is_cheap_placed_primitive(const Module& m, NodeId id);
std::vector<double> default_parameter_values(const Module& m);

}  // namespace sdfc::ir
