// The scene's settings blocks, apart from its SDF: `camera`, `render` (the
// quality knobs, from their one table, and the background), the lights and
// `animation`.
// Each reads one block into the module's settings; what spans blocks (one
// camera, the light count) is checked by the lowering (lower.cpp).
#pragma once
#include "diag/diagnostics.h"
#include "ir/ir.h"
#include "lower/property_reader.h"
#include "syntax/ast.h"

namespace sdfc {

void lower_camera(const ast::Block& b, PropertyReader& r, ir::Camera& camera, Diagnostics& diags);
void lower_render(const ast::Block& b, PropertyReader& r, ir::RenderSettings& settings, std::array<ir::ExprId, 3>& background_live,
                  Diagnostics& diags);
ir::Light lower_light(const ast::Block& b, PropertyReader& r, Diagnostics& diags);
// `animation { duration; fps; loop }`; leaves `animation` undeclared after an error.
void lower_animation(const ast::Block& b, PropertyReader& r, ir::Animation& animation, Diagnostics& diags);

}  // namespace sdfc
