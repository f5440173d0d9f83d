#include "passes/fit_to_view.h"

#include <algorithm>
#include <cmath>

#include "analysis/bounds.h"

namespace sdfc::passes {

namespace {

double distance(const ir::Vec3& a, const ir::Vec3& b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

}  // namespace

double unit_view_distance() {
  const ir::Camera fallback;
  return distance(fallback.position, fallback.target);
}

ir::Module fit_to_view(const ir::Module& module) {
  ir::Module out = module;
  ir::RenderSettings& s = out.settings;
  const double view = distance(module.camera.position, module.camera.target);
  if (!(view > 0) || !std::isfinite(view)) return out;  // lowering refuses such a camera
  const double factor = view / unit_view_distance();
  if (!s.set_by_user(ir::Knob::epsilon)) s.epsilon *= factor;
  if (!s.set_by_user(ir::Knob::ao_distance)) s.ao_distance *= factor;
  if (!s.set_by_user(ir::Knob::max_distance)) {
    s.max_distance *= factor;
    if (std::optional<analysis::BoundingSphere> extent = analysis::bounded_part_extent(module)) {
      const double far_side = distance(module.camera.position, extent->center) + extent->radius;
      s.max_distance = std::max(s.max_distance, 1.25 * far_side);
    }
  }
  return out;
}

}  // namespace sdfc::passes
