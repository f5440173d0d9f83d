// Quality knobs from the command line (`sdfr --epsilon 1e-4 --normals
// tetrahedral`, `--quality draft`, the viewer, the sweep): applied to the
// lowered module's render settings before the passes, so they win over the
// scene file. `--quality P` first sets every knob to the preset's value, then
// each knob given beside it overrides.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "ir/ir.h"

namespace sdfc {

struct QualityOverrides {
  std::optional<ir::Quality> quality;
  std::optional<double> epsilon;
  std::optional<double> epsilon_pixels;
  std::optional<std::uint32_t> max_steps;
  std::optional<std::uint32_t> shadow_steps;
  std::optional<double> max_distance;
  std::optional<double> omega;
  std::optional<ir::NormalEstimator> normals;
  std::optional<ir::Precision> precision;
  std::optional<ir::ShadowKind> shadows;
  std::optional<double> softness;
  std::optional<std::uint32_t> ao_samples;
  std::optional<double> ao_distance;

  bool empty() const;
  // "quality=draft epsilon=0.0001 ...": the knobs set, in a fixed order (for
  // tables and file names).
  std::string describe() const;
};

// Returns "" or the first error: a value out of the range the language allows.
std::string apply_quality_overrides(ir::RenderSettings& settings, const QualityOverrides& overrides);

// One knob by its language name ("epsilon", "normals", "quality", ...) from
// its text; "" or an error. The command-line tools and the sweep parse
// through this, so the flag, the property and the sweep agree.
std::string set_quality_knob(QualityOverrides& overrides, const std::string& name, const std::string& value);

}  // namespace sdfc
