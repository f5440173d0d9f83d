// Quality knobs from the command line (`sdfr --epsilon 1e-4 --normals
// tetrahedral`, `--quality draft`, the viewer, the sweep): applied to the
// lowered module's render settings before the passes, so they win over the
// scene file. They apply in the table's order (ir/render_quality.h), as the
// file's do: `--quality P` first sets every knob to the preset's value, then
// each knob given beside it overrides.
#pragma once
#include <array>
#include <optional>
#include <string>

#include "ir/ir.h"

namespace sdfc {

struct QualityOverrides {
  // Each knob's value (a choice's index), checked; nullopt: not given.
  std::array<std::optional<double>, ir::kKnobCount> values;

  void set(ir::Knob k, double value) { values[static_cast<std::size_t>(k)] = value; }
  std::optional<double> get(ir::Knob k) const { return values[static_cast<std::size_t>(k)]; }
  bool empty() const { return describe().empty(); }
  // "quality=draft epsilon=0.0001 ...": the knobs set, in the table's order
  // (for tables and file names).
  std::string describe() const;
};

// Returns "" or the first error: a value out of the range the language allows.
std::string apply_quality_overrides(ir::RenderSettings& settings, const QualityOverrides& overrides);

// One knob by its language name ("epsilon", "normals", "quality", ...) from
// its text; "" or an error. Every tool parses through this, and `render { }`
// checks through the same table, so the flag, the property and the sweep agree.
std::string set_quality_knob(QualityOverrides& overrides, const std::string& name, const std::string& value);

}  // namespace sdfc
