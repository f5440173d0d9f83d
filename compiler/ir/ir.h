// The scene IR: plain structs in an arena, referred to by integer ids.
// SDF nodes are hash-consed, so identical subtrees are one node. Everything
// downstream of the lowering (passes, codegen, the CPU reference) sees only this.
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "diag/source.h"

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

enum class Op : std::uint8_t {
  // ---- Primitives (leaves), in local coordinates. Parameter layouts and
  // exactness are in ir/primitives.cpp, the one table of them.
  Sphere,
  Box,
  RoundBox,
  BoxFrame,
  Torus,
  CappedTorus,
  Link,
  InfiniteCylinder,
  Cylinder,
  RoundedCylinder,
  Cone,
  CappedCone,
  RoundCone,
  Plane,
  HexPrism,
  TriPrism,
  Capsule,
  Ellipsoid,
  Octahedron,
  Pyramid,
  // ---- Binary CSG: operands[0] is the shape so far, operands[1] the joining one.
  Union,
  Intersect,
  Subtract,
  SmoothUnion,      // params: k (blend radius > 0)
  SmoothIntersect,  // params: k
  SmoothSubtract,   // params: k
  ChamferUnion,     // params: r
  StairsUnion,      // params: r, n (number of steps)
  // ---- Unary: operands[0] is the shape being altered.
  Round,      // d - r; params: r
  Onion,      // |d| - t; params: t
  Elongate,   // child at p - clamp(p, -h, h); params: h.xyz
  Displace,   // d + a·sin(f x)·sin(f y)·sin(f z); params: a, f
  Twist,      // rotate about `axis` by rate·coordinate; params: rate (radians per unit), axis (0 x, 1 y, 2 z)
  Bend,       // rotate the XY plane by rate·x; params: rate (radians per unit)
  Repeat,     // params: period.xyz (0 = axis not repeated), count.xyz (0 = infinite)
  Mirror,     // p.axis = |p.axis| where flagged; params: flags.xyz (0 or 1)
  // operands[0] evaluated at q = L p + o, its distance multiplied by s.
  // params: L row-major [0..8], o [9..11], s [12]. A non-uniform scale keeps s
  // conservative (the smallest scale), so the result is a distance bound.
  Transform,
};

constexpr int kMaxParams = 13;

struct Node {
  Op op = Op::Sphere;
  std::uint32_t material = 0;  // primitives only: index into Module::materials
  std::array<double, kMaxParams> params{};
  std::array<NodeId, 2> operands{};
  friend bool operator==(const Node&, const Node&) = default;
};

int operand_count(Op op);
bool is_primitive(Op op);
const char* op_name(Op op);

struct Material {
  std::string name;
  Vec3 diffuse{0.8, 0.8, 0.8};
  double specular = 0.5;   // weight of the specular highlight
  double shininess = 32;   // Phong exponent
  friend bool operator==(const Material&, const Material&) = default;
};

enum class LightKind : std::uint8_t { Directional, Point };

struct Light {
  LightKind kind = LightKind::Directional;
  Vec3 direction{0, -1, 0};  // directional: unit vector the light travels along
  Vec3 position;             // point
  Vec3 color{1, 1, 1};
  double intensity = 1;
  bool shadows = true;
};

struct Camera {
  Vec3 position{0, 1, -5};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fov_degrees = 60;  // vertical
};

struct RenderSettings {
  std::uint32_t max_steps = 128;
  double epsilon = 0.001;
  double max_distance = 100;
  // Each march step is distance × step_scale: 1 / (the Lipschitz bound of the
  // field), set by the lipschitz pass unless the user chose one.
  double step_scale = 1;
  bool step_scale_from_user = false;
  Vec3 background{0.05, 0.05, 0.08};
};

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
  Span origin(NodeId id) const { return origins_[id.index]; }

  NodeId root;
  std::vector<Material> materials;
  std::vector<Light> lights;
  Camera camera;
  RenderSettings settings;
  Vec3 ambient{0.1, 0.1, 0.1};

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

}  // namespace sdfc::ir
