#include "codegen/primitive_calls.h"

#include <stdexcept>

#include <fmt/format.h>

#include "codegen/glsl_literals.h"

namespace sdfc::codegen {

std::string primitive_call(const ir::Node& n, std::string_view p) {
  const auto& k = n.params;
  switch (n.op) {
    case ir::Op::Sphere: return fmt::format("sd_sphere({}, {})", p, float_literal(k[0]));
    case ir::Op::Box: return fmt::format("sd_box({}, {})", p, vec3_literal(k[0], k[1], k[2]));
    case ir::Op::Torus: return fmt::format("sd_torus({}, vec2({}, {}))", p, float_literal(k[0]), float_literal(k[1]));
    case ir::Op::Plane: return fmt::format("sd_plane({}, {})", p, vec3_literal(k[0], k[1], k[2]));
    default: break;
  }
  throw std::logic_error(fmt::format("internal compiler error: no GLSL for primitive '{}'", ir::op_name(n.op)));
}

const char* primitive_snippet(ir::Op op) {
  switch (op) {
    case ir::Op::Sphere: return "sdf/sphere.glsl";
    case ir::Op::Box: return "sdf/box.glsl";
    case ir::Op::Torus: return "sdf/torus.glsl";
    case ir::Op::Plane: return "sdf/plane.glsl";
    default: break;
  }
  throw std::logic_error(fmt::format("internal compiler error: no GLSL snippet for '{}'", ir::op_name(op)));
}

}  // namespace sdfc::codegen
