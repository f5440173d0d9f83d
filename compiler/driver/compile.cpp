#include "driver/compile.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "analysis/representable.h"
#include "backend/interpreter/interpreter_shader.h"
#include "backend/interpreter/scene_encoding.h"
#include "backend/spirv_backend.h"
#include "codegen/glsl_codegen.h"
#include "codegen/glsl_literals.h"
#include "diag/diagnostics.h"
#include "driver/parameter_values.h"
#include "driver/deep_stack.h"
#include "driver/view_checks.h"
#include "ir/printer.h"
#include "ir/verifier.h"
#include "lower/lower.h"
#include "passes/pipeline.h"
#include "syntax/includes.h"
#include "syntax/parser.h"

namespace sdfc {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

// Where the generated GLSL goes when glslang rejects it, so the internal error is debuggable.
std::string save_failed_glsl(std::string_view path, const std::string& glsl) {
  std::error_code ec;
  std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
  std::string stem = std::filesystem::path(path).stem().string();
  std::string where = ((ec ? std::filesystem::path(".") : dir) / fmt::format("sdfc-{}.failed.comp", stem)).string();
  std::ofstream f(where, std::ios::binary);
  f << glsl;
  return f ? where : std::string("(could not be written)");
}

// Diagnostics go out twice: as clang-style text and as located data (for
// --diagnostics-format and the library API).
void report(CompileOutput& out, const Diagnostics& diags, const SourceSet& sources, std::size_t error_limit) {
  out.diagnostics += render_all(diags, sources, error_limit);
  std::vector<LocatedDiagnostic> located = locate_all(diags, sources);
  out.reported.insert(out.reported.end(), std::make_move_iterator(located.begin()), std::make_move_iterator(located.end()));
}

// One without a span: `where` is the file it concerns, or empty for sdfc's
// own (the text then says "sdfc:"). `label` overrides the severity's word.
void report_plain(CompileOutput& out, std::string_view where, Severity severity, DiagnosticCode code, std::string message,
                  std::string_view label = {}) {
  out.diagnostics += fmt::format("{}: {}: {}\n", where.empty() ? "sdfc" : where, label.empty() ? severity_name(severity) : label,
                                 message);
  out.reported.push_back({severity, code, std::move(message), std::string(where)});
}

// The interpreter back end: the scene encoded as data for the generic shader,
// which is compiled once per process (interp::interpreter_spirv).
void interpret(std::string_view path, const SourceSet& file, ir::Module module, const CompileOptions& options,
               CompileOutput& out) {
  auto start = Clock::now();
  Diagnostics diags;
  interp::EncodedScene scene = interp::encode_scene(module, {.early_outs = options.optimize}, diags);
  report(out, diags, file, options.error_limit);
  // Its one generic shader computes in 32 bits and estimates normals by differences.
  if (module.settings.precision != ir::Precision::Fp32)
    report_plain(out, path, Severity::Warning, DiagnosticCode::InterpreterPrecision,
                 fmt::format("the interpreter backend computes in fp32 ('precision {}' is for the specialized shader)",
                             ir::name_of(module.settings.precision)));
  if (module.settings.normals == ir::NormalEstimator::Analytic)
    report_plain(out, path, Severity::Warning, DiagnosticCode::InterpreterNormals,
                 "the interpreter backend estimates normals by central differences ('normals analytic' is for the "
                 "specialized shader; at a crease within the difference step they average the faces)");
  if (!scene.ok()) return;
  out.scene_buffer = std::move(scene.bytes);
  out.glsl = interp::interpreter_glsl(options.instrument_evaluations, options.kernel);
  out.timings.codegen_ms = ms_since(start);
  out.module = std::move(module);
  if (options.stop_after_glsl) {
    out.ok = true;
    return;
  }
  // The generic shader always goes through spirv-opt, as an engine would ship
  // it: -O0 / -O choose only what is done to the scene (IR passes, skips).
  interp::InterpreterSpirv shader =
      interp::interpreter_spirv(/*optimize=*/true, options.instrument_evaluations, options.target_env, options.kernel);
  if (!shader.cached) {
    out.timings.glslang_ms = shader.result.glslang_ms;
    out.timings.spirv_opt_ms = shader.result.optimize_ms;
    out.timings.spirv_val_ms = shader.result.validate_ms;
  }
  if (!shader.result.ok()) {
    out.internal_error = true;
    report_plain(out, path, Severity::Error, DiagnosticCode::Internal,
                 fmt::format("the interpreter shader was rejected; this is a bug in sdfc.\nits GLSL written to {}\n{}",
                             save_failed_glsl("interpreter", out.glsl), shader.result.error),
                 "internal compiler error");
    return;
  }
  out.spirv = shader.result.words;
  out.ok = true;
}

}  // namespace

static CompileOutput compile_on_this_thread(std::string_view path, std::string_view source, const CompileOptions& options) {
  CompileOutput out;
  if (source.size() > kMaxSourceBytes) {
    report_plain(out, path, Severity::Error, DiagnosticCode::SourceTooLarge,
                 fmt::format("the file is larger than {} MiB, the limit for a scene file", kMaxSourceBytes >> 20));
    return out;
  }
  SourceSet file(SourceFile{std::string(path), std::string(source)});
  Diagnostics diags;

  auto start = Clock::now();
  Includes includes(file, kMaxSourceBytes, options.includes);
  ast::File tree = parse(file, diags, &includes);
  out.dependencies = includes.dependencies();
  // Lower even after syntax errors: the parser recovers, so meaning errors
  // elsewhere in the file are reported in the same run.
  std::optional<ir::Module> lowered = lower(tree, diags);
  out.timings.frontend_ms = ms_since(start);
  report(out, diags, file, options.error_limit);
  if (!lowered) return out;
  if (std::string error = assign_parameters(*lowered, options.parameter_values); !error.empty()) {
    report_plain(out, {}, Severity::Error, DiagnosticCode::BadParameterValue, std::move(error));
    return out;
  }
  if (std::string error = apply_quality_overrides(lowered->settings, options.quality); !error.empty()) {
    report_plain(out, {}, Severity::Error, DiagnosticCode::BadQualityFlag, std::move(error));
    return out;
  }

  start = Clock::now();
  passes::PipelineOptions pipeline_options;
  pipeline_options.optimize = options.optimize;
  pipeline_options.print_ir_after = options.print_ir_after;
  pipeline_options.only = options.passes;
  pipeline_options.camera_relative = options.camera_relative;
  pipeline_options.divide_locally = options.divide_locally;
  passes::PipelineResult piped = passes::run_pipeline(std::move(*lowered), pipeline_options);
  out.timings.passes_ms = ms_since(start);
  out.ir_dumps = std::move(piped.dumps);
  report(out, piped.diagnostics, file, options.error_limit);
  if (!piped.errors.empty()) {
    for (const std::string& e : piped.errors) report_plain(out, {}, Severity::Error, DiagnosticCode::PassPipeline, e);
    return out;
  }
  // Values that combined into numbers a 32-bit shader cannot hold are the
  // user's to fix, at the object responsible: never an internal error.
  Diagnostics range;
  analysis::check_representable(piped.module, range);
  if (range.has_errors()) {
    report(out, range, file, options.error_limit);
    return out;
  }
  Diagnostics view;
  check_view(piped.module, view);
  report(out, view, file, options.error_limit);
  out.ir_text = ir::print(piped.module);
  if (options.backend == Backend::Interpret) {
    interpret(path, file, std::move(piped.module), options, out);
    return out;
  }

  start = Clock::now();
  codegen::GlslShader shader;
  try {
    shader = codegen::generate_shader(piped.module, {&file, options.instrument_evaluations, options.optimize, options.scene_tables,
                                                     options.scene_grids, !options.camera_moves && camera_certainly_outside(piped.module),
                                                     options.camera_moves, options.kernel});
  } catch (const codegen::NonFiniteLiteral& e) {
    out.internal_error = true;
    std::string_view what = e.what();
    constexpr std::string_view kLabel = "internal compiler error: ";
    if (what.starts_with(kLabel)) what.remove_prefix(kLabel.size());
    report_plain(out, path, Severity::Error, DiagnosticCode::Internal, std::string(what), "internal compiler error");
    return out;
  }
  if (!shader.error.empty()) {
    report_plain(out, path, Severity::Error, DiagnosticCode::ShaderGeneration, shader.error);
    return out;
  }
  out.glsl = std::move(shader.text);
  out.grids = std::move(shader.grids);
  if (!shader.note.empty()) report_plain(out, path, Severity::Warning, DiagnosticCode::ShaderNote, shader.note);
  // A scene table (large unions as data) travels like the interpreter's scene buffer.
  const auto* table_bytes = reinterpret_cast<const std::byte*>(shader.scene_table.data());
  out.scene_buffer.assign(table_bytes, table_bytes + shader.scene_table.size() * sizeof(float));
  out.timings.codegen_ms = ms_since(start);
  out.module = std::move(piped.module);
  if (options.stop_after_glsl) {
    out.ok = true;
    return out;
  }

  backend::SpirvResult spirv = backend::glsl_to_spirv(out.glsl, {options.optimize, options.target_env});
  out.timings.glslang_ms = spirv.glslang_ms;
  out.timings.spirv_opt_ms = spirv.optimize_ms;
  out.timings.spirv_val_ms = spirv.validate_ms;
  if (!spirv.ok()) {
    out.internal_error = true;
    report_plain(out, path, Severity::Error, DiagnosticCode::Internal,
                 fmt::format("the generated shader was rejected; this is a bug in sdfc.\ngenerated GLSL written to {}\n{}",
                             save_failed_glsl(path, out.glsl), spirv.error),
                 "internal compiler error");
    return out;
  }
  out.spirv = std::move(spirv.words);
  out.ok = true;
  return out;
}

CompileOutput compile_source(std::string_view path, std::string_view source, const CompileOptions& options) {
  CompileOutput out;
  run_with_deep_stack([&] { out = compile_on_this_thread(path, source, options); });
  return out;
}

CompileOutput compile_file(const std::string& path, const CompileOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    CompileOutput out;
    report_plain(out, {}, Severity::Error, DiagnosticCode::UnreadableInput, fmt::format("'{}' is a directory, not a scene file", path));
    out.unreadable_input = true;
    return out;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    CompileOutput out;
    report_plain(out, {}, Severity::Error, DiagnosticCode::UnreadableInput, fmt::format("cannot open '{}'", path));
    out.unreadable_input = true;
    return out;
  }
  // One byte past the limit at most, never the whole of a huge file or endless pipe.
  std::string source = read_at_most(in, kMaxSourceBytes);
  return compile_source(path, source, options);
}

}  // namespace sdfc
