#include "passes/pipeline.h"

#include <algorithm>

#include <fmt/format.h>

#include "ir/printer.h"
#include "ir/verifier.h"
#include "passes/camera_relative.h"
#include "passes/distortion_guards.h"
#include "passes/fit_to_view.h"
#include "passes/fuse_transforms.h"
#include "passes/local_step_scale.h"
#include "passes/simplify.h"
#include "passes/step_scale.h"
#include "passes/union_bvh.h"
#include "passes/zero_blends.h"

namespace sdfc::passes {

namespace {

template <ir::Module (*F)(const ir::Module&)>
ir::Module no_context(const ir::Module& m, PassContext&) {
  return F(m);
}

constexpr const char* kCameraRelative = "camera-relative";
constexpr const char* kLocalStepScale = "local-step-scale";

constexpr Pass kPipeline[] = {
    {"fit-to-view", "scale the hit tolerance, max_distance and occlusion reach the scene leaves unset to its viewing distance", no_context<fit_to_view>, true},
    {kCameraRelative, "move the origin to the camera (in double precision) so the shader's coordinates are small", make_camera_relative, true},
    {"lower-zero-blends", "smooth operators with k = 0 become the exact hard operators", no_context<lower_zero_blends>},
    {"fuse-transforms", "merge chains of transforms into one affine map; drop identities", no_context<fuse_transforms>},
    {"fold-constants", "union(x,x) = x, nested rounds add up, uniform scales fold into primitive sizes", no_context<fold_constants>},
    {"eliminate-dead-subtrees", "drop subtractions whose cutter cannot reach the shape", no_context<eliminate_dead_subtrees>},
    {"union-bvh", "regroup chains of unions into a balanced bounding-sphere hierarchy", no_context<build_union_bvh>},
    {"distortion-guards", "give twists and bends the bounding-sphere guard that bounds their stretch", no_context<set_distortion_guards>, true},
    {kLocalStepScale, "divide a distorted subtree's distance by its Lipschitz bound where it joins a hard operator", no_context<reduce_steps_locally>, true},
    {"step-scale", "bound the field's Lipschitz constant L and march with steps d / L", set_step_scale, true},
};

bool wants_dump(const PipelineOptions& o, std::string_view name) {
  return std::any_of(o.print_ir_after.begin(), o.print_ir_after.end(),
                     [&](const std::string& s) { return s == "all" || s == name; });
}

}  // namespace

std::span<const Pass> pass_pipeline() { return kPipeline; }

PipelineResult run_pipeline(ir::Module module, const PipelineOptions& options) {
  PipelineResult result;
  for (const std::string& requested : options.print_ir_after) {
    bool known = requested == "all" || requested == "lower" ||
                 std::any_of(std::begin(kPipeline), std::end(kPipeline), [&](const Pass& p) { return requested == p.name; });
    if (!known) result.errors.push_back(fmt::format("unknown pass '{}' in --print-ir-after", requested));
  }
  for (const std::string& requested : options.only) {
    bool known = std::any_of(std::begin(kPipeline), std::end(kPipeline), [&](const Pass& p) { return requested == p.name; });
    if (!known) result.errors.push_back(fmt::format("unknown pass '{}' in --passes", requested));
  }
  auto selected = [&](const Pass& pass) {
    if (std::string_view(pass.name) == kCameraRelative) return options.camera_relative;
    if (std::string_view(pass.name) == kLocalStepScale) return options.divide_locally;
    if (pass.always) return true;
    if (!options.optimize) return false;
    return options.only.empty() || std::find(options.only.begin(), options.only.end(), pass.name) != options.only.end();
  };
  if (wants_dump(options, "lower")) result.dumps += fmt::format("; IR after lower\n{}", ir::print(module));
  PassContext context;
  for (const Pass& pass : kPipeline) {
    if (!selected(pass)) continue;
    {
      module = pass.run(module, context);
      if (options.verify_each)
        for (const std::string& e : ir::verify(module)) result.errors.push_back(fmt::format("after {}: {}", pass.name, e));
      if (wants_dump(options, pass.name)) result.dumps += fmt::format("; IR after {}\n{}", pass.name, ir::print(module));
    }
  }
  result.module = std::move(module);
  result.diagnostics = std::move(context.diagnostics);
  return result;
}

}  // namespace sdfc::passes
