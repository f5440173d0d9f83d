#include "codegen/shader_frame.h"

#include <algorithm>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "embedded_files.h"

namespace sdfc::codegen {

std::string frame_prologue(std::string_view what, bool half_distance) {
  std::string out = "#version 450\n#extension GL_EXT_control_flow_attributes : require\n";
  if (half_distance) out += "#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require\n#define SDFC_HALF_DISTANCE 1\n";
  out += fmt::format("// {}\n\n", what);
  out += embedded::file("interface.h");
  return out;
}

std::string instrumentation_counters(bool instrumented) {
  if (!instrumented) return "";
  return "// Instrumented build: every primitive evaluation and bounding-sphere test is counted.\n"
         "#define SDFC_INSTRUMENTED 1\nuint g_primitive_evaluations = 0u;\nuint g_bound_tests = 0u;\n\n";
}

std::string snippet(std::string_view name) { return std::string(embedded::file(name)) + "\n"; }

std::string snippet(std::string_view name, const SceneFeatures& features) {
  return snippet(name, {{"SDFC_LIGHTS", features.lights},
                        {"SDFC_SHADOWS", features.shadows},
                        {"SDFC_AMBIENT_OCCLUSION", features.ambient_occlusion}});
}

std::string snippet(std::string_view name, std::initializer_list<std::pair<std::string_view, bool>> defined) {
  auto feature = [&](std::string_view macro) -> std::optional<bool> {
    for (const auto& [known, value] : defined)
      if (macro == known) return value;
    return std::nullopt;
  };
  // Per open conditional: whether it is one of ours (resolved here), and
  // whether its current branch is kept.
  struct Open {
    bool ours, kept;
  };
  std::vector<Open> open;
  auto keeping = [&] { return std::all_of(open.begin(), open.end(), [](const Open& o) { return o.kept; }); };
  const std::string_view text = embedded::file(name);
  std::string out;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    end = end == std::string_view::npos ? text.size() : end + 1;
    const std::string_view line = text.substr(at, end - at);
    at = end;
    std::string_view directive = line.substr(std::min(line.find_first_not_of(' '), line.size()));
    while (!directive.empty() && (directive.back() == '\n' || directive.back() == ' ')) directive.remove_suffix(1);
    if (directive.starts_with("#if")) {
      const std::optional<bool> ours = directive.starts_with("#ifdef ") ? feature(directive.substr(7)) : std::nullopt;
      open.push_back({ours.has_value(), ours.value_or(true)});
      if (ours) continue;
    } else if (directive.starts_with("#else") && !open.empty() && open.back().ours) {
      open.back().kept = !open.back().kept;
      continue;
    } else if (directive.starts_with("#endif") && !open.empty()) {
      const bool ours = open.back().ours;
      open.pop_back();
      if (ours) continue;
      if (keeping()) out += line;
      continue;
    }
    if (keeping()) out += line;
  }
  return out + "\n";
}

std::string entry_point(Kernel kernel) { return std::string(embedded::file(kernel == Kernel::FieldProbe ? "probe.glsl" : "march.glsl")); }

}  // namespace sdfc::codegen
