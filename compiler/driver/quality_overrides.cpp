#include "driver/quality_overrides.h"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace sdfc {

namespace {

std::optional<double> parse_double(const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<std::uint32_t> parse_count(const std::string& text, std::uint32_t low, std::uint32_t high) {
  auto value = parse_double(text);
  if (!value || *value != std::floor(*value) || *value < low || *value > high) return std::nullopt;
  return static_cast<std::uint32_t>(*value);
}

}  // namespace

bool QualityOverrides::empty() const { return describe().empty(); }

std::string QualityOverrides::describe() const {
  std::string out;
  auto add = [&](std::string_view name, const std::string& value) { out += fmt::format("{}{}={}", out.empty() ? "" : " ", name, value); };
  if (quality) add("quality", std::string(ir::name_of(*quality)));
  if (epsilon) add("epsilon", fmt::format("{}", *epsilon));
  if (epsilon_pixels) add("epsilon_pixels", fmt::format("{}", *epsilon_pixels));
  if (max_steps) add("max_steps", fmt::format("{}", *max_steps));
  if (shadow_steps) add("shadow_steps", fmt::format("{}", *shadow_steps));
  if (max_distance) add("max_distance", fmt::format("{}", *max_distance));
  if (omega) add("omega", fmt::format("{}", *omega));
  if (normals) add("normals", std::string(ir::name_of(*normals)));
  if (precision) add("precision", std::string(ir::name_of(*precision)));
  if (shadows) add("shadows", std::string(ir::name_of(*shadows)));
  if (softness) add("softness", fmt::format("{}", *softness));
  if (ao_samples) add("ambient_occlusion", fmt::format("{}", *ao_samples));
  if (ao_distance) add("ao_distance", fmt::format("{}", *ao_distance));
  return out;
}

std::string set_quality_knob(QualityOverrides& o, const std::string& name, const std::string& value) {
  auto bad = [&](std::string_view expected) { return fmt::format("'{}' expects {}, got '{}'", name, expected, value); };
  if (name == "quality") {
    o.quality = ir::parse_quality(value);
    return o.quality ? "" : bad(ir::choices_text(ir::kQualityNames));
  }
  if (name == "normals") {
    o.normals = ir::parse_normal_estimator(value);
    return o.normals ? "" : bad(ir::choices_text(ir::kNormalEstimatorNames));
  }
  if (name == "precision") {
    o.precision = ir::parse_precision(value);
    return o.precision ? "" : bad(ir::choices_text(ir::kPrecisionNames));
  }
  if (name == "shadows") {
    o.shadows = ir::parse_shadow_kind(value);
    return o.shadows ? "" : bad(ir::choices_text(ir::kShadowKindNames));
  }
  if (name == "max_steps" || name == "shadow_steps" || name == "ambient_occlusion") {
    auto count = parse_count(value, name == "ambient_occlusion" ? 0 : 1, name == "ambient_occlusion" ? 64 : 10000);
    if (!count) return bad(name == "ambient_occlusion" ? "a whole number from 0 to 64" : "a whole number from 1 to 10000");
    (name == "max_steps" ? o.max_steps : name == "shadow_steps" ? o.shadow_steps : o.ao_samples) = *count;
    return "";
  }
  auto number = parse_double(value);
  if (name == "epsilon" || name == "max_distance" || name == "ao_distance" || name == "softness") {
    if (!number || *number <= 0) return bad("a number > 0");
    (name == "epsilon" ? o.epsilon : name == "max_distance" ? o.max_distance : name == "ao_distance" ? o.ao_distance : o.softness) = *number;
    return "";
  }
  if (name == "epsilon_pixels") {
    if (!number || *number < 0) return bad("a number >= 0");
    o.epsilon_pixels = *number;
    return "";
  }
  if (name == "omega") {
    if (!number || *number < 1 || *number > ir::kMaxOmega) return bad(fmt::format("a number in [1, {}]", ir::kMaxOmega));
    o.omega = *number;
    return "";
  }
  return fmt::format("unknown quality knob '{}'", name);
}

std::string apply_quality_overrides(ir::RenderSettings& s, const QualityOverrides& o) {
  if (o.quality) ir::apply_preset(s, *o.quality);
  if (o.epsilon) s.epsilon = *o.epsilon, s.epsilon_from_user = true;
  if (o.epsilon_pixels) s.epsilon_pixels = *o.epsilon_pixels;
  if (o.max_steps) s.max_steps = *o.max_steps;
  if (o.shadow_steps) s.shadow_steps = *o.shadow_steps;
  if (o.max_distance) s.max_distance = *o.max_distance, s.max_distance_from_user = true;
  if (o.omega) s.omega = *o.omega;
  if (o.normals) s.normals = *o.normals;
  if (o.precision) s.precision = *o.precision;
  if (o.shadows) s.shadows = *o.shadows;
  if (o.softness) s.softness = *o.softness;
  if (o.ao_samples) s.ao_samples = *o.ao_samples;
  if (o.ao_distance) s.ao_distance = *o.ao_distance, s.ao_distance_from_user = true;
  if (s.epsilon >= s.max_distance) return "'epsilon' must be smaller than 'max_distance'";
  return "";
}

}  // namespace sdfc
