#include "passes/pipeline.h"

#include <algorithm>

#include <fmt/format.h>

#include "ir/printer.h"
#include "ir/verifier.h"
#include "passes/fuse_transforms.h"

namespace sdfc::passes {

namespace {

constexpr Pass kPipeline[] = {
    {"fuse-transforms", "merge chains of transforms into one affine map; drop identities", fuse_transforms},
};

bool wants_dump(const PipelineOptions& o, std::string_view name) {
  return std::any_of(o.print_ir_after.begin(), o.print_ir_after.end(),
                     [&](const std::string& s) { return s == "all" || s == name; });
}

}  // namespace

std::span<const Pass> optimization_pipeline() { return kPipeline; }

PipelineResult run_pipeline(ir::Module module, const PipelineOptions& options) {
  PipelineResult result;
  for (const std::string& requested : options.print_ir_after) {
    bool known = requested == "all" || requested == "lower" ||
                 std::any_of(std::begin(kPipeline), std::end(kPipeline), [&](const Pass& p) { return requested == p.name; });
    if (!known) result.errors.push_back(fmt::format("unknown pass '{}' in --print-ir-after", requested));
  }
  if (wants_dump(options, "lower")) result.dumps += fmt::format("; IR after lower\n{}", ir::print(module));
  if (options.optimize) {
    for (const Pass& pass : kPipeline) {
      module = pass.run(module);
      if (options.verify_each)
        for (const std::string& e : ir::verify(module)) result.errors.push_back(fmt::format("after {}: {}", pass.name, e));
      if (wants_dump(options, pass.name)) result.dumps += fmt::format("; IR after {}\n{}", pass.name, ir::print(module));
    }
  }
  result.module = std::move(module);
  return result;
}

}  // namespace sdfc::passes
