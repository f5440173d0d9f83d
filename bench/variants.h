// A variant is one way of turning a scene into a shader to measure: the
// specialized compiler at -O0 or -O today; an interpreter (one generic shader
// reading the scene as data from the kSceneBinding buffer) later.
#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <sdfc/sdfc.h>

#include "scenes.h"

namespace sdfc::bench {

struct PreparedShader {
  bool ok = false;
  std::string error;                   // compile diagnostics when !ok
  std::vector<std::uint32_t> spirv;
  // Non-empty: uploaded once and bound at iface::kSceneBinding (the pipeline
  // is then created with PipelineBindings::OutputAndScene).
  std::vector<std::byte> scene_buffer;
  // The compile-time split; nullopt for a variant that compiles nothing per
  // scene (an interpreter compiles its one shader once).
  std::optional<api::Timings> timings;
  double grid_build_ms = 0;    // the scene grids' build time and memory (none: zeros)
  std::size_t grid_bytes = 0;
};

struct Variant {
  std::string name;  // as printed: "-O0", "-O", "interpret"
  // Builds the shader for `scene`. `instrumented` asks for the build that
  // writes primitive evaluations per pixel (interface.h); a variant without
  // one returns nullopt, and its evaluation counts are reported as n/a.
  std::function<std::optional<PreparedShader>(const Scene& scene, bool instrumented)> prepare;
};

// Known variant ids, for --variants: "O0", "O" (and, once it exists, "interpret").
std::vector<std::string> known_variant_ids();

// The variant for an id from known_variant_ids(); nullopt for any other.
std::optional<Variant> make_variant(const std::string& id);

}  // namespace sdfc::bench
