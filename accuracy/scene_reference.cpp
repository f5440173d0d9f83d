#include "scene_reference.h"

#include "driver/compile.h"
#include "driver/quality_overrides.h"
#include "ir/ir.h"
#include "shading.h"
#include "tracer.h"

namespace sdfc::accuracy {

SceneReference shade_scene_file(const std::string& path, const std::vector<std::pair<std::string, std::string>>& quality,
                                std::uint32_t width, std::uint32_t height, unsigned threads, double epsilon) {
  SceneReference out;
  CompileOptions options;
  for (const auto& [name, value] : quality)
    if (std::string error = set_quality_knob(options.quality, name, value); !error.empty()) {
      out.error = error;
      return out;
    }
  options.stop_after_glsl = true;  // the module is what the reference needs
  const CompileOutput compiled = compile_file(path, options);
  if (!compiled.ok || !compiled.module) {
    out.error = compiled.diagnostics.empty() ? "compile failed" : compiled.diagnostics;
    return out;
  }
  const ir::Module bound = compiled.module->parameters.empty()
                               ? *compiled.module
                               : ir::bind_parameters(*compiled.module, ir::default_parameter_values(*compiled.module));
  const reference::ShadedImage shaded =
      reference::shade(bound, width, height, threads, reference::TraceOptions::exact(epsilon));
  out.image = from_reference(shaded);
  out.pixel_angle = reference::pixel_angle(bound, height);
  out.exhausted = shaded.trace.exhausted;
  out.shadow_exhausted = shaded.shadow_exhausted;
  return out;
}

}  // namespace sdfc::accuracy
