// `--param NAME=VALUE`: a live parameter's value for one render, instead of
// its declared default. The shader does not change (a parameter is a push
// constant, and every analysis already assumed its whole range).
#pragma once
#include <span>
#include <string>
#include <vector>

#include "ir/ir.h"

namespace sdfc {

// Sets module.parameters[i].value for each "NAME=VALUE". Returns "" or the
// first error: not NAME=VALUE, an unknown name (with "did you mean"), a value
// that is not a finite number, or one outside the declared [min, max].
std::string assign_parameters(ir::Module& module, std::span<const std::string> assignments);

// The values to push for `module`'s live parameters, by slot: their
// defaults (or what assign_parameters set). A renderer that pushes none
// draws every parameter as 0.
std::vector<float> parameter_push_values(const ir::Module& module);

}  // namespace sdfc
