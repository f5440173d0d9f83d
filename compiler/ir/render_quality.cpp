#include "ir/render_quality.h"

#include <charconv>
#include <cmath>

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

// A bound for people: whole numbers plainly (1000000, not 1e+06).
std::string number_text(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return fmt::format("{}", static_cast<long long>(v));
  if (v == kMaxLength) return "1e30";
  return fmt::format("{}", v);
}

constexpr std::uint32_t bit(Knob k) { return 1u << static_cast<unsigned>(k); }

static_assert(kNormalEstimatorNames.size() == static_cast<std::size_t>(NormalEstimator::Analytic) + 1);
static_assert(kShadowKindNames.size() == static_cast<std::size_t>(ShadowKind::Soft) + 1);
static_assert(kPrecisionNames.size() == static_cast<std::size_t>(Precision::Fp16) + 1);
static_assert(kQualityNames.size() == static_cast<std::size_t>(Quality::Exact) + 1);

}  // namespace

std::optional<Knob> find_knob(std::string_view name) {
  for (const KnobInfo& k : kKnobs)
    if (k.name == name) return k.knob;
  return std::nullopt;
}

std::string too_large_message(std::string_view name, double value) {
  return fmt::format("'{}' value {} is too large (the GPU computes in 32-bit floats; keep |value| <= {})", name, value,
                     number_text(kMaxLength));
}

std::string knob_value_problem(const KnobInfo& k, double v) {
  if (!std::isfinite(v) || std::abs(v) > kMaxLength) return "is too large";
  if (k.kind == KnobKind::Count) {
    if (v != std::floor(v) || v < k.low || v > k.high)
      return fmt::format("must be a whole number from {} to {}", number_text(k.low), number_text(k.high));
    return "";
  }
  const bool low_open = k.ends == Ends::OpenLow, high_open = k.ends == Ends::OpenHigh;
  const bool in = (low_open ? v > k.low : v >= k.low) && (high_open ? v < k.high : v <= k.high);
  if (k.low == 0 && k.high == kMaxLength) {  // a length: the wording of every length in the language
    if (low_open && !(v > 0)) return "must be greater than 0";
    if (!low_open && !(v >= 0)) return "must not be negative";
  } else if (!in) {
    return fmt::format("must be in {}{}, {}{}", low_open ? "(" : "[", number_text(k.low), number_text(k.high), high_open ? ")" : "]");
  }
  if (v > 0 && v < kMinLength) return fmt::format("is too small for the GPU's 32-bit floats (keep it >= {})", kMinLength);
  return "";
}

std::string quoted_choices(std::span<const std::string_view> choices) {
  std::string list;
  for (std::size_t i = 0; i < choices.size(); ++i)
    list += fmt::format("{}'{}'", i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ", choices[i]);
  return list;
}

std::string knob_range_text(const KnobInfo& k) {
  switch (k.kind) {
    case KnobKind::Choice: {
      std::string text;
      for (std::size_t i = 0; i < k.choices.size(); ++i)
        text += fmt::format("{}`{}`", i == 0 ? "" : i + 1 == k.choices.size() ? " or " : ", ", k.choices[i]);
      return text;
    }
    case KnobKind::Count:
      return fmt::format("whole number {}–{}", number_text(k.low), number_text(k.high));
    case KnobKind::Number:
      if (k.low == 0 && k.high == kMaxLength) return k.ends == Ends::OpenLow ? "number > 0" : "number ≥ 0";
      return fmt::format("number in {}{}, {}{}", k.ends == Ends::OpenLow ? "(" : "[", number_text(k.low), number_text(k.high),
                         k.ends == Ends::OpenHigh ? ")" : "]");
  }
  return "";
}

std::optional<double> parse_knob_value(const KnobInfo& k, std::string_view text, std::string& error) {
  if (k.kind == KnobKind::Choice) {
    for (std::size_t i = 0; i < k.choices.size(); ++i)
      if (k.choices[i] == text) return static_cast<double>(i);
    error = fmt::format("'{}' expects {}, got '{}'", k.name, quoted_choices(k.choices), text);
    return std::nullopt;
  }
  double value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, failure] = std::from_chars(text.data(), end, value);
  if (failure != std::errc() || ptr != end || text.empty()) {
    error = fmt::format("'{}' expects a {}, got '{}'", k.name, knob_range_text(k), text);
    return std::nullopt;
  }
  // Beyond a float's reach: the message every property gives (PropertyReader's).
  if (!std::isfinite(value) || std::abs(value) > kMaxLength) {
    error = too_large_message(k.name, value);
    return std::nullopt;
  }
  if (std::string problem = knob_value_problem(k, value); !problem.empty()) {
    error = fmt::format("'{}' {} (got {})", k.name, problem, text);
    return std::nullopt;
  }
  return value;
}

void set_knob(RenderSettings& s, Knob k, double value) {
  switch (k) {
#define SDFC_KNOB_SET(member, name, type, ...) \
  case Knob::member:                            \
    s.member = static_cast<type>(value);        \
    break;
    SDFC_QUALITY_KNOBS(SDFC_KNOB_SET)
#undef SDFC_KNOB_SET
  }
  if (k == Knob::quality) apply_preset(s, s.quality);
  if (k == Knob::max_steps && !s.set_by_user(Knob::shadow_steps)) s.shadow_steps = s.max_steps;
  s.set_by_user_bits |= bit(k);
}

double knob_value(const RenderSettings& s, Knob k) {
  switch (k) {
#define SDFC_KNOB_GET(member, ...) \
  case Knob::member:               \
    return static_cast<double>(s.member);
    SDFC_QUALITY_KNOBS(SDFC_KNOB_GET)
#undef SDFC_KNOB_GET
  }
  return 0;
}

std::string knob_value_text(const RenderSettings& s, Knob k) {
  const KnobInfo& i = info(k);
  const double v = knob_value(s, k);
  if (i.kind == KnobKind::Choice) return std::string(i.choices[static_cast<std::size_t>(v)]);
  return fmt::format("{}", v);
}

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
  // The preset's values, not the user's: lengths among them follow the view.
  for (Knob k : {Knob::epsilon, Knob::epsilon_pixels, Knob::max_steps, Knob::shadow_steps, Knob::omega, Knob::normals})
    s.set_by_user_bits &= ~bit(k);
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
