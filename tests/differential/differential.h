// The differential runner: one scene in every form sdfc makes of it — the
// specialized shader at -O and -O0 and the interpreter, each with the
// field-probe kernel and rendered, and the compiler's own double evaluator
// (analysis/field.h) — held against the CPU double-precision reference,
// which evaluates the scene straight from the front end (-O0 IR in world
// coordinates, the field as written: none of the passes under test).
//
// Fields are compared at a few thousand points near the surfaces and away
// from them. A form's distance at p passes when it lies within the
// reference's values over p's neighbourhood (p and p ± delta on each axis,
// which absorbs a field that jumps, as repetition's cells do) widened by
//   tolerance = kAbsolute + kRelative * L * (|d| + reach),
// with L the scene's Lipschitz bound (1 / step_scale) and reach the point's
// largest shader coordinate, where 32-bit rounding lives. The reference's
// field is the one written (no local-step-scale); where a form's pass
// divided operands by their Lipschitz bounds, the range reaches towards 0 by
// the factor its step scale gained; a form in
// half precision (render { precision fp16 }) has kHalfRelative for
// kRelative, a neighbourhood of 4 half-precision spacings, and no normal,
// material or image comparison (the sweep measures fp16's pictures). Normals are
// compared where the reference's gradient is smooth over twice the
// difference step, materials where the reference's blend is steady around
// the point. Images compare in the normal view with the extremes suite's
// tolerances (tests/extremes/image_agreement.h).
#pragma once
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace sdfc::differential {

inline constexpr double kAbsolute = 1e-4;
inline constexpr double kRelative = 1e-4;
inline constexpr double kHalfRelative = 16.0 / 2048;  // 16 spacings of half precision's 11-bit significand
inline constexpr double kNormalCosine = 0.995;        // about 5.7 degrees
inline constexpr double kDiffuseTolerance = 2e-3;     // per channel
inline constexpr double kImageOffFraction = 0.01;     // pixels more than one pixel off the reference
inline constexpr float kNormalStep = 1e-3f;           // the probe's difference step
// The compiler's own evaluator (analysis/field.h) against the reference: both double.
inline constexpr double kAnalysisTolerance = 1e-9;

struct RunOptions {
  std::size_t uniform_points = 800;  // in a box around the camera's target
  std::uint32_t image_width = 40, image_height = 30;
  bool images = true;
  // When set, each form's normal view, the reference's picture and the
  // pixels off (magenta; left out as out of steps: yellow) are written
  // there as PNGs, enlarged kImageZoom times (sdfc-difftest --images DIR).
  std::string image_dir;
};
inline constexpr std::uint32_t kImageZoom = 8;

// One form's agreement with the reference.
struct FormReport {
  std::string form;  // "-O", "-O0", "interpret", "analysis" (the compiler's evaluator: fields only)
  std::size_t points = 0;
  std::size_t field_failures = 0, normal_failures = 0, material_failures = 0;
  std::size_t normals_checked = 0, materials_checked = 0;
  double max_difference = 0;          // |d - d_ref| at the point itself
  double max_field_error = 0;         // |d - d_ref| beyond the neighbourhood's spread
  double max_field_error_scaled = 0;  // the same over its tolerance: > 1 fails
  double image_off_fraction = 0;      // -1 when no image was compared
  double image_exhausted_fraction = 0;  // pixels whose ray ran out of steps: not compared
};

struct Outcome {
  bool compiled = false;      // every form compiled
  std::string compile_error;  // otherwise: the diagnostics
  std::vector<FormReport> forms;
  // max |d_a - d_b| between the forms at the same points (the agreement table)
  std::vector<std::pair<std::string, double>> pair_max_difference;
  std::vector<std::string> failures;  // one line each, at most a few per form and kind
  bool ok() const { return compiled && failures.empty(); }
  // What failed, as "form:kind" (kind: field, normal, material, image):
  // the reducer keeps a step only when the bug it chases is still the one seen.
  std::set<std::string> signature() const;
};

struct GeneratedScene;
// A generated scene's `parameters` as the NAME=VALUE bindings run_scene and the compiler take.
std::vector<std::string> parameter_bindings(const GeneratedScene& scene);

// `parameters`: NAME=VALUE bindings for the scene's live params (inside their ranges).
Outcome run_scene(const std::string& source, const std::vector<std::string>& parameters, const RunOptions& options = {});

}  // namespace sdfc::differential
