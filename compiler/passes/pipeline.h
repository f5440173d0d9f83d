// The one ordered list of IR passes, and the runner that verifies and prints
// between them.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "ir/ir.h"

namespace sdfc::passes {

struct Pass {
  const char* name;         // as used by --print-ir-after
  const char* description;
  ir::Module (*run)(const ir::Module&);
};

// In the order they run under -O. -O0 runs none.
std::span<const Pass> optimization_pipeline();

struct PipelineOptions {
  bool optimize = true;
  std::vector<std::string> print_ir_after;  // pass names, or "all"
  bool verify_each = true;                  // run the verifier after every pass
};

struct PipelineResult {
  ir::Module module;
  std::string dumps;                  // requested --print-ir-after text
  std::vector<std::string> errors;    // verifier failures ("after PASS: ...") or unknown pass names
};

PipelineResult run_pipeline(ir::Module module, const PipelineOptions& options);

}  // namespace sdfc::passes
