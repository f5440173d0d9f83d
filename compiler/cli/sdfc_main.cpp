// sdfc: scene.sdf → SPIR-V (or GLSL, IR, SPIR-V assembly). Parses flags and
// calls the library; nothing else lives here.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "backend/interpreter/scene_encoding.h"
#include "backend/spirv_backend.h"
#include "cli/depfile_flags.h"
#include "cli/error_limit_flag.h"
#include "cli/exit_codes.h"
#include "cli/quality_flags.h"
#include "driver/compile.h"
#include "driver/depfile.h"
#include "driver/scene_sidecar.h"
#include "output_file.h"
#include "passes/pipeline.h"

int main(int argc, char** argv) {
  CLI::App app{"sdfc: compiles a signed-distance-function scene into a specialized raymarching compute shader", "sdfc"};
  std::string input, output, emit = "spirv";
  int opt_level = 1;
  sdfc::CompileOptions options;
  sdfc::cli::add_quality_flags(app, options.quality);
  std::vector<std::string> print_after;
  bool print_after_all = false, show_time = false;
  app.add_option("input", input, "scene file (.sdf)")->required();
  app.add_option("-o", output, "output file ('-' for stdout); default: <input>.spv, or stdout for text");
  app.add_option("--emit", emit,
                 "what to write (scene: the interpreter's scene buffer as text; grid: each scene grid's cells and lists)")
      ->check(CLI::IsMember({"spirv", "glsl", "ir", "spvasm", "scene", "grid"}));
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
  app.add_option("-O", opt_level, "optimization level: -O0 (none) or -O / -O1 (default)")
      ->expected(0, 1)
      ->default_str("1")
      ->check(CLI::Range(0, 1));
  std::vector<std::string> only_passes;
  app.add_option("--passes", only_passes, "run only these optimization passes, comma-separated (see --list-passes)")->delimiter(',');
  bool list_passes = false;
  app.add_flag("--list-passes", list_passes, "list the pass pipeline and exit");
  app.add_option("--print-ir-after", print_after, "print the IR after PASS (or 'lower') to stderr");
  app.add_flag("--print-ir-after-all", print_after_all, "print the IR after every pass to stderr");
  app.add_flag("--time", show_time, "print compile-time breakdown to stderr");
  bool absolute = false;
  app.add_flag("--absolute-coordinates", absolute,
               "keep world coordinates in the shader (no camera-relative shift; to compare precision)");
  app.set_version_flag("--version", "sdfc 0.1.0");
  app.footer("Also: -ferror-limit=N  stop showing errors after N (default 20; 0: no limit)\n"
             "      -M  write the Make rule of the scene's dependencies (itself and its includes) and nothing else\n"
             "      -MD  compile and write that rule too;  -MF FILE  where (default: stdout for -M, <output>.d for -MD)\n"
             "      -MT TARGET  the rule's target (default: the output file)");
  sdfc::cli::ErrorLimitFlag limit_flag = sdfc::cli::take_error_limit(argc, argv, options.error_limit);
  sdfc::cli::DepfileFlags depfile = sdfc::cli::take_depfile_flags(limit_flag.rest);
  try {
    if (!limit_flag.error.empty()) throw CLI::ValidationError(limit_flag.error);
    if (!depfile.error.empty()) throw CLI::ValidationError(depfile.error);
    app.parse(static_cast<int>(depfile.rest.size()), depfile.rest.data());
  } catch (const CLI::ParseError& e) {
    // --list-passes needs no input file.
    bool listing = false;
    for (int i = 1; i < argc; ++i) listing |= std::string_view(argv[i]) == "--list-passes";
    if (!listing) return app.exit(e) == 0 ? sdfc::cli::kOk : sdfc::cli::kUsageError;
    list_passes = true;
  }
  if (list_passes) {
    for (const sdfc::passes::Pass& pass : sdfc::passes::pass_pipeline())
      std::cout << fmt::format("{:<24} {}{}\n", pass.name, pass.description, pass.always ? " (always runs)" : "");
    return 0;
  }

  options.optimize = opt_level != 0;
  options.print_ir_after = print_after;
  options.passes = only_passes;
  options.camera_relative = !absolute;
  if (print_after_all) options.print_ir_after.push_back("all");
  options.scene_grids = grids == "always" ? sdfc::codegen::GridChoice::Always
                        : grids == "off"  ? sdfc::codegen::GridChoice::Off
                                          : sdfc::codegen::GridChoice::Auto;
  options.stop_after_glsl = emit == "glsl" || emit == "ir" || emit == "scene" || emit == "grid" || depfile.only_rule;
  bool interpret = backend == "interpret";
  if (interpret) options.backend = sdfc::Backend::Interpret;
  if (emit == "scene" && !interpret) {
    std::cerr << "sdfc: error: --emit scene needs --backend interpret\n";
    return sdfc::cli::kUsageError;
  }
  // The interpreter's SPIR-V comes with its scene buffer, which needs a file of its own.
  if (interpret && emit == "spirv" && output == "-") {
    std::cerr << "sdfc: error: --backend interpret writes the scene buffer beside the shader: give -o FILE, not -o -\n";
    return sdfc::cli::kUsageError;
  }

  sdfc::CompileOutput result = sdfc::compile_file(input, options);
  std::cerr << result.ir_dumps << result.diagnostics;
  if (!result.ok) return result.unreadable_input ? sdfc::cli::kUsageError : sdfc::cli::kInputError;

  std::string text;
  if (emit == "glsl") text = result.glsl;
  else if (emit == "ir") text = result.ir_text;
  else if (emit == "spvasm") text = sdfc::backend::disassemble(result.spirv);
  else if (emit == "scene") text = sdfc::interp::disassemble_scene(result.scene_buffer);
  else if (emit == "grid") text = result.grids.report.empty() ? "no scene grid: no union is large enough, or -O0\n" : result.grids.report;

  if (show_time) {
    const sdfc::CompileTimings& t = result.timings;
    std::cerr << fmt::format("frontend {:.2f} ms, passes {:.2f} ms, codegen {:.2f} ms, glslang {:.2f} ms, spirv-opt {:.2f} ms, "
                             "spirv-val {:.2f} ms, total {:.2f} ms\n",
                             t.frontend_ms, t.passes_ms, t.codegen_ms, t.glslang_ms, t.spirv_opt_ms, t.spirv_val_ms, t.total_ms());
  }

  bool binary = emit == "spirv";
  if (output.empty()) output = binary ? std::filesystem::path(input).stem().string() + ".spv" : "-";
  const std::filesystem::path inputs[] = {input};
  std::string rule;
  if (depfile.wanted()) {
    std::string target = !depfile.target.empty() ? depfile.target : output == "-" ? std::filesystem::path(input).stem().string() + ".spv" : output;
    rule = sdfc::make_depfile(target, input, result.dependencies);
  }
  if (depfile.only_rule) {  // -M: the rule is the output
    if (depfile.file.empty() || depfile.file == "-") {
      std::fwrite(rule.data(), 1, rule.size(), stdout);
      return sdfc::cli::kOk;
    }
    sdfc::OutputFiles files;
    std::string error = sdfc::check_output_path(depfile.file, inputs);
    if (error.empty()) error = files.add(depfile.file, rule);
    if (error.empty()) error = files.commit();
    if (!error.empty()) {
      std::cerr << "sdfc: error: " << error << "\n";
      return sdfc::cli::kUsageError;
    }
    return sdfc::cli::kOk;
  }
  const std::string depfile_path = !depfile.with_compile ? "" : !depfile.file.empty() ? depfile.file : output == "-" ? "" : output + ".d";
  if (depfile.with_compile && depfile_path.empty()) {
    std::cerr << "sdfc: error: -MD with -o - needs -MF FILE for the depfile\n";
    return sdfc::cli::kUsageError;
  }
  std::span<const char> bytes = binary ? std::span<const char>(reinterpret_cast<const char*>(result.spirv.data()),
                                                               result.spirv.size() * sizeof(std::uint32_t))
                                       : std::span<const char>(text.data(), text.size());
  if (output == "-" && depfile_path.empty()) {
    std::fwrite(bytes.data(), 1, bytes.size(), stdout);
    return 0;
  }
  // The shader and, for the interpreter's scene or a specialized shader's
  // scene table, its sidecar (read by sdfr beside the .spv), and the depfile:
  // all replaced, or none.
  const bool sidecar = binary && !result.scene_buffer.empty();
  sdfc::OutputFiles files;
  std::string error;
  if (!depfile_path.empty()) {
    error = sdfc::check_output_path(depfile_path, inputs);
    if (error.empty()) error = files.add(depfile_path, rule);
  }
  if (output == "-") {
    if (error.empty()) error = files.commit();
    if (!error.empty()) {
      std::cerr << "sdfc: error: " << error << "\n";
      return sdfc::cli::kUsageError;
    }
    std::fwrite(bytes.data(), 1, bytes.size(), stdout);
    return 0;
  }
  if (error.empty()) error = sdfc::check_output_path(output, inputs);
  if (error.empty() && sidecar) error = sdfc::check_output_path(output + ".scene", inputs);
  if (sidecar) {
    // The sidecar's header and checksum, and the same checksum as a tag in the shader.
    sdfc::PairedOutputs paired = sdfc::pair_with_sidecar(result.spirv, result.scene_buffer);
    if (error.empty())
      error = files.add(output, std::span<const char>(reinterpret_cast<const char*>(paired.spirv.data()),
                                                      paired.spirv.size() * sizeof(std::uint32_t)));
    if (error.empty()) error = files.add(output + ".scene", paired.sidecar);
  } else if (error.empty()) {
    error = files.add(output, bytes);
  }
  if (error.empty()) error = files.commit();
  if (!error.empty()) {
    std::cerr << "sdfc: error: " << error << "\n";
    return sdfc::cli::kUsageError;
  }
  return sdfc::cli::kOk;
}
