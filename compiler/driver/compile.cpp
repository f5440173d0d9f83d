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

// The interpreter back end: the scene encoded as data for the generic shader,
// which is compiled once per process (interp::interpreter_spirv).
void interpret(std::string_view path, const SourceSet& file, ir::Module module, const CompileOptions& options,
               CompileOutput& out) {
  auto start = Clock::now();
  Diagnostics diags;
  interp::EncodedScene scene = interp::encode_scene(module, {.early_outs = options.optimize}, diags);
  out.diagnostics += render_all(diags, file, options.error_limit);
  // Its one generic shader computes in 32 bits and estimates normals by differences.
  if (module.settings.precision != ir::Precision::Fp32)
    out.diagnostics += fmt::format("{}: warning: the interpreter backend computes in fp32 ('precision {}' is for the specialized shader)\n",
                                   path, ir::name_of(module.settings.precision));
  if (!scene.ok()) return;
  out.scene_buffer = std::move(scene.bytes);
  out.glsl = interp::interpreter_glsl(options.instrument_evaluations);
  out.timings.codegen_ms = ms_since(start);
  out.module = std::move(module);
  if (options.stop_after_glsl) {
    out.ok = true;
    return;
  }
  // The generic shader always goes through spirv-opt, as an engine would ship
  // it: -O0 / -O choose only what is done to the scene (IR passes, skips).
  interp::InterpreterSpirv shader = interp::interpreter_spirv(/*optimize=*/true, options.instrument_evaluations);
  if (!shader.cached) {
    out.timings.glslang_ms = shader.result.glslang_ms;
    out.timings.spirv_opt_ms = shader.result.optimize_ms;
    out.timings.spirv_val_ms = shader.result.validate_ms;
  }
  if (!shader.result.ok()) {
    out.internal_error = true;
    out.diagnostics += fmt::format(
        "{}: internal compiler error: the interpreter shader was rejected; this is a bug in sdfc.\n"
        "its GLSL written to {}\n{}",
        path, save_failed_glsl("interpreter", out.glsl), shader.result.error);
    return;
  }
  out.spirv = shader.result.words;
  out.ok = true;
}

}  // namespace

static CompileOutput compile_on_this_thread(std::string_view path, std::string_view source, const CompileOptions& options) {
  CompileOutput out;
  if (source.size() > kMaxSourceBytes) {
    out.diagnostics = fmt::format("{}: error: the file is larger than {} MiB, the limit for a scene file\n", path,
                                  kMaxSourceBytes >> 20);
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
  out.diagnostics = render_all(diags, file, options.error_limit);
  if (!lowered) return out;
  if (const std::string error = assign_parameters(*lowered, options.parameter_values); !error.empty()) {
    out.diagnostics += fmt::format("sdfc: error: {}\n", error);
    return out;
  }
  if (const std::string error = apply_quality_overrides(lowered->settings, options.quality); !error.empty()) {
    out.diagnostics += fmt::format("sdfc: error: {}\n", error);
    return out;
  }

  start = Clock::now();
  passes::PipelineOptions pipeline_options;
  pipeline_options.optimize = options.optimize;
  pipeline_options.print_ir_after = options.print_ir_after;
  pipeline_options.only = options.passes;
  pipeline_options.camera_relative = options.camera_relative;
  passes::PipelineResult piped = passes::run_pipeline(std::move(*lowered), pipeline_options);
  out.timings.passes_ms = ms_since(start);
  out.ir_dumps = std::move(piped.dumps);
  out.diagnostics += render_all(piped.diagnostics, file, options.error_limit);
  if (!piped.errors.empty()) {
    for (const std::string& e : piped.errors) out.diagnostics += fmt::format("sdfc: error: {}\n", e);
    return out;
  }
  // Values that combined into numbers a 32-bit shader cannot hold are the
  // user's to fix, at the object responsible: never an internal error.
  Diagnostics range;
  analysis::check_representable(piped.module, range);
  if (range.has_errors()) {
    out.diagnostics += render_all(range, file, options.error_limit);
    return out;
  }
  Diagnostics view;
  check_view(piped.module, view);
  out.diagnostics += render_all(view, file, options.error_limit);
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
                                                     options.camera_moves});
  } catch (const codegen::NonFiniteLiteral& e) {
    out.internal_error = true;
    out.diagnostics += fmt::format("{}: {}\n", path, e.what());
    return out;
  }
  if (!shader.error.empty()) {
    out.diagnostics += fmt::format("{}: error: {}\n", path, shader.error);
    return out;
  }
  out.glsl = std::move(shader.text);
  out.grids = std::move(shader.grids);
  if (!shader.note.empty()) out.diagnostics += fmt::format("{}: warning: {}\n", path, shader.note);
  // A scene table (large unions as data) travels like the interpreter's scene buffer.
  const auto* table_bytes = reinterpret_cast<const std::byte*>(shader.scene_table.data());
  out.scene_buffer.assign(table_bytes, table_bytes + shader.scene_table.size() * sizeof(float));
  out.timings.codegen_ms = ms_since(start);
  out.module = std::move(piped.module);
  if (options.stop_after_glsl) {
    out.ok = true;
    return out;
  }

  backend::SpirvResult spirv = backend::glsl_to_spirv(out.glsl, {options.optimize});
  out.timings.glslang_ms = spirv.glslang_ms;
  out.timings.spirv_opt_ms = spirv.optimize_ms;
  out.timings.spirv_val_ms = spirv.validate_ms;
  if (!spirv.ok()) {
    out.internal_error = true;
    out.diagnostics += fmt::format(
        "{}: internal compiler error: the generated shader was rejected; this is a bug in sdfc.\n"
        "generated GLSL written to {}\n{}",
        path, save_failed_glsl(path, out.glsl), spirv.error);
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
    out.diagnostics = fmt::format("sdfc: error: '{}' is a directory, not a scene file\n", path);
    out.unreadable_input = true;
    return out;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    CompileOutput out;
    out.diagnostics = fmt::format("sdfc: error: cannot open '{}'\n", path);
    out.unreadable_input = true;
    return out;
  }
  // One byte past the limit at most, never the whole of a huge file or endless pipe.
  std::string source = read_at_most(in, kMaxSourceBytes);
  return compile_source(path, source, options);
}

}  // namespace sdfc
