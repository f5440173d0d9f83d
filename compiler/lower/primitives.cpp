#include "lower/primitives.h"

#include "ir/affine.h"
#include "ir/op_info.h"

namespace sdfc {

namespace {

using Reader = void (*)(PropertyReader&, ir::Node&);

struct PrimitiveSyntax {
  ir::Op op;
  Reader read;
};

void sphere(PropertyReader& r, ir::Node& n) { n.params[0] = r.number("radius", 1, Constraint::Positive); }

// `size` is the full edge length; the IR holds half extents.
void box(PropertyReader& r, ir::Node& n) {
  ir::Vec3 size = r.vec3("size", {1, 1, 1}, Constraint::Positive, true);
  n.params[0] = size.x / 2, n.params[1] = size.y / 2, n.params[2] = size.z / 2;
}

void torus(PropertyReader& r, ir::Node& n) {
  n.params[0] = r.number("radius", 1, Constraint::Positive);
  n.params[1] = r.number("tube", 0.25, Constraint::Positive);
}

void plane(PropertyReader& r, ir::Node& n) {
  ir::Vec3 normal = normalize(r.vec3("normal", {0, 1, 0}, Constraint::NonZero));
  n.params[0] = normal.x, n.params[1] = normal.y, n.params[2] = normal.z;
}

const PrimitiveSyntax kSyntax[] = {
    {ir::Op::Sphere, sphere},
    {ir::Op::Box, box},
    {ir::Op::Torus, torus},
    {ir::Op::Plane, plane},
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
