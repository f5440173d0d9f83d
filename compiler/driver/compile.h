// The library entry point: one call from scene source to every artefact.
// The sdfc and sdfr command-line tools are thin shells over this.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "backend/spirv_backend.h"
#include "codegen/glsl_codegen.h"
#include "codegen/scene_grid.h"
#include "codegen/scene_table.h"
#include "diag/diagnostics.h"
#include "driver/quality_overrides.h"
#include "ir/ir.h"

namespace sdfc {

enum class Backend {
  Specialized,  // one shader specialized to the scene (default)
  Interpret,    // the generic interpreter shader, and the scene as data (CompileOutput::scene_buffer)
};

// Larger scene files are refused (grammar/reference.md's limits): a scene of
// the most objects allowed (ir::kMaxObjects) is a few MiB.
inline constexpr std::size_t kMaxSourceBytes = std::size_t{16} << 20;

struct CompileOptions {
  Backend backend = Backend::Specialized;
  bool optimize = true;                      // -O (default) / -O0
  std::vector<std::string> print_ir_after;   // pass names; "all" for every pass
  std::vector<std::string> passes;           // --passes=: only these optimization passes; empty = all
  bool stop_after_glsl = false;              // skip glslang (for --emit glsl|ir)
  // The camera-relative pass (passes/camera_relative.h); off only to measure it.
  bool camera_relative = true;
  // The local-step-scale pass (passes/pipeline.h, divide_locally); off for a
  // field as written (the differential tester's reference).
  bool divide_locally = true;
  // A viewer moves the camera: the shader reads it from the push constants
  // (interface.h's live camera) and keeps the code for rays that start
  // inside a solid, whatever the scene's own camera sees. (The interpreter's
  // shader always does both.)
  bool camera_moves = false;
  // Benchmarks: count primitive evaluations per pixel; the shader then writes
  // (count, 0, 0, t) instead of the shaded colour. See interface.h.
  bool instrument_evaluations = false;
  // -O: unions of more than 128 operands as a scene table walked this way
  // (codegen/scene_table.h); Off keeps them straight-line code. Preorder is
  // the walk measured on the H100; the bench's O-code and O-nearest variants
  // compare the others.
  codegen::TableWalk scene_tables = codegen::TableWalk::Preorder;
  // With scene tables: the largest unions as a compile-time grid instead
  // (codegen/scene_grid.h). Auto: above the crossover measured on the GPU.
  codegen::GridChoice scene_grids = codegen::GridChoice::Auto;
  // "NAME=VALUE": live parameter values instead of their defaults
  // (driver/parameter_values.h); the runtime pushes them, the interpreter
  // bakes them into its scene buffer.
  std::vector<std::string> parameter_values;
  // Quality knobs from the command line, over the scene file's `render { }`.
  QualityOverrides quality;
  // `include` reads files relative to the scene's path; off, every include is
  // an error (a scene from memory with no directory, as the fuzzers compile).
  bool includes = true;
  // Errors shown per stage before the rest are only counted (-ferror-limit=N; 0: all).
  std::size_t error_limit = kDefaultErrorLimit;
  // The Vulkan version the SPIR-V is for (--target-env).
  backend::TargetEnv target_env = backend::kDefaultTargetEnv;
  // Render an image, or probe the field at given points (--kernel field).
  codegen::Kernel kernel = codegen::Kernel::Render;
};

struct CompileTimings {
  double frontend_ms = 0;  // lex + parse + check + lower
  double passes_ms = 0;
  double codegen_ms = 0;
  double glslang_ms = 0;
  double spirv_opt_ms = 0;
  double spirv_val_ms = 0;
  double total_ms() const {
    return frontend_ms + passes_ms + codegen_ms + glslang_ms + spirv_opt_ms + spirv_val_ms;
  }
};

struct CompileOutput {
  bool ok = false;
  std::string diagnostics;            // rendered errors/warnings, clang style
  std::vector<LocatedDiagnostic> reported;  // the same as data, with codes (every one, past the error limit too)
  bool unreadable_input = false;      // the file could not be read (an I/O error, not the scene's)
  bool internal_error = false;        // a bug in sdfc, not the scene's fault (the fuzzers' oracle)
  std::optional<ir::Module> module;   // IR after the pass pipeline (what the shader was made from)
  std::string ir_text;                // its text form
  std::string ir_dumps;               // --print-ir-after output
  codegen::GridSummary grids;         // --emit grid: each grid's cells, lists, memory, build time
  std::string glsl;                   // generated compute shader
  std::vector<std::uint32_t> spirv;   // validated SPIR-V
  // For the storage buffer at iface::kSceneBinding; empty when the shader
  // reads none. Backend::Interpret: the encoded scene (layout in
  // shaders/interpreter_layout.h; `glsl` and `spirv` are then the generic
  // interpreter shader, the same for every scene). Specialized: the scene
  // table of a scene with large unions (codegen/scene_table.h), 32-bit floats.
  std::vector<std::byte> scene_buffer;
  CompileTimings timings;
  // Every file the scene included, directly or not, as opened (for depfiles
  // and the viewer's watches); not the scene itself.
  std::vector<std::string> dependencies;
};

// `path` is used for diagnostics only.
CompileOutput compile_source(std::string_view path, std::string_view source,
                             const CompileOptions& options);

// Reads `path`; an unreadable file is reported in `diagnostics`.
CompileOutput compile_file(const std::string& path, const CompileOptions& options);

}  // namespace sdfc
