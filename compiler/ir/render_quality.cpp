#include "ir/render_quality.h"

#include <fmt/format.h>

#include "ir/ir.h"

namespace sdfc::ir {

namespace {

template <typename Enum, std::size_t N>
std::optional<Enum> parse_name(const std::array<std::string_view, N>& names, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == name) return static_cast<Enum>(i);
  return std::nullopt;
}

}  // namespace

QualityKnobs preset_knobs(Quality q) {
  switch (q) {
    case Quality::Draft:
      return {1e-3, 0.1, 128, 64, 1.5, NormalEstimator::Tetrahedral};
    case Quality::Balanced:
      return {1e-3, 0.0, 512, 512, 1.0, NormalEstimator::Central};
    case Quality::Exact:
      return {1e-5, 0.0, 2048, 1024, 1.0, NormalEstimator::Central};
  }
  return preset_knobs(Quality::Balanced);
}

void apply_preset(RenderSettings& s, Quality q) {
  QualityKnobs k = preset_knobs(q);
  s.quality = q;
  s.epsilon = k.epsilon;
  s.epsilon_from_user = false;  // the preset's, fitted to the view
  s.epsilon_pixels = k.epsilon_pixels;
  s.max_steps = k.max_steps;
  s.shadow_steps = k.shadow_steps;
  s.omega = k.omega;
  s.normals = k.normals;
}

std::string quality_summary(const RenderSettings& s) {
  std::string out = fmt::format("{}: epsilon {}", name_of(s.quality), s.epsilon);
  if (s.epsilon_pixels > 0) out += fmt::format(" or {} px", s.epsilon_pixels);
  out += fmt::format(", {}/{} steps, omega {}, {} normals, {} shadows", s.max_steps, s.shadow_steps, s.omega,
                     name_of(s.normals), name_of(s.shadows));
  if (s.ao_samples > 0) out += fmt::format(", occlusion {}", s.ao_samples);
  if (s.precision != Precision::Fp32) out += fmt::format(", {} distances", name_of(s.precision));
  return out;
}

std::optional<NormalEstimator> parse_normal_estimator(std::string_view name) {
  if (name == "tetra") return NormalEstimator::Tetrahedral;  // the short form people type
  return parse_name<NormalEstimator>(kNormalEstimatorNames, name);
}
std::optional<ShadowKind> parse_shadow_kind(std::string_view name) { return parse_name<ShadowKind>(kShadowKindNames, name); }
std::optional<Quality> parse_quality(std::string_view name) { return parse_name<Quality>(kQualityNames, name); }

std::optional<Precision> parse_precision(std::string_view name) { return parse_name<Precision>(kPrecisionNames, name); }
std::string_view name_of(Precision p) { return kPrecisionNames[static_cast<std::size_t>(p)]; }
std::string_view name_of(NormalEstimator e) { return kNormalEstimatorNames[static_cast<std::size_t>(e)]; }
std::string_view name_of(ShadowKind k) { return kShadowKindNames[static_cast<std::size_t>(k)]; }
std::string_view name_of(Quality q) { return kQualityNames[static_cast<std::size_t>(q)]; }

}  // namespace sdfc::ir
