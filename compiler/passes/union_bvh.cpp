#include "passes/union_bvh.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "analysis/bounds.h"

namespace sdfc::passes {

namespace {

class BvhBuilder {
 public:
  explicit BvhBuilder(const ir::Module& in) : in_(in), out_(ir::copy_without_nodes(in)), mapped_(in.nodes().size()) {}

  ir::Module run() {
    out_.root = map(in_.root);
    return std::move(out_);
  }

 private:
  ir::NodeId add(const ir::Node& n, Span origin) {
    ir::NodeId id = out_.add(n, origin);
    while (spheres_.size() < out_.nodes().size()) spheres_.push_back(analysis::node_bounding_sphere(out_, out_.nodes()[spheres_.size()], spheres_));
    return id;
  }

  // Old id → new id; operands are mapped first (the arena is topological, so
  // recursion depth is bounded by the scene's nesting, not its size, except
  // through union chains, which are collected iteratively below).
  ir::NodeId map(ir::NodeId old) {
    if (mapped_[old.index].valid()) return mapped_[old.index];
    const ir::Node& n = in_.node(old);
    ir::NodeId result;
    if (n.op == ir::Op::Union) {
      result = union_cluster(old);
    } else {
      ir::Node copy = n;
      for (int k = 0; k < ir::operand_count(n.op); ++k) copy.operands[k] = map(n.operands[k]);
      result = add(copy, in_.origin(old));
    }
    mapped_[old.index] = result;
    return result;
  }

  // The operands of the maximal tree of unions rooted at `root`, left to right.
  std::vector<ir::NodeId> leaves_of(ir::NodeId root) const {
    std::vector<ir::NodeId> leaves, stack{root};
    while (!stack.empty()) {
      ir::NodeId id = stack.back();
      stack.pop_back();
      const ir::Node& n = in_.node(id);
      if (n.op == ir::Op::Union) {
        stack.push_back(n.operands[1]);
        stack.push_back(n.operands[0]);
      } else {
        leaves.push_back(id);
      }
    }
    return leaves;
  }

  ir::NodeId union_cluster(ir::NodeId root) {
    std::vector<ir::NodeId> leaves;
    for (ir::NodeId leaf : leaves_of(root)) leaves.push_back(map(leaf));
    Span origin = in_.origin(root);
    if (leaves.size() < kMinBvhLeaves) return chain(leaves, origin);
    std::vector<ir::NodeId> unbounded, bounded;
    for (ir::NodeId id : leaves) (spheres_[id.index].bounded() ? bounded : unbounded).push_back(id);
    if (!bounded.empty()) unbounded.push_back(build(bounded, origin));
    return chain(unbounded, origin);
  }

  ir::NodeId chain(const std::vector<ir::NodeId>& ids, Span origin) {
    ir::NodeId acc = ids.front();
    for (std::size_t i = 1; i < ids.size(); ++i) acc = join(acc, ids[i], origin);
    return acc;
  }

  ir::NodeId join(ir::NodeId a, ir::NodeId b, Span origin) {
    if (a == b) return a;  // union(x, x) = x
    ir::Node u;
    u.op = ir::Op::Union;
    u.operands = {a, b};
    return add(u, origin);
  }

  // Median split along the widest axis of the sphere centres; deterministic
  // (ties keep source order).
  ir::NodeId build(std::vector<ir::NodeId> ids, Span origin) {
    if (ids.size() == 1) return ids[0];
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (ir::NodeId id : ids) {
      const ir::Vec3& c = spheres_[id.index].center;
      const double v[3] = {c.x, c.y, c.z};
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v[a]), hi[a] = std::max(hi[a], v[a]);
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
    auto coordinate = [&](ir::NodeId id) {
      const ir::Vec3& c = spheres_[id.index].center;
      return axis == 0 ? c.x : axis == 1 ? c.y : c.z;
    };
    std::stable_sort(ids.begin(), ids.end(), [&](ir::NodeId a, ir::NodeId b) { return coordinate(a) < coordinate(b); });
    std::size_t half = ids.size() / 2;
    std::vector<ir::NodeId> left(ids.begin(), ids.begin() + static_cast<long>(half)), right(ids.begin() + static_cast<long>(half), ids.end());
    // Sequenced: argument evaluation order is unspecified (gcc and clang
    // differ), and node ids must be the same whichever compiled us.
    const ir::NodeId lower = build(std::move(left), origin);
    const ir::NodeId upper = build(std::move(right), origin);
    return join(lower, upper, origin);
  }

  const ir::Module& in_;
  ir::Module out_;
  std::vector<ir::NodeId> mapped_;
  std::vector<analysis::BoundingSphere> spheres_;  // for out_'s nodes
};

}  // namespace

ir::Module build_union_bvh(const ir::Module& module) { return BvhBuilder(module).run(); }

}  // namespace sdfc::passes
