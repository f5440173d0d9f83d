// The quality knobs as command-line flags (--epsilon, --normals, --quality,
// ...), one set for every tool, generated from the compiler's knob table
// through the public API (api::quality_knobs()): each value goes to `set`,
// which parses through the same table as `render { }`, so a flag accepts
// exactly what the property does.
#pragma once
#include <string>

#include <CLI/CLI.hpp>
#include <sdfc/sdfc.h>

namespace sdfc::cli {

inline constexpr const char* kQualityFlagGroup = "Quality (over the scene's render { })";

// `set(knob, value)` returns "" or why the value is refused (a usage error).
template <typename SetKnob>
void add_quality_flags(CLI::App& app, SetKnob set) {
  for (const api::QualityKnob& k : api::quality_knobs()) {
    app.add_option_function<std::string>(
           k.flag,
           [set, knob = k.name](const std::string& value) {
             if (std::string error = set(knob, value); !error.empty()) throw CLI::ValidationError(error);
           },
           k.help)
        ->group(kQualityFlagGroup);
  }
}

}  // namespace sdfc::cli
