// The one ordered list of IR passes, and the runner that verifies and prints
// between them.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "ir/ir.h"
#include "passes/pass_context.h"

namespace sdfc::passes {

struct Pass {
  const char* name;  // as used by --print-ir-after
  const char* description;
  ir::Module (*run)(const ir::Module&, PassContext&);
  bool always = false;  // part of the meaning (runs at -O0 too), not an optimization
};

// Every pass, in the order they run. -O0 runs only those marked `always`.
std::span<const Pass> pass_pipeline();

struct PipelineOptions {
  bool optimize = true;
  std::vector<std::string> print_ir_after;  // pass names, or "all"
  // --passes=: run only these optimization passes (in pipeline order); empty = all of them.
  std::vector<std::string> only;
  bool verify_each = true;                  // run the verifier after every pass
  // Off: the shader works in world coordinates (to measure what the
  // camera-relative pass buys; sdfc --absolute-coordinates).
  bool camera_relative = true;
  // Off: no local-step-scale, so the field is the scene's as written and
  // every step is divided by the whole scene's bound instead (the
  // differential tester's reference; a way to measure the pass).
  bool divide_locally = true;
};

struct PipelineResult {
  ir::Module module;
  std::string dumps;                  // requested --print-ir-after text
  std::vector<std::string> errors;    // verifier failures ("after PASS: ...") or unknown pass names
  Diagnostics diagnostics;            // warnings from passes, with source spans
};

PipelineResult run_pipeline(ir::Module module, const PipelineOptions& options);

}  // namespace sdfc::passes
