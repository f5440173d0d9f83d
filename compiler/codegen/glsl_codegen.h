// Verified IR → one GLSL 450 compute shader specialized to the scene.
#pragma once
#include <string>

#include "diag/source.h"
#include "ir/ir.h"

namespace sdfc::codegen {

struct GlslOptions {
  const SourceFile* source = nullptr;  // for "line N" comments; optional
  bool instrument_evaluations = false; // count primitive evaluations (benchmarks)
  bool early_outs = false;             // bounding-sphere early-outs in unions (-O)
};

// Throws std::logic_error when the module fails the verifier: back ends accept
// only verified IR.
std::string generate_glsl(const ir::Module& module, const GlslOptions& options);

}  // namespace sdfc::codegen
