#include "lower/settings_blocks.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "ir/affine.h"

namespace sdfc {

void lower_camera(const ast::Block& b, PropertyReader& r, ir::Camera& c, Diagnostics& diags) {
  c.position = r.vec3("position", c.position);
  c.target = r.vec3("target", c.target);
  c.up = r.vec3("up", c.up, Constraint::NonZero);
  c.fov_degrees = r.number_in("fov", c.fov_degrees, 0, 180, true, true);
  r.finish();
  ir::Vec3 forward{c.target.x - c.position.x, c.target.y - c.position.y, c.target.z - c.position.z};
  double fl = length(forward);
  if (!(fl > 0)) {
    diags.error(DiagnosticCode::InconsistentValues, b.keyword_span, "camera 'position' and 'target' are the same point");
    return;
  }
  ir::Vec3 f = normalize(forward), u = normalize(c.up);
  double cosine = std::abs(f.x * u.x + f.y * u.y + f.z * u.z);
  if (cosine > 1 - 1e-9) diags.error(DiagnosticCode::InconsistentValues, b.keyword_span, "camera 'up' is parallel to the view direction");
}

void lower_render(const ast::Block& b, PropertyReader& r, ir::RenderSettings& s, std::array<ir::ExprId, 3>& background_live,
                  Diagnostics& diags) {
  // Every quality knob from the one table, in its order: the preset first,
  // so the knobs set beside it override it wherever they stand.
  for (const ir::KnobInfo& k : ir::kKnobs) {
    std::optional<double> value;
    if (k.kind == ir::KnobKind::Choice) {
      const std::size_t index = r.choice(k.name, static_cast<std::size_t>(ir::knob_value(s, k.knob)), k.choices);
      if (r.has(k.name)) value = static_cast<double>(index);
    } else {
      value = r.checked_number(k.name, k.kind == ir::KnobKind::Count ? "one whole number" : "one number",
                               [&k](double v) { return ir::knob_value_problem(k, v); });
    }
    if (value) ir::set_knob(s, k.knob, *value);
  }
  put_live(s.background, background_live, r.live_vec3("background", s.background, Constraint::NonNegative, true));
  r.finish();
  if (s.epsilon >= s.max_distance) diags.error(DiagnosticCode::InconsistentValues, b.keyword_span, "render 'epsilon' must be smaller than 'max_distance'");
}

void lower_animation(const ast::Block& b, PropertyReader& r, ir::Animation& a, Diagnostics& diags) {
  if (!r.has("duration")) {
    diags.error(DiagnosticCode::MissingValue, b.keyword_span, "'animation' needs a 'duration' in seconds, e.g. 'animation { duration 4 }'");
    r.finish();
    return;
  }
  const std::size_t errors_before = diags.error_count();
  a.duration = r.number_in("duration", 1, 0, ir::kMaxAnimationSeconds, true, false);
  a.fps = r.number_in("fps", a.fps, 0, ir::kMaxAnimationFps, true, false);
  a.loop = r.on_off("loop", a.loop);
  r.finish();
  if (diags.error_count() != errors_before) a.duration = 0;
}

ir::Light lower_light(const ast::Block& b, PropertyReader& r, Diagnostics& diags) {
  ir::Light l;
  // Every field may be live: the shader reads the expression, the IR keeps the value at the defaults.
  auto put = [&](int at, const std::array<Scalar, 3>& v) {
    for (int i = 0; i < 3; ++i) ir::light_field(l, at + i) = v[i].value, l.live[at + i] = v[i].live;
  };
  if (b.keyword == "directional_light") {
    l.kind = ir::LightKind::Directional;
    const std::array<Scalar, 3> direction = r.live_vec3("direction", {-0.5, -1, 0.5}, Constraint::NonZero);
    put(ir::kLightVector, direction);
    // A live direction stays as written: the shader normalizes it (and bind_parameters does).
    if (std::none_of(direction.begin(), direction.end(), [](const Scalar& d) { return d.is_live(); }))
      l.direction = normalize(l.direction);
  } else {
    l.kind = ir::LightKind::Point;
    put(ir::kLightVector, r.live_vec3("position", {0, 5, 0}));
  }
  const std::array<Scalar, 3> color = r.live_vec3("color", l.color, Constraint::NonNegative, true);
  put(ir::kLightColor, color);
  const Scalar intensity = r.scalar("intensity", l.intensity, Constraint::NonNegative);
  l.intensity = intensity.value, l.live[ir::kLightIntensity] = intensity.live;
  // The shader multiplies them: the product must stay a finite 32-bit float, for every value in range.
  double brightest = 0;
  for (const Scalar& c : color) brightest = std::max(brightest, r.range_of(c).high);
  if (double radiance = brightest * r.range_of(intensity).high; radiance > ir::kLargestMagnitude) {
    const ast::Property* at = r.find("intensity") ? r.find("intensity") : r.find("color");
    diags.error(DiagnosticCode::ShadingOverflow, at ? at->span : b.keyword_span,
                 fmt::format("the light's color times its intensity is {:.3g}, beyond what the GPU's 32-bit floats "
                             "can shade with (keep it <= {:.0e})",
                             radiance, ir::kLargestMagnitude));
  }
  l.shadows = r.on_off("shadows", l.shadows);
  r.finish();
  return l;
}

}  // namespace sdfc
