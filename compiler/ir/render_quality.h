// The quality knobs of `render { }`: what each is called in the language and
// on the command line, and the presets (`quality draft|balanced|exact`). The
// one table of them: the lowering, the command-line overrides, the IR
// printer, both back ends and the sweep read these names and values.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace sdfc::ir {

struct RenderSettings;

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

// The largest over-relaxation factor accepted: beyond 2 the relaxed step can
// jump over a whole sphere's worth of space and the overlap test cannot
// detect it (Keinert et al. 2014 use 1.2–1.6).
constexpr double kMaxOmega = 2;

}  // namespace sdfc::ir
