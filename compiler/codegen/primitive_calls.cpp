#include "codegen/primitive_calls.h"

#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "codegen/glsl_literals.h"
#include "ir/op_info.h"

namespace sdfc::codegen {

// Argument order follows each sd_ function in shaders/sdf/; the params are
// laid out in ir/op_info.cpp.
std::string primitive_call(const ir::Node& n, std::string_view p) {
  // Every param's text first, in index order: a TableCapture then records the
  // values in that order whatever order fmt::format evaluates its arguments in.
  std::vector<std::string> t;
  for (const ir::ParamField& field : ir::op_info(n.op).params)
    for (int c = 0; c < field.width; ++c) t.push_back(param_text(n, static_cast<int>(t.size())));
  auto f = [&](int i) { return t.at(static_cast<std::size_t>(i)); };  // a literal, or a live parameter
  auto v2 = [&](int i, int j) { return fmt::format("vec2({}, {})", f(i), f(j)); };
  auto v3 = [&](int i) { return fmt::format("vec3({}, {}, {})", f(i), f(i + 1), f(i + 2)); };
  switch (n.op) {
    case ir::Op::Sphere: return fmt::format("sd_sphere({}, {})", p, f(0));
    case ir::Op::Box: return fmt::format("sd_box({}, {})", p, v3(0));
    case ir::Op::RoundBox: return fmt::format("sd_round_box({}, {}, {})", p, v3(0), f(3));
    case ir::Op::BoxFrame: return fmt::format("sd_box_frame({}, {}, {})", p, v3(0), f(3));
    case ir::Op::Torus: return fmt::format("sd_torus({}, vec2({}, {}))", p, f(0), f(1));
    case ir::Op::CappedTorus:
      return fmt::format("sd_capped_torus({}, {}, {}, {})", p, v2(2, 3), f(0), f(1));
    case ir::Op::Link: return fmt::format("sd_link({}, {}, {}, {})", p, f(0), f(1), f(2));
    case ir::Op::InfiniteCylinder: return fmt::format("sd_infinite_cylinder({}, {})", p, f(0));
    case ir::Op::Cylinder: return fmt::format("sd_cylinder({}, {}, {})", p, f(0), f(1));
    case ir::Op::RoundedCylinder: return fmt::format("sd_rounded_cylinder({}, {}, {}, {})", p, f(0), f(1), f(2));
    case ir::Op::Cone: return fmt::format("sd_cone({}, {}, {})", p, f(0), f(1));
    case ir::Op::CappedCone: return fmt::format("sd_capped_cone({}, {}, {}, {})", p, f(0), f(1), f(2));
    case ir::Op::RoundCone:
      return fmt::format("sd_round_cone({}, {}, {}, {}, {}, {})", p, f(0), f(1), f(2), f(3), v2(4, 5));
    case ir::Op::Plane: return fmt::format("sd_plane({}, {})", p, v3(0));
    case ir::Op::HexPrism: return fmt::format("sd_hex_prism({}, {})", p, v2(0, 1));
    case ir::Op::TriPrism: return fmt::format("sd_tri_prism({}, {})", p, v2(0, 1));
    case ir::Op::Capsule: return fmt::format("sd_capsule({}, {}, {})", p, f(0), f(1));
    case ir::Op::Ellipsoid: return fmt::format("sd_ellipsoid({}, {})", p, v3(0));
    case ir::Op::Octahedron: return fmt::format("sd_octahedron({}, {})", p, f(0));
    case ir::Op::Pyramid: return fmt::format("sd_pyramid({}, {}, {})", p, f(0), f(1));
    SDFC_BINARY_CASES SDFC_UNARY_CASES break;
  }
  throw std::logic_error(fmt::format("internal compiler error: no GLSL for primitive '{}'", ir::op_name(n.op)));
}

// sdg_<name> takes sd_<name>'s arguments.
std::string gradient_call(const ir::Node& n, std::string_view p) {
  if (!gradient_snippet(n.op))
    throw std::logic_error(fmt::format("internal compiler error: no gradient for primitive '{}'", ir::op_name(n.op)));
  return "sdg_" + primitive_call(n, p).substr(3);
}

const char* gradient_snippet(ir::Op op) {
  switch (op) {
    case ir::Op::Sphere: return "gradients/sphere.glsl";
    case ir::Op::Box: return "gradients/box.glsl";
    case ir::Op::RoundBox: return "gradients/round_box.glsl";
    case ir::Op::Torus: return "gradients/torus.glsl";
    case ir::Op::Link: return "gradients/link.glsl";
    case ir::Op::InfiniteCylinder: return "gradients/infinite_cylinder.glsl";
    case ir::Op::Cylinder: return "gradients/cylinder.glsl";
    case ir::Op::RoundedCylinder: return "gradients/rounded_cylinder.glsl";
    case ir::Op::Plane: return "gradients/plane.glsl";
    case ir::Op::Capsule: return "gradients/capsule.glsl";
    case ir::Op::BoxFrame: case ir::Op::CappedTorus: case ir::Op::Cone: case ir::Op::CappedCone:
    case ir::Op::RoundCone: case ir::Op::HexPrism: case ir::Op::TriPrism: case ir::Op::Ellipsoid:
    case ir::Op::Octahedron: case ir::Op::Pyramid: SDFC_BINARY_CASES SDFC_UNARY_CASES return nullptr;
  }
  ir::unhandled_op(op);
}

// Every primitive's function is in sdf/<keyword>.glsl; primitives lead the Op enum, so the op indexes the table.
const char* primitive_snippet(ir::Op op) {
  static const std::vector<std::string> paths = [] {
    std::vector<std::string> out;
    for (const ir::OpInfo& info : ir::all_ops())
      if (ir::is_primitive(info.op)) out.push_back(fmt::format("sdf/{}.glsl", info.name));
    return out;
  }();
  if (ir::is_primitive(op) && static_cast<std::size_t>(op) < paths.size()) return paths[static_cast<std::size_t>(op)].c_str();
  throw std::logic_error(fmt::format("internal compiler error: no GLSL snippet for '{}'", ir::op_name(op)));
}

}  // namespace sdfc::codegen
