#include "driver/quality_overrides.h"

#include <fmt/format.h>

namespace sdfc {

std::string QualityOverrides::describe() const {
  std::string out;
  ir::RenderSettings shown;
  for (const ir::KnobInfo& k : ir::kKnobs) {
    if (!get(k.knob)) continue;
    ir::set_knob(shown, k.knob, *get(k.knob));
    out += fmt::format("{}{}={}", out.empty() ? "" : " ", k.name, ir::knob_value_text(shown, k.knob));
  }
  return out;
}

std::string set_quality_knob(QualityOverrides& o, const std::string& name, const std::string& value) {
  std::optional<ir::Knob> knob = ir::find_knob(name);
  if (!knob) return fmt::format("unknown quality knob '{}'", name);
  std::string error;
  std::optional<double> parsed = ir::parse_knob_value(ir::info(*knob), value, error);
  if (!parsed) return error;
  o.set(*knob, *parsed);
  return "";
}

std::string apply_quality_overrides(ir::RenderSettings& s, const QualityOverrides& o) {
  for (const ir::KnobInfo& k : ir::kKnobs)
    if (o.get(k.knob)) ir::set_knob(s, k.knob, *o.get(k.knob));
  if (s.epsilon >= s.max_distance) return "'epsilon' must be smaller than 'max_distance'";
  return "";
}

}  // namespace sdfc
