// The quality knobs as command-line flags (--epsilon, --normals, --quality,
// ...), one set for sdfc, sdfr and sdfview: each parses through
// set_quality_knob(), so a flag accepts exactly what `render { }` does.
#pragma once
#include <string>

#include <CLI/CLI.hpp>

#include "driver/quality_overrides.h"

namespace sdfc::cli {

struct QualityFlag {
  const char* knob;  // its name in `render { }` and for set_quality_knob()
  const char* flag;
  const char* help;
};

inline constexpr QualityFlag kQualityFlags[] = {
    {"quality", "--quality", "draft | balanced | exact: a preset for the knobs below (they override it)"},
    {"epsilon", "--epsilon", "hit tolerance, absolute (> 0)"},
    {"epsilon_pixels", "--epsilon-pixels", "hit tolerance in pixel footprints along the ray (0 = off)"},
    {"max_steps", "--max-steps", "march steps per primary ray"},
    {"shadow_steps", "--shadow-steps", "march steps per shadow ray"},
    {"max_distance", "--max-distance", "a ray that travels this far has missed"},
    {"omega", "--omega", "over-relaxation factor of the march, in [1, 2] (1 = plain sphere tracing)"},
    {"normals", "--normals", "central | forward | tetrahedral | analytic"},
    {"precision", "--precision", "fp32 | fp16: the arithmetic of the scene's distance (fp16 needs shaderFloat16)"},
    {"shadows", "--shadows", "hard | soft"},
    {"softness", "--softness", "soft shadows: the penumbra's k (larger is sharper)"},
    {"ambient_occlusion", "--ambient-occlusion", "ambient-occlusion samples along the normal (0 = off)"},
    {"ao_distance", "--ao-distance", "how far from the surface ambient occlusion looks"},
};

// `set(knob, value)` returns "" or why the value is refused (a usage error).
template <typename SetKnob>
void add_quality_flags(CLI::App& app, SetKnob set) {
  for (const QualityFlag& f : kQualityFlags) {
    std::string knob = f.knob;
    app.add_option_function<std::string>(
           f.flag,
           [set, knob](const std::string& value) {
             if (std::string error = set(knob, value); !error.empty()) throw CLI::ValidationError(error);
           },
           f.help)
        ->group("Quality (over the scene's render { })");
  }
}

inline void add_quality_flags(CLI::App& app, QualityOverrides& overrides) {
  add_quality_flags(app, [&overrides](const std::string& knob, const std::string& value) {
    return set_quality_knob(overrides, knob, value);
  });
}

}  // namespace sdfc::cli
