// Emits the scene's SDF with its gradient, for `normals analytic`:
//   vec4 scene_gradient(vec3 p, float h)  // (distance, d distance / d p)
// by forward-mode differentiation written into the generated code. Every
// point variable carries its Jacobian with respect to the world point (a
// constant matrix through transforms, a local one through mirror, elongate,
// twist and bend); every distance carries its gradient, which the operators
// pick or blend as they pick or blend distances (shaders/gradients/).
// Primitives with a gradient in shaders/gradients/ are exact; any other is
// differenced alone, by the tetrahedral rule at step h mapped through its
// Jacobian: four evaluations of that one primitive, not of the scene.
#pragma once
#include <functional>
#include <optional>
#include <set>
#include <string>

#include "ir/ir.h"

namespace sdfc::codegen {

struct GradientFunction {
  std::string text;                // the function
  std::set<std::string> snippets;  // shaders/ files it calls, besides those of scene_distance
};

struct GradientOptions {
  bool instrument = false;  // count primitive evaluations (benchmarks), as scene_distance does
  bool early_outs = false;  // skip union operands whose bounding sphere cannot win
};

// `describe` as for emit_sdf_functions (a "line N" comment, or "").
GradientFunction emit_gradient_function(const ir::Module& module, const std::function<std::string(ir::NodeId)>& describe,
                                        const GradientOptions& options);

}  // namespace sdfc::codegen
