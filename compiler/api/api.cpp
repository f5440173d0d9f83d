// The library API (include/sdfc/sdfc.h) over the driver: converts options in,
// results out, and keeps every exception on this side of the boundary.
#include <sdfc/sdfc.h>

#include <algorithm>
#include <cmath>
#include <exception>

#include <fmt/format.h>

#include "backend/interpreter/scene_encoding.h"
#include "backend/spirv_backend.h"
#include "interface.h"
#include "ir/camera_rays.h"
#include "driver/parameter_values.h"
#include "backend/spirv_instructions.h"
#include "diag/diagnostics_json.h"
#include "driver/compile.h"
#include "driver/depfile.h"
#include "driver/quality_overrides.h"
#include "driver/reflection.h"
#include "driver/scene_sidecar.h"
#include "driver/spirv_formats.h"
#include "passes/pipeline.h"

namespace sdfc::api {

static_assert(kSidecarHeaderBytes == sdfc::kSidecarHeaderBytes);

namespace {

Animation animation_of(const ir::Module& m) {
  Animation a;
  if (!m.animation.declared()) return a;
  a.duration = m.animation.duration;
  a.fps = m.animation.fps;
  a.loop = m.animation.loop;
  a.frames = m.animation.frames();
  for (std::size_t slot = 0; slot < m.parameters.size(); ++slot) {
    if (m.parameters[slot].role == ir::ParameterRole::Time) a.time_slot = static_cast<int>(slot);
    if (m.parameters[slot].role == ir::ParameterRole::Frame) a.frame_slot = static_cast<int>(slot);
  }
  return a;
}

backend::TargetEnv to_driver(TargetEnv env) {
  switch (env) {
    case TargetEnv::Vulkan1_0: return backend::TargetEnv::Vulkan1_0;
    case TargetEnv::Vulkan1_1: return backend::TargetEnv::Vulkan1_1;
    case TargetEnv::Vulkan1_2: return backend::TargetEnv::Vulkan1_2;
    case TargetEnv::Vulkan1_3: return backend::TargetEnv::Vulkan1_3;
  }
  return backend::kDefaultTargetEnv;
}

codegen::GridChoice to_driver(SceneGrids grids) {
  switch (grids) {
    case SceneGrids::Auto: return codegen::GridChoice::Auto;
    case SceneGrids::Always: return codegen::GridChoice::Always;
    case SceneGrids::Off: return codegen::GridChoice::Off;
  }
  return codegen::GridChoice::Auto;
}

codegen::TableWalk to_driver(SceneTables tables) {
  switch (tables) {
    case SceneTables::Preorder: return codegen::TableWalk::Preorder;
    case SceneTables::NearestFirst: return codegen::TableWalk::NearestFirst;
    case SceneTables::Off: return codegen::TableWalk::Off;
  }
  return codegen::TableWalk::Preorder;
}

Severity to_api(sdfc::Severity s) {
  switch (s) {
    case sdfc::Severity::Error: return Severity::Error;
    case sdfc::Severity::Warning: return Severity::Warning;
    case sdfc::Severity::Note: return Severity::Note;
  }
  return Severity::Error;
}

sdfc::Severity to_driver(Severity s) {
  switch (s) {
    case Severity::Error: return sdfc::Severity::Error;
    case Severity::Warning: return sdfc::Severity::Warning;
    case Severity::Note: return sdfc::Severity::Note;
  }
  return sdfc::Severity::Error;
}

// Quality knobs that do not parse are reported like any other error, before compiling.
std::string driver_options(const Options& in, CompileOptions& out) {
  out.optimize = in.optimize;
  out.backend = in.backend == Backend::Interpret ? sdfc::Backend::Interpret : sdfc::Backend::Specialized;
  out.target_env = to_driver(in.target_env);
  out.scene_grids = to_driver(in.scene_grids);
  out.scene_tables = to_driver(in.scene_tables);
  out.instrument_evaluations = in.count_evaluations;
  out.camera_moves = in.live_camera;
  out.kernel = in.kernel == Kernel::FieldProbe ? codegen::Kernel::FieldProbe : codegen::Kernel::Render;
  out.stop_after_glsl = in.glsl_only;
  out.camera_relative = in.camera_relative;
  out.includes = in.includes;
  out.parameter_values = in.parameters;
  out.passes = in.passes;
  out.print_ir_after = in.print_ir_after;
  out.error_limit = in.error_limit;
  for (const auto& [name, value] : in.quality)
    if (std::string error = set_quality_knob(out.quality, name, value); !error.empty()) return error;
  return {};
}

Result to_api(CompileOutput&& out, const CompileOptions& options, const Options& api_options) {
  Result r;
  r.ok = out.ok;
  r.unreadable_input = out.unreadable_input;
  r.internal_error = out.internal_error;
  r.diagnostics_text = std::move(out.diagnostics);
  for (LocatedDiagnostic& d : out.reported) {
    Diagnostic a{to_api(d.severity), std::string(info(d.code).id), std::move(d.message), std::move(d.file),
                 d.line, d.column, d.end_line, d.end_column};
    for (sdfc::IncludedFrom& at : d.included_from) a.included_from.push_back({std::move(at.file), at.line});
    r.diagnostics.push_back(std::move(a));
  }
  r.dependencies = std::move(out.dependencies);
  r.ir = std::move(out.ir_text);
  r.ir_dumps = std::move(out.ir_dumps);
  r.grid_report = std::move(out.grids.report);
  r.grid_build_ms = out.grids.build_ms;
  r.grid_bytes = out.grids.bytes;
  r.glsl = std::move(out.glsl);
  r.scene_buffer = std::move(out.scene_buffer);
  if (!r.scene_buffer.empty() && !out.spirv.empty()) {
    PairedOutputs paired = pair_with_sidecar(out.spirv, r.scene_buffer);
    r.spirv = std::move(paired.spirv);
    r.sidecar = std::move(paired.sidecar);
  } else {
    r.spirv = std::move(out.spirv);
  }
  r.timings = {out.timings.frontend_ms, out.timings.passes_ms, out.timings.codegen_ms,
               out.timings.glslang_ms,  out.timings.spirv_opt_ms, out.timings.spirv_val_ms};
  if (out.module) {
    r.quality_summary = ir::quality_summary(out.module->settings);
    r.parameter_values = parameter_push_values(*out.module);
    r.animation = animation_of(*out.module);
  }
  if (r.ok && !api_options.glsl_only && out.module) {
    ReflectionFiles files{api_options.shader_file,
                          r.scene_buffer.empty() || api_options.shader_file.empty() ? "" : api_options.shader_file + ".scene",
                          r.spirv.size() * sizeof(std::uint32_t), r.scene_buffer.size()};
    r.reflection = reflection_json(*out.module, options, files);
  }
  return r;
}

Result failure(std::string_view where, std::string message, bool internal) {
  Result r;
  r.internal_error = internal;
  r.diagnostics_text = std::string(where.empty() ? "sdfc" : where) + (internal ? ": internal compiler error: " : ": error: ") +
                       message + "\n";
  r.diagnostics.push_back({Severity::Error, std::string(info(internal ? DiagnosticCode::Internal : DiagnosticCode::BadQualityFlag).id),
                           std::move(message), std::string(where)});
  return r;
}

template <typename Compile>
Result guarded(std::string_view where, const Options& options, Compile&& compile) noexcept {
  try {
    CompileOptions driver;
    if (std::string error = driver_options(options, driver); !error.empty()) return failure({}, std::move(error), false);
    return to_api(compile(driver), driver, options);
  } catch (const std::exception& e) {
    try {
      return failure(where, std::string("an exception escaped the compiler: ") + e.what(), true);
    } catch (...) {
      return Result{};
    }
  } catch (...) {
    return Result{};
  }
}

std::vector<LocatedDiagnostic> to_driver(const std::vector<Diagnostic>& list) {
  std::vector<LocatedDiagnostic> out;
  for (const Diagnostic& d : list) {
    LocatedDiagnostic l{to_driver(d.severity), diagnostic_code_from_id(d.code).value_or(DiagnosticCode::Unclassified), d.message,
                        d.file, d.line, d.column, d.end_line, d.end_column};
    for (const IncludedFrom& at : d.included_from) l.included_from.push_back(sdfc::IncludedFrom{at.file, at.line});
    out.push_back(std::move(l));
  }
  return out;
}

}  // namespace

Result compile_source(std::string_view source, std::string_view name, const Options& options) noexcept {
  return guarded(name, options, [&](const CompileOptions& driver) { return sdfc::compile_source(name, source, driver); });
}

Result compile_file(const std::string& path, const Options& options) noexcept {
  return guarded(path, options, [&](const CompileOptions& driver) { return sdfc::compile_file(path, driver); });
}

int exit_status(const Result& result) noexcept { return result.ok ? 0 : result.unreadable_input ? 2 : 1; }

std::string diagnostics_json(const Result& result) { return sdfc::diagnostics_json(to_driver(result.diagnostics)); }

std::string diagnostics_sarif(const Result& result) {
  return sdfc::diagnostics_sarif(to_driver(result.diagnostics), kVersion);
}

bool is_spirv_format(std::string_view format) { return spirv_format_from_name(format).has_value(); }

namespace {
void set_clock(const Animation& a, std::vector<float>& values, double seconds, double frame) {
  auto set = [&](int slot, double v) {
    if (slot >= 0 && static_cast<std::size_t>(slot) < values.size()) values[static_cast<std::size_t>(slot)] = static_cast<float>(v);
  };
  set(a.time_slot, seconds);
  set(a.frame_slot, frame);
}
}  // namespace

std::vector<float> parameters_at_frame(const Animation& a, std::vector<float> values, std::uint32_t frame) {
  if (a.frames == 0) return values;
  frame = std::min(frame, a.frames - 1);
  set_clock(a, values, std::min(frame / a.fps, a.duration), frame);
  return values;
}

std::vector<float> parameters_at_time(const Animation& a, std::vector<float> values, double seconds) {
  if (a.frames == 0) return values;
  seconds = std::clamp(seconds, 0.0, a.duration);
  // The frame the instant falls in (a hair of slack: 1.5 s at 30 fps is frame 45, not 44).
  const double frame = std::min(std::floor(seconds * a.fps + 1e-9), static_cast<double>(a.frames - 1));
  set_clock(a, values, seconds, frame);
  return values;
}

std::string format_spirv(std::span<const std::uint32_t> words, std::string_view format) {
  std::optional<SpirvFormat> f = spirv_format_from_name(format);
  return f ? sdfc::format_spirv(words, *f) : std::string();
}

std::string spirv_assembly(std::span<const std::uint32_t> words) { return backend::disassemble(words); }

std::string scene_buffer_text(const Result& result) { return interp::disassemble_scene(result.scene_buffer); }

std::string depfile_rule(std::string_view target, std::string_view scene, const std::vector<std::string>& dependencies) {
  return make_depfile(target, scene, dependencies);
}

std::string validate_spirv(std::span<const std::uint32_t> words) { return backend::validate_spirv(words); }
bool is_sdfc_shader(std::span<const std::uint32_t> words) { return backend::has_sdfc_interface(words); }
bool reads_scene_buffer(std::span<const std::uint32_t> words) { return backend::declares_binding(words, iface::kSceneBinding); }

SidecarContents read_sidecar(std::span<const std::byte> file, std::span<const std::uint32_t> spirv, bool interpreter,
                             const std::string& sidecar_name, const std::string& shader_name) {
  SidecarRead read = sdfc::read_sidecar(file, spirv, sidecar_name, shader_name);
  if (!read.error.empty()) return {{}, std::move(read.error)};
  const std::string error = read.payload.empty() ? std::string("it holds no scene")
                            : interpreter        ? interp::check_scene_buffer(read.payload)
                                                 : std::string();
  if (!error.empty()) return {{}, fmt::format("'{}': {}", sidecar_name, error)};
  return {std::move(read.payload), ""};
}

std::vector<QualityKnob> quality_knobs() {
  std::vector<QualityKnob> out;
  const ir::RenderSettings defaults;
  for (const ir::KnobInfo& k : ir::kKnobs) {
    QualityKnob q{std::string(k.name), std::string(k.flag), "", ir::knob_range_text(k), {}, ir::knob_value_text(defaults, k.knob)};
    for (std::string_view c : k.choices) q.choices.emplace_back(c);
    // The help's range in plain text: choices as "a | b", no backquotes.
    std::string range = q.range;
    if (!q.choices.empty()) {
      range.clear();
      for (const std::string& c : q.choices) range += (range.empty() ? "" : " | ") + c;
    }
    q.help = fmt::format("{}: {}", range, k.help);
    out.push_back(std::move(q));
  }
  return out;
}

std::string check_quality_knob(const std::string& name, const std::string& value) {
  QualityOverrides scratch;
  return set_quality_knob(scratch, name, value);
}

CameraBasis camera_basis(std::array<double, 3> position, std::array<double, 3> target, std::array<double, 3> up,
                         double fov_degrees) {
  const ir::CameraBasis b = ir::camera_basis(
      {{position[0], position[1], position[2]}, {target[0], target[1], target[2]}, {up[0], up[1], up[2]}, fov_degrees});
  auto a = [](const ir::Vec3& v) { return std::array<double, 3>{v.x, v.y, v.z}; };
  return {a(b.position), a(b.forward), a(b.right), a(b.up), b.tan_half_fov};
}

std::vector<PassInfo> passes() {
  std::vector<PassInfo> out;
  for (const passes::Pass& p : passes::pass_pipeline()) out.push_back({p.name, p.description, p.always});
  return out;
}

}  // namespace sdfc::api
