// The quality knobs of `render { }`: what each is called in the language and
// on the command line, and the presets (`quality draft|balanced|exact`). The
// one table of them: the lowering, the command-line overrides, the IR
// printer, both back ends and the sweep read these names and values.
#pragma once
#include <array>
#include <cstdint>
#include <iterator>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

namespace sdfc::ir {

struct RenderSettings;

// The largest over-relaxation factor accepted: beyond 2 the relaxed step can
// jump over a whole sphere's worth of space and the overlap test cannot
// detect it (Keinert et al. 2014 use 1.2–1.6).
constexpr double kMaxOmega = 2;
// Every value ends up in a 32-bit float on the GPU: lengths stay within
// [kMinLength, kMaxLength], far from its limits.
constexpr double kMaxLength = 1e30, kMinLength = 1e-30;

// How the shading normal is estimated from the field (h: the difference step).
enum class NormalEstimator : std::uint8_t {
  Central,      // (d(p + h e_i) - d(p - h e_i)): 6 evaluations, the seed's equation 2
  Forward,      // (d(p + h e_i) - d(p)): 4 evaluations, error O(h)
  Tetrahedral,  // sum of k d(p + h k) over the four corners k of a tetrahedron: 4 evaluations, error O(h^2)
  // The gradient by the chain rule through the scene's operators, one
  // evaluation (codegen/gradient_emitter.h): exact for the primitives with a
  // gradient in shaders/gradients/, each other primitive differenced alone.
  Analytic,
};
constexpr std::array<std::string_view, 4> kNormalEstimatorNames = {"central", "forward", "tetrahedral", "analytic"};

enum class ShadowKind : std::uint8_t {
  Hard,  // lit or not: the shadow ray hit a surface or it did not
  Soft,  // Quilez's penumbra estimate: min over the shadow ray of softness · d / t
};
constexpr std::array<std::string_view, 2> kShadowKindNames = {"hard", "soft"};

// The arithmetic of the scene's distance function (the march, lighting and
// normals stay 32-bit): half precision needs the device's shaderFloat16.
enum class Precision : std::uint8_t { Fp32, Fp16 };
constexpr std::array<std::string_view, 2> kPrecisionNames = {"fp32", "fp16"};

enum class Quality : std::uint8_t { Draft, Balanced, Exact };
constexpr std::array<std::string_view, 3> kQualityNames = {"draft", "balanced", "exact"};

// Which ends of a knob's range belong to it.
enum class Ends : std::uint8_t { Closed, OpenLow, OpenHigh };
constexpr std::array<std::string_view, 0> kNoChoices = {};

// THE TABLE of quality knobs: one row each, the one place a knob is spelled.
// RenderSettings' members, the `render { }` reader, every tool's flags, the
// presets' overrides, the reflection, the viewer's overlay and the sweep's
// axes are generated from it (tests/compiler/knob_table_test.cpp walks it
// against all of them and grammar/reference.md). Adding a knob is a row here
// and the shader code that reads it.
//   X(member, name, type, default, flag, low, high, ends, choices, help)
// `name` is the property in `render { }` (and the knob's name everywhere
// else); a whole-number type takes whole numbers in [low, high]; a choice
// (an enum type) one of `choices`, by index; a double a number in the range.
// The order is the order knobs apply in: `quality` first (a preset sets
// several knobs), `max_steps` before `shadow_steps` (which follows it).
#define SDFC_QUALITY_KNOBS(X)                                                                                            \
  X(quality, "quality", Quality, Quality::Balanced, "--quality", 0, 0, Ends::Closed, kQualityNames,                     \
    "a preset for the knobs below (they override it)")                                                                  \
  X(max_steps, "max_steps", std::uint32_t, 512, "--max-steps", 1, 10000, Ends::Closed, kNoChoices,                      \
    "march steps per primary ray")                                                                                       \
  X(shadow_steps, "shadow_steps", std::uint32_t, 512, "--shadow-steps", 1, 10000, Ends::Closed, kNoChoices,             \
    "march steps per shadow ray (default: max_steps where that is set)")                                                \
  X(epsilon, "epsilon", double, 0.001, "--epsilon", 0, kMaxLength, Ends::OpenLow, kNoChoices,                           \
    "hit tolerance, absolute")                                                                                           \
  X(epsilon_pixels, "epsilon_pixels", double, 0, "--epsilon-pixels", 0, kMaxLength, Ends::Closed, kNoChoices,           \
    "hit tolerance in pixel footprints along the ray (0 = off)")                                                        \
  X(max_distance, "max_distance", double, 100, "--max-distance", 0, kMaxLength, Ends::OpenLow, kNoChoices,              \
    "a ray that travels this far has missed")                                                                            \
  X(omega, "omega", double, 1, "--omega", 1, kMaxOmega, Ends::Closed, kNoChoices,                                        \
    "over-relaxation factor of the march (1 = plain sphere tracing)")                                                   \
  X(normals, "normals", NormalEstimator, NormalEstimator::Central, "--normals", 0, 0, Ends::Closed,                     \
    kNormalEstimatorNames, "the normal estimator")                                                                       \
  X(precision, "precision", Precision, Precision::Fp32, "--precision", 0, 0, Ends::Closed, kPrecisionNames,             \
    "the arithmetic of the scene's distance (fp16 needs shaderFloat16)")                                                \
  X(shadows, "shadows", ShadowKind, ShadowKind::Hard, "--shadows", 0, 0, Ends::Closed, kShadowKindNames,                \
    "shadows of lights with `shadows on`")                                                                               \
  X(softness, "softness", double, 16, "--softness", 0, 1e6, Ends::OpenLow, kNoChoices,                                  \
    "soft shadows: the penumbra's k (larger is sharper)")                                                               \
  X(ao_samples, "ambient_occlusion", std::uint32_t, 0, "--ambient-occlusion", 0, 64, Ends::Closed, kNoChoices,          \
    "ambient-occlusion samples along the normal (0 = off)")                                                             \
  X(ao_distance, "ao_distance", double, 0.5, "--ao-distance", 0, kMaxLength, Ends::OpenLow, kNoChoices,                 \
    "how far from the surface ambient occlusion looks")                                                                 \
  X(step_scale, "step_scale", double, 1, "--step-scale", 0, 1, Ends::OpenLow, kNoChoices,                               \
    "each march step is distance x step_scale (default: 1 / the field's Lipschitz bound)")

enum class Knob : std::uint8_t {
#define SDFC_KNOB_ENUM(member, ...) member,
  SDFC_QUALITY_KNOBS(SDFC_KNOB_ENUM)
#undef SDFC_KNOB_ENUM
};

enum class KnobKind : std::uint8_t { Choice, Count, Number };

// A row of the table without its member: what tools and messages need.
struct KnobInfo {
  Knob knob;
  std::string_view name, flag, help;
  KnobKind kind;
  double low, high;
  Ends ends;
  std::span<const std::string_view> choices;  // a Choice's names, by index
  double default_value;                       // a Choice's: the index
};

namespace knob_detail {
template <typename T>
constexpr KnobKind kind_of() {
  if constexpr (std::is_enum_v<T>) return KnobKind::Choice;
  else if constexpr (std::is_integral_v<T>) return KnobKind::Count;
  else return KnobKind::Number;
}
}  // namespace knob_detail

inline constexpr KnobInfo kKnobs[] = {
#define SDFC_KNOB_INFO(member, name, type, fallback, flag, low, high, ends, choices, help) \
  {Knob::member, name, flag, help, knob_detail::kind_of<type>(), low, high, ends, choices, static_cast<double>(fallback)},
    SDFC_QUALITY_KNOBS(SDFC_KNOB_INFO)
#undef SDFC_KNOB_INFO
};
constexpr std::size_t kKnobCount = std::size(kKnobs);
constexpr const KnobInfo& info(Knob k) { return kKnobs[static_cast<std::size_t>(k)]; }
std::optional<Knob> find_knob(std::string_view name);

// "" when `value` is in the knob's range, else what is wrong with it
// ("must be greater than 0", "must be a whole number from 1 to 10000"),
// for messages of the form "'NAME' PROBLEM (got VALUE)". Numbers only (a
// choice is checked by name).
std::string knob_value_problem(const KnobInfo& k, double value);
// "'NAME' value V is too large (...)": a number beyond kMaxLength, wherever it is written.
std::string too_large_message(std::string_view name, double value);
// "'hard' or 'soft'": a choice's names for messages (render { } and flags alike).
std::string quoted_choices(std::span<const std::string_view> choices);
// The range for people, as grammar/reference.md's type column starts:
// "number > 0", "whole number 1–10000", "number in [1, 2]", "`fp32` or `fp16`".
std::string knob_range_text(const KnobInfo& k);
// A knob's value by text ("1e-4", "tetrahedral"): the number (a choice's
// index) or, in `error`, why it is refused ("'epsilon' must be greater than 0 (got 0)").
std::optional<double> parse_knob_value(const KnobInfo& k, std::string_view text, std::string& error);

// Sets a knob to a checked value (a choice's index) as the file or a flag
// does: marks it set by the user; `quality` applies its preset (whose knobs
// count as not set); `max_steps` carries `shadow_steps` along unless that was set.
void set_knob(RenderSettings& s, Knob k, double value);
double knob_value(const RenderSettings& s, Knob k);      // a choice's: its index
std::string knob_value_text(const RenderSettings& s, Knob k);  // "0.001", "central"

// The knobs a preset sets. Everything else in RenderSettings is the scene's look.
struct QualityKnobs {
  double epsilon;         // absolute hit tolerance (a floor under the pixel-relative one)
  double epsilon_pixels;  // hit tolerance in pixel footprints along the ray; 0 = off
  std::uint32_t max_steps;
  std::uint32_t shadow_steps;
  double omega;  // over-relaxation factor of the march (1 = plain sphere tracing)
  NormalEstimator normals;
};

// The presets, chosen from the sweeps in bench/results/*-sweep (see grammar/reference.md).
QualityKnobs preset_knobs(Quality q);
void apply_preset(RenderSettings& s, Quality q);

// One line for people: "balanced: epsilon 0.001, 512/512 steps, omega 1, central normals, hard shadows".
std::string quality_summary(const RenderSettings& s);

// Name lookups; nullopt for an unknown name.
std::optional<NormalEstimator> parse_normal_estimator(std::string_view name);
std::optional<ShadowKind> parse_shadow_kind(std::string_view name);
std::optional<Quality> parse_quality(std::string_view name);
std::optional<Precision> parse_precision(std::string_view name);
std::string_view name_of(NormalEstimator e);
std::string_view name_of(ShadowKind k);
std::string_view name_of(Quality q);
std::string_view name_of(Precision p);
// "central, forward or tetrahedral": for error messages.
template <std::size_t N>
std::string choices_text(const std::array<std::string_view, N>& names) {
  std::string text;
  for (std::size_t i = 0; i < N; ++i) {
    if (i) text += i + 1 == N ? " or " : ", ";
    text += names[i];
  }
  return text;
}


}  // namespace sdfc::ir
