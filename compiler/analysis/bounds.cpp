#include "ir/node_fields.h"
#include "analysis/bounds.h"

#include <algorithm>
#include <cmath>

#include "ir/affine.h"
#include "ir/primitives.h"

namespace sdfc::analysis {

namespace {

constexpr BoundingSphere kUnbounded{{}, INFINITY};

// The smallest sphere enclosing both.
BoundingSphere enclose(const BoundingSphere& a, const BoundingSphere& b) {
  if (!a.bounded() || !b.bounded()) return kUnbounded;
  ir::Vec3 d = minus(b.center, a.center);
  double dist = length(d);
  if (dist + b.radius <= a.radius) return a;
  if (dist + a.radius <= b.radius) return b;
  double radius = (dist + a.radius + b.radius) / 2;
  double t = (radius - a.radius) / dist;
  return {{a.center.x + d.x * t, a.center.y + d.y * t, a.center.z + d.z * t}, radius};
}

BoundingSphere grow(BoundingSphere s, double by) {
  s.radius += by;
  return s;
}

BoundingSphere smaller(const BoundingSphere& a, const BoundingSphere& b) { return a.radius <= b.radius ? a : b; }

// Pairwise enclosing spheres grow at every level of a union tree (each
// encloses its children's spheres, not their contents). Keeping each union
// node's centre, its radius is refitted to the farthest operand sphere of the
// whole union tree below it: still enclosing, never larger, and for a
// hierarchy of many small objects much smaller, so more of it is skipped.
// The non-union operands of union node i's tree into operands[i], from its
// operands' lists (`joins(child)`: a union operand whose list is taken in;
// operands precede users, so theirs are known). A tree of more than this
// many (a long unbalanced chain at -O0) counts as one operand, itself, for
// its users, so the lists stay linear in size: false then.
constexpr std::size_t kMaxUnionOperands = 4096;
template <typename Joins>
bool gather_union_operands(const ir::Module& m, std::uint32_t i, std::vector<std::vector<std::uint32_t>>& operands,
                           const Joins& joins) {
  for (ir::NodeId child : m.nodes()[i].operands) {
    if (joins(child))
      operands[i].insert(operands[i].end(), operands[child.index].begin(), operands[child.index].end());
    else
      operands[i].push_back(child.index);
  }
  if (operands[i].size() <= kMaxUnionOperands) return true;
  operands[i].assign(1, i);
  return false;
}

void tighten_union_spheres(const ir::Module& m, std::vector<BoundingSphere>& s) {
  std::vector<std::vector<std::uint32_t>> operands(m.nodes().size());
  auto joins = [&](ir::NodeId child) { return m.node(child).op == ir::Op::Union && s[child.index].bounded(); };
  for (std::uint32_t i = 0; i < m.nodes().size(); ++i) {
    const ir::Node& n = m.nodes()[i];
    if (n.op != ir::Op::Union || !s[i].bounded()) continue;
    if (!gather_union_operands(m, i, operands, joins)) continue;  // keeps its pairwise sphere
    double radius = 0;
    for (std::uint32_t leaf : operands[i]) radius = std::max(radius, length(minus(s[leaf].center, s[i].center)) + s[leaf].radius);
    s[i].radius = std::min(s[i].radius, radius);
  }
}

}  // namespace

bool BoundingSphere::bounded() const { return std::isfinite(radius); }

double union_growth(const ir::Node& n) {
  const double k = n.params[ir::kBlendK];
  switch (n.op) {
    case ir::Op::Union: return 0;
    // A blend lowers the distance by at most k/4 (the polynomial's peak).
    case ir::Op::SmoothUnion: return k / 4;
    case ir::Op::ChamferUnion: return k / 2;
    case ir::Op::StairsUnion: return k;
    // The columns stand where both operands are nearer than r.
    case ir::Op::ColumnsUnion: return k;
    SDFC_PRIMITIVE_CASES case ir::Op::Intersect: case ir::Op::Subtract: case ir::Op::SmoothIntersect:
    case ir::Op::SmoothSubtract: case ir::Op::GrooveSubtract: case ir::Op::TongueUnion: SDFC_UNARY_CASES return INFINITY;
  }
  ir::unhandled_op(n.op);
}

namespace {

// A node without live values.
BoundingSphere fixed_bounding_sphere(const ir::Node& n, std::span<const BoundingSphere> computed) {
  const auto& k = n.params;
  if (ir::is_primitive(n.op)) {
    double r = ir::primitive_facts(n.op).bounding_radius(n);
    return std::isfinite(r) ? BoundingSphere{{}, r} : kUnbounded;
  }
  const BoundingSphere& a = computed[n.operands[0].index];
  const BoundingSphere& b = ir::operand_count(n.op) == 2 ? computed[n.operands[1].index] : kUnbounded;
  switch (n.op) {
    case ir::Op::Union:
    case ir::Op::SmoothUnion:
    case ir::Op::ChamferUnion:
    case ir::Op::StairsUnion:
    case ir::Op::ColumnsUnion: return grow(enclose(a, b), union_growth(n));
    // A groove only removes from the first operand; a tongue adds at most its height to it.
    case ir::Op::GrooveSubtract: return a;
    case ir::Op::TongueUnion: return grow(a, k[ir::at(ir::Op::TongueUnion, "height")]);
    // The result lies inside both operands: either sphere encloses it.
    case ir::Op::Intersect:
    case ir::Op::SmoothIntersect: return smaller(a, b);
    case ir::Op::Subtract:
    case ir::Op::SmoothSubtract: return a;
    case ir::Op::Round: return grow(a, k[ir::at(ir::Op::Round, "r")]);
    case ir::Op::Onion: return grow(a, k[ir::at(ir::Op::Onion, "t")]);
    case ir::Op::Elongate: return grow(a, length(ir::vec3_at(n, ir::kElongateH)));
    case ir::Op::Displace: return grow(a, std::abs(k[ir::at(ir::Op::Displace, "amplitude")]));
    // Rotations about axes through the origin and reflections keep |p|:
    // the origin-centred sphere through the child's farthest point encloses them.
    case ir::Op::Mirror: return a.bounded() ? BoundingSphere{{}, length(a.center) + a.radius} : kUnbounded;
    // So do twists and bends; beyond their guard the distance to a sphere of
    // guard / 2 stands in, set when the child's sphere was taken over its
    // live values' ranges: with the values bound (the interpreter bakes
    // them), the child's sphere can be smaller than that stand-in's, which
    // the node's sphere must still enclose — or an early-out on it skips a
    // value below its distance (the differential tester, seed 225).
    case ir::Op::Twist:
    case ir::Op::Bend: {
      if (!a.bounded()) return kUnbounded;
      return BoundingSphere{{}, std::max(length(a.center) + a.radius, ir::guard(n).sphere_radius)};
    }
    case ir::Op::Repeat: {
      double span2 = 0;
      bool infinite = false;
      for (int axis = 0; axis < 3; ++axis) {
        if (k[ir::kRepeatPeriod + axis] == 0) continue;
        if (k[ir::kRepeatCount + axis] == 0) infinite = true;
        double half = k[ir::kRepeatPeriod + axis] * (k[ir::kRepeatCount + axis] - 1) / 2;
        span2 += half * half;
      }
      // Each copy is the child's cell content, within |c| + r of its cell centre.
      return infinite || !a.bounded() ? kUnbounded : BoundingSphere{{}, std::sqrt(span2) + length(a.center) + a.radius};
    }
    // Every copy is the child's sphere turned about the axis: within
    // (distance of its centre from the axis) + r of the axis point level with it.
    case ir::Op::RepeatPolar: {
      if (!a.bounded()) return kUnbounded;
      const double c[3] = {a.center.x, a.center.y, a.center.z};
      const int axis = static_cast<int>(k[ir::kPolarAxis]);
      ir::Vec3 on_axis{axis == 0 ? c[0] : 0, axis == 1 ? c[1] : 0, axis == 2 ? c[2] : 0};
      return {on_axis, length(minus(a.center, on_axis)) + a.radius};
    }
    case ir::Op::Transform: {
      if (!a.bounded()) return kUnbounded;
      // q = L p + o, so the child's centre c is at L⁻¹(c - o) here; L⁻¹ stretches by at most 1/σmin(L).
      Mat3 l;
      l = ir::transform_linear(n);
      ir::Vec3 centre = mat_vec(inverse(l), minus(a.center, ir::transform_offset(n)));
      return {centre, a.radius / singular_values(l).smallest};
    }
    SDFC_PRIMITIVE_CASES return kUnbounded;
  }
  ir::unhandled_op(n.op);
}

// A live value is taken where it makes the shape largest: sizes at the end of
// their range with the larger magnitude; a live translation at the middle of
// its range, with the sphere grown by half the distance it can travel.
BoundingSphere live_bounding_sphere(const ir::Node& n, const ir::Module& m, std::span<const BoundingSphere> computed) {
  ir::Node fixed = n;
  double travel2 = 0;
  for (int i = 0; i < ir::kMaxParams; ++i) {
    if (n.live[i] == ir::kNotLive) continue;
    const ir::Interval r = ir::field_range(m, n, i);
    fixed.live[i] = ir::kNotLive;
    if (n.op == ir::Op::Transform && i >= 9 && i <= 11) {
      fixed.params[i] = (r.low + r.high) / 2;
      double half = (r.high - r.low) / 2;
      travel2 += half * half;
    } else {
      fixed.params[i] = std::abs(r.high) >= std::abs(r.low) ? r.high : r.low;
    }
  }
  double travel = std::sqrt(travel2);
  // The offset moves the shape in local coordinates; here that is L⁻¹ of it,
  // at most 1/σmin(L) as far (a scale below 1 moves it further).
  if (n.op == ir::Op::Transform && travel > 0) {
    Mat3 l;
    l = ir::transform_linear(n);
    travel /= singular_values(l).smallest;
  }
  return grow(fixed_bounding_sphere(fixed, computed), travel);
}

}  // namespace

BoundingSphere node_bounding_sphere(const ir::Module& m, const ir::Node& n, std::span<const BoundingSphere> computed) {
  return n.has_parameters() ? live_bounding_sphere(n, m, computed) : fixed_bounding_sphere(n, computed);
}

std::vector<BoundingSphere> bounding_spheres(const ir::Module& m) {
  std::vector<BoundingSphere> s;
  s.reserve(m.nodes().size());
  // Operands precede users, so one forward sweep sees every operand first.
  for (const ir::Node& n : m.nodes()) s.push_back(node_bounding_sphere(m, n, s));
  tighten_union_spheres(m, s);
  return s;
}

std::optional<BoundingSphere> bounded_part_extent(const ir::Module& m) {
  return m.root.valid() ? bounded_part_extent(m, bounding_spheres(m)) : std::nullopt;
}

std::optional<BoundingSphere> bounded_part_extent(const ir::Module& m, std::span<const BoundingSphere> spheres) {
  if (!m.root.valid()) return std::nullopt;
  std::vector<BoundingSphere> parts;
  std::vector<ir::NodeId> stack{m.root};
  while (!stack.empty()) {
    const ir::NodeId id = stack.back();
    stack.pop_back();
    if (spheres[id.index].bounded()) {
      parts.push_back(spheres[id.index]);
      continue;
    }
    const ir::Node& node = m.node(id);
    if (node.op == ir::Op::Union)
      for (int i = 0; i < ir::operand_count(node.op); ++i) stack.push_back(node.operands[i]);
  }
  if (parts.empty()) return std::nullopt;
  // Centred on the parts' mean centre, wide enough for each.
  ir::Vec3 sum{};
  for (const BoundingSphere& p : parts) sum = plus(sum, p.center);
  const double n = static_cast<double>(parts.size());
  const ir::Vec3 centre{sum.x / n, sum.y / n, sum.z / n};
  double radius = 0;
  for (const BoundingSphere& p : parts) radius = std::max(radius, length(minus(p.center, centre)) + p.radius);
  return BoundingSphere{centre, radius};
}

namespace {

// bounding_spheres() with each hard union tree's sphere fitted to the whole
// set of its non-union operands' spheres (centred on their box's centre),
// not built pair by pair: the same however the tree is grouped, so every
// node above it gets the same sphere at -O (a balanced tree) and -O0 (the
// chain as written). Looser for two operands, so only the guards use it.
std::vector<BoundingSphere> grouping_free_spheres(const ir::Module& m) {
  std::vector<BoundingSphere> s;
  s.reserve(m.nodes().size());
  std::vector<std::vector<std::uint32_t>> leaves(m.nodes().size());
  auto is_tree_union = [&](const ir::Node& n) { return n.op == ir::Op::Union && !n.has_parameters(); };
  auto joins = [&](ir::NodeId child) { return is_tree_union(m.node(child)); };
  for (std::uint32_t i = 0; i < m.nodes().size(); ++i) {
    const ir::Node& n = m.nodes()[i];
    // Over the limit the pairwise sphere: as grouped (a rare chain of thousands).
    if (!is_tree_union(n) || !gather_union_operands(m, i, leaves, joins)) {
      s.push_back(node_bounding_sphere(m, n, s));
      continue;
    }
    ir::Vec3 low{INFINITY, INFINITY, INFINITY}, high{-INFINITY, -INFINITY, -INFINITY};
    bool bounded = true;
    for (std::uint32_t leaf : leaves[i]) {
      const BoundingSphere& l = s[leaf];
      bounded = bounded && l.bounded();
      if (!bounded) break;
      low = {std::min(low.x, l.center.x - l.radius), std::min(low.y, l.center.y - l.radius), std::min(low.z, l.center.z - l.radius)};
      high = {std::max(high.x, l.center.x + l.radius), std::max(high.y, l.center.y + l.radius), std::max(high.z, l.center.z + l.radius)};
    }
    if (!bounded) {
      s.push_back(kUnbounded);
      continue;
    }
    const ir::Vec3 centre{(low.x + high.x) / 2, (low.y + high.y) / 2, (low.z + high.z) / 2};
    double radius = 0;
    for (std::uint32_t leaf : leaves[i]) radius = std::max(radius, length(minus(s[leaf].center, centre)) + s[leaf].radius);
    s.push_back({centre, radius});
  }
  return s;
}

}  // namespace

std::vector<double> bounding_radii(const ir::Module& module) {
  std::vector<double> r;
  // Spheres that do not depend on how a union tree is grouped, and a
  // union's radius its farthest operand's: -O's balanced tree and -O0's
  // chain give a twist or bend the same guard (and the same field beyond
  // it: the differential tester, seeds 824, 228 and 5991, the last a
  // rounded union under a polar repetition under a bend).
  // A blended union's is that plus how far the blend grows the surface, so a
  // blend with k = 0 (kept at -O0, a union at -O) gets the union's.
  for (const BoundingSphere& s : grouping_free_spheres(module)) r.push_back(s.bounded() ? length(s.center) + s.radius : INFINITY);
  for (std::size_t i = 0; i < module.nodes().size(); ++i) {
    const ir::Node& n = module.nodes()[i];
    const double growth = union_growth(n);
    if (std::isfinite(growth) && !n.has_parameters())
      r[i] = std::min(r[i], std::max(r[n.operands[0].index], r[n.operands[1].index]) + growth);
  }
  return r;
}

std::vector<double> sphere_value_floors(const ir::Module& m) {
  std::vector<double> f(m.nodes().size(), 0.0);
  // Operands precede users, so one forward sweep sees every operand first.
  for (std::size_t i = 0; i < m.nodes().size(); ++i) {
    const ir::Node& n = m.nodes()[i];
    if (ir::is_primitive(n.op)) {
      f[i] = ir::primitive_facts(n.op).sphere_value_floor;
      continue;
    }
    const double a = f[n.operands[0].index];
    const double b = ir::operand_count(n.op) == 2 ? f[n.operands[1].index] : 0.0;
    switch (n.op) {
      // min(a, b) and max(a, b) are at least the smaller operand's bound, and
      // the node's sphere is no nearer than either operand's (union) or is one of them.
      case ir::Op::Union:
      case ir::Op::Intersect:
      case ir::Op::SmoothIntersect: f[i] = std::min(a, b); break;
      // At least the first operand, whose sphere is the node's.
      case ir::Op::Subtract:
      case ir::Op::SmoothSubtract:
      case ir::Op::GrooveSubtract: f[i] = a; break;
      // The value falls by at most a constant c and the sphere grew by c:
      // value >= f D' + f c - c with D' the grown sphere's distance, which is
      // >= D' only when f = 1.
      case ir::Op::SmoothUnion:
      case ir::Op::ChamferUnion:
      case ir::Op::StairsUnion:
      case ir::Op::ColumnsUnion: f[i] = a == 1 && b == 1 ? 1.0 : 0.0; break;
      case ir::Op::TongueUnion:
      case ir::Op::Round:
      case ir::Op::Onion:
      case ir::Op::Displace: f[i] = a == 1 ? 1.0 : 0.0; break;
      // The child at a point no farther from the child's sphere than this
      // one is from the node's (elongation moves it by at most |h|, which the
      // sphere grew by; the others keep the distance to the sphere's centre,
      // which lies on the mirror planes or the axis; twist and bend beyond
      // their guard radius stand in the distance to the child's sphere).
      case ir::Op::Elongate:
      case ir::Op::Twist:
      case ir::Op::Bend:
      case ir::Op::Repeat:
      case ir::Op::Mirror:
      case ir::Op::RepeatPolar: f[i] = a; break;
      // s * child(L p + o): the child's sphere distance at L p + o is at
      // least sigma_min(L) times this node's (see node_bounding_sphere).
      case ir::Op::Transform: {
        Mat3 l;
        l = ir::transform_linear(n);
        f[i] = std::clamp(ir::transform_scale(n) * singular_values(l).smallest * a, 0.0, 1.0);
        // Rounding: a rotation's sigma_min is 1 to within an ulp or two.
        if (f[i] > 1 - 1e-9) f[i] = 1;
        break;
      }
      case ir::Op::Sphere: case ir::Op::Box: case ir::Op::RoundBox: case ir::Op::BoxFrame: case ir::Op::Torus:
      case ir::Op::CappedTorus: case ir::Op::Link: case ir::Op::InfiniteCylinder: case ir::Op::Cylinder:
      case ir::Op::RoundedCylinder: case ir::Op::Cone: case ir::Op::CappedCone: case ir::Op::RoundCone:
      case ir::Op::Plane: case ir::Op::HexPrism: case ir::Op::TriPrism: case ir::Op::Capsule:
      case ir::Op::Ellipsoid: case ir::Op::Octahedron: case ir::Op::Pyramid: break;  // above
    }
  }
  return f;
}

}  // namespace sdfc::analysis
