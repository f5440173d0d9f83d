#include "evaluator.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "dual.h"
#include "primitives.h"
#include "vec.h"

namespace sdfc::reference {

namespace {

template <class T>
struct Value {
  T distance;
  std::uint32_t material;
};

// One evaluation, written once for double and Dual. Each call carries its own
// point, so a hash-consed subtree reached under two transforms is evaluated at
// both points; nothing is cached by node. The DAG is walked as a tree, which is
// fine for the shallow scenes the language produces.
template <class T>
Value<T> eval(const ir::Module& m, ir::NodeId id, const Point<T>& p) {
  const ir::Node& n = m.node(id);
  const auto& k = n.params;
  if (ir::is_primitive(n.op)) return {primitive_distance(n, p), n.material};
  switch (n.op) {
    // CSG picks one operand whole: its distance is the min/max and its material
    // the GPU's choice (same comparisons, same tie side as GLSL's min/max).
    case ir::Op::Union: {
      Value<T> a = eval(m, n.operands[0], p), b = eval(m, n.operands[1], p);
      return a.distance <= b.distance ? a : b;
    }
    case ir::Op::Intersect: {
      Value<T> a = eval(m, n.operands[0], p), b = eval(m, n.operands[1], p);
      return a.distance >= b.distance ? a : b;
    }
    case ir::Op::Subtract: {
      Value<T> a = eval(m, n.operands[0], p), b = eval(m, n.operands[1], p);
      return a.distance >= -b.distance ? a : Value<T>{-b.distance, b.material};
    }
    case ir::Op::Transform: {
      Point<T> q{k[0] * p.x + k[1] * p.y + k[2] * p.z + k[9], k[3] * p.x + k[4] * p.y + k[5] * p.z + k[10],
                 k[6] * p.x + k[7] * p.y + k[8] * p.z + k[11]};
      Value<T> v = eval(m, n.operands[0], q);
      return {v.distance * k[12], v.material};
    }
  }
  assert(false && "unknown op");
  return {T(0), 0};
}

}  // namespace

Sample evaluate(const ir::Module& module, ir::Vec3 p) {
  assert(module.root.valid());
  Point<Dual> x{Dual::variable(p.x, 0), Dual::variable(p.y, 1), Dual::variable(p.z, 2)};
  Value<Dual> v = eval(module, module.root, x);
  return {v.distance.value, {v.distance.grad[0], v.distance.grad[1], v.distance.grad[2]}, v.material};
}

double distance(const ir::Module& module, ir::Vec3 p) {
  assert(module.root.valid());
  return eval(module, module.root, Point<double>{p.x, p.y, p.z}).distance;
}

}  // namespace sdfc::reference
