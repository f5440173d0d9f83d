// sdfc: scene.sdf → SPIR-V (or GLSL, IR, SPIR-V assembly, reflection). Parses
// flags and calls the library API (<sdfc/sdfc.h>); nothing else lives here.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <sdfc/sdfc.h>

#include "cli/depfile_flags.h"
#include "shell/error_limit_flag.h"
#include "shell/exit_codes.h"
#include "cli/glslc_flags.h"
#include "shell/quality_flags.h"
#include "output_file.h"

namespace {

namespace api = sdfc::api;

int usage_error(const std::string& message) {
  std::cerr << "sdfc: error: " << message << "\n";
  return sdfc::cli::kUsageError;
}

// Diagnostics go to stderr in the chosen format; the text one is clang's.
void print_diagnostics(const api::Result& result, const std::string& format) {
  if (format == "json") std::cerr << api::diagnostics_json(result);
  else if (format == "sarif") std::cerr << api::diagnostics_sarif(result);
  else std::cerr << result.diagnostics_text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sdfc: compiles a signed-distance-function scene into a specialized raymarching compute shader", "sdfc"};
  std::string input, output, emit, reflection_file, diagnostics_format = "text", target_env = "vulkan1.1";
  int opt_level = 1;
  api::Options options;
  sdfc::cli::add_quality_flags(app, [&options](const std::string& knob, const std::string& value) {
    std::string error = api::check_quality_knob(knob, value);
    if (error.empty()) options.quality.emplace_back(knob, value);
    return error;
  });
  bool print_after_all = false, show_time = false, preprocess = false;
  app.add_option("input", input, "scene file (.sdf)")->required();
  app.add_option("-o", output,
                 "output file ('-' for stdout); default: <input>.spv, or stdout for text; a .json name with no --emit "
                 "writes the reflection");
  app.add_option("--emit", emit,
                 "what to write: spirv (default), glsl, ir, spvasm, reflection (the bindings, push constants and "
                 "parameters as JSON), scene (the interpreter's scene buffer as text), grid (each scene grid's cells and lists)")
      ->check(CLI::IsMember({"spirv", "glsl", "ir", "spvasm", "reflection", "scene", "grid"}));
  app.add_flag("-E", preprocess, "write the generated GLSL (the same as --emit glsl), to stdout unless -o");
  app.add_option("--reflection", reflection_file, "also write the reflection JSON to FILE, with the shader (one commit of both)");
  app.add_option("--target-env", target_env, "the Vulkan version the SPIR-V is for (SPIR-V 1.0, 1.3, 1.5, 1.6; 'vulkan' is 1.0, as in glslc)")
      ->check(CLI::IsMember({"vulkan", "vulkan1.0", "vulkan1.1", "vulkan1.2", "vulkan1.3"}))
      ->capture_default_str();
  app.add_option("--diagnostics-format", diagnostics_format,
                 "errors and warnings on stderr as clang-style text, JSON (schemas/diagnostics.schema.json) or SARIF 2.1.0")
      ->check(CLI::IsMember({"text", "json", "sarif"}))
      ->capture_default_str();
  std::string grids = "auto";
  app.add_option("--scene-grids", grids,
                 "-O: large unions as a compile-time grid: auto (above the measured crossover), always "
                 "(every union of more than 16 operands), off (scene tables)")
      ->check(CLI::IsMember({"auto", "always", "off"}))
      ->capture_default_str();
  std::string backend = "specialized";
  app.add_option("--backend", backend,
                 "specialized: a shader for this scene; interpret: the generic interpreter shader, "
                 "and the scene buffer written beside it as <output>.scene")
      ->check(CLI::IsMember({"specialized", "interpret"}))
      ->capture_default_str();
  std::string kernel = "render";
  app.add_option("--kernel", kernel,
                 "render: sphere-trace and shade an image; field: the distance, material and normal at points "
                 "the host writes into the output buffer (a mesher's or a collision query's kernel; see the reflection)")
      ->check(CLI::IsMember({"render", "field"}))
      ->capture_default_str();
  app.add_option("-O", opt_level, "optimization level: -O0 (none) or -O / -O1 (default)")
      ->expected(0, 1)
      ->default_str("1")
      ->check(CLI::Range(0, 1));
  app.add_option("--passes", options.passes, "run only these optimization passes, comma-separated (see --list-passes)")->delimiter(',');
  bool list_passes = false;
  app.add_flag("--list-passes", list_passes, "list the pass pipeline and exit");
  app.add_option("--print-ir-after", options.print_ir_after, "print the IR after PASS (or 'lower') to stderr");
  app.add_flag("--print-ir-after-all", print_after_all, "print the IR after every pass to stderr");
  app.add_flag("--time", show_time, "print compile-time breakdown to stderr");
  bool absolute = false;
  app.add_flag("--absolute-coordinates", absolute,
               "keep world coordinates in the shader (no camera-relative shift; to compare precision)");
  app.set_version_flag("--version", fmt::format("sdfc {}", api::kVersion));
  app.footer("Also: -ferror-limit=N  stop showing errors after N (default 20; 0: no limit)\n"
             "      -mfmt=bin|c|num  SPIR-V as binary (default), a C initializer list {0x07230203,...}, or the bare numbers\n"
             "      -M  write the Make rule of the scene's dependencies (itself and its includes) and nothing else\n"
             "      -MD  compile and write that rule too;  -MF FILE  where (default: stdout for -M, <output>.d for -MD)\n"
             "      -MT TARGET  the rule's target (default: the output file)\n"
             "Exit status: 0 success, 1 errors in the scene, 2 a bad command line or a file that cannot be read or written.");
  sdfc::cli::ErrorLimitFlag limit_flag = sdfc::cli::take_error_limit(argc, argv, options.error_limit);
  sdfc::cli::DepfileFlags depfile = sdfc::cli::take_depfile_flags(limit_flag.rest);
  sdfc::cli::OutputFormatFlag format_flag = sdfc::cli::take_output_format(depfile.rest);
  try {
    if (!limit_flag.error.empty()) throw CLI::ValidationError(limit_flag.error);
    if (!depfile.error.empty()) throw CLI::ValidationError(depfile.error);
    app.parse(static_cast<int>(format_flag.rest.size()), format_flag.rest.data());
  } catch (const CLI::ParseError& e) {
    // --list-passes needs no input file.
    bool listing = false;
    for (int i = 1; i < argc; ++i) listing |= std::string_view(argv[i]) == "--list-passes";
    if (!listing) return app.exit(e) == 0 ? sdfc::cli::kOk : sdfc::cli::kUsageError;
    list_passes = true;
  }
  if (list_passes) {
    for (const api::PassInfo& pass : api::passes())
      std::cout << fmt::format("{:<24} {}{}\n", pass.name, pass.description, pass.always ? " (always runs)" : "");
    return sdfc::cli::kOk;
  }

  if (preprocess) {
    if (!emit.empty() && emit != "glsl") return usage_error("-E writes GLSL; it cannot be combined with --emit " + emit);
    emit = "glsl";
  }
  if (emit.empty()) emit = std::filesystem::path(output).extension() == ".json" ? "reflection" : "spirv";
  const std::string& spirv_format = format_flag.format.empty() ? std::string("bin") : format_flag.format;
  if (!api::is_spirv_format(spirv_format))
    return usage_error(fmt::format("invalid value '{}' in '-mfmt={}' (bin, c or num)", spirv_format, spirv_format));
  if (!format_flag.format.empty() && emit != "spirv")
    return usage_error("-mfmt formats SPIR-V; it cannot be combined with --emit " + emit);
  if (!reflection_file.empty() && emit != "spirv") return usage_error("--reflection is written beside SPIR-V, not --emit " + emit);

  options.optimize = opt_level != 0;
  options.camera_relative = !absolute;
  if (print_after_all) options.print_ir_after.push_back("all");
  options.scene_grids = grids == "always" ? api::SceneGrids::Always : grids == "off" ? api::SceneGrids::Off : api::SceneGrids::Auto;
  // glslc's plain "vulkan" is Vulkan 1.0.
  options.target_env = target_env == "vulkan1.0" || target_env == "vulkan" ? api::TargetEnv::Vulkan1_0
                       : target_env == "vulkan1.2" ? api::TargetEnv::Vulkan1_2
                       : target_env == "vulkan1.3" ? api::TargetEnv::Vulkan1_3
                                                   : api::TargetEnv::Vulkan1_1;
  options.glsl_only = emit == "glsl" || emit == "ir" || emit == "scene" || emit == "grid" || depfile.only_rule;
  const bool interpret = backend == "interpret";
  if (interpret) options.backend = api::Backend::Interpret;
  if (kernel == "field") options.kernel = api::Kernel::FieldProbe;
  if (emit == "scene" && !interpret) return usage_error("--emit scene needs --backend interpret");
  const bool binary = emit == "spirv";
  // The interpreter's SPIR-V comes with its scene buffer, which needs a file of its own.
  if (interpret && binary && output == "-")
    return usage_error("--backend interpret writes the scene buffer beside the shader: give -o FILE, not -o -");
  if (output.empty()) output = binary ? std::filesystem::path(input).stem().string() + ".spv" : "-";
  // Nothing is written beside a device or pipe (-o /dev/null): no sidecar, no default depfile.
  const bool special_output = output != "-" && sdfc::is_device_or_pipe(output);
  options.shader_file = binary && output != "-" && !special_output ? output : "";

  api::Result result = api::compile_file(input, options);
  std::cerr << result.ir_dumps;
  print_diagnostics(result, diagnostics_format);
  if (!result.ok) return api::exit_status(result);

  if (show_time) {
    const api::Timings& t = result.timings;
    std::cerr << fmt::format("frontend {:.2f} ms, passes {:.2f} ms, codegen {:.2f} ms, glslang {:.2f} ms, spirv-opt {:.2f} ms, "
                             "spirv-val {:.2f} ms, total {:.2f} ms\n",
                             t.frontend_ms, t.passes_ms, t.codegen_ms, t.glslang_ms, t.spirv_opt_ms, t.spirv_val_ms, t.total_ms());
  }

  const std::filesystem::path inputs[] = {input};
  std::string rule;
  if (depfile.wanted()) {
    std::string target = !depfile.target.empty() ? depfile.target : output == "-" ? std::filesystem::path(input).stem().string() + ".spv" : output;
    rule = api::depfile_rule(target, input, result.dependencies);
  }
  sdfc::OutputFiles files;
  auto stage = [&](const std::string& path, std::span<const char> bytes) {
    std::string error = sdfc::check_output_path(path, inputs);
    return error.empty() ? files.add(path, bytes) : error;
  };
  if (depfile.only_rule) {  // -M: the rule is the output
    if (depfile.file.empty() || depfile.file == "-") {
      std::fwrite(rule.data(), 1, rule.size(), stdout);
      return sdfc::cli::kOk;
    }
    std::string error = stage(depfile.file, rule);
    if (error.empty()) error = files.commit();
    return error.empty() ? sdfc::cli::kOk : usage_error(error);
  }
  const std::string depfile_path =
      !depfile.with_compile ? "" : !depfile.file.empty() ? depfile.file : output == "-" || special_output ? "" : output + ".d";
  if (depfile.with_compile && depfile_path.empty())
    return usage_error(fmt::format("-MD with -o {} needs -MF FILE for the depfile", output));

  // The shader and, for a scene buffer (the interpreter's scene or a scene
  // table), its sidecar read beside the .spv, the reflection and the depfile:
  // all replaced, or none.
  std::string text;
  if (binary) text = api::format_spirv(result.spirv, spirv_format);
  else if (emit == "glsl") text = result.glsl;
  else if (emit == "ir") text = result.ir;
  else if (emit == "spvasm") text = api::spirv_assembly(result.spirv);
  else if (emit == "reflection") text = result.reflection;
  else if (emit == "scene") text = api::scene_buffer_text(result);
  else if (emit == "grid") text = result.grid_report.empty() ? "no scene grid: no union is large enough, or -O0\n" : result.grid_report;

  std::string error;
  if (!depfile_path.empty()) error = stage(depfile_path, rule);
  if (error.empty() && !reflection_file.empty()) error = stage(reflection_file, result.reflection);
  if (error.empty() && output != "-") error = stage(output, text);
  if (error.empty() && output != "-" && !special_output && binary && !result.sidecar.empty())
    error = stage(output + ".scene", result.sidecar);
  if (error.empty()) error = files.commit();
  if (!error.empty()) return usage_error(error);
  if (output == "-") std::fwrite(text.data(), 1, text.size(), stdout);
  return sdfc::cli::kOk;
}
