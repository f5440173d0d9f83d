// `--param NAME=VALUE`: a live parameter's value for one render, instead of
// its declared default. The shader does not change (a parameter is a push
// constant, and every analysis already assumed its whole range).
#pragma once
#include <span>
#include <string>

#include "ir/ir.h"

namespace sdfc {

// Sets module.parameters[i].value for each "NAME=VALUE". Returns "" or the
// first error: not NAME=VALUE, an unknown name (with "did you mean"), a value
// that is not a finite number, or one outside the declared [min, max].
std::string assign_parameters(ir::Module& module, std::span<const std::string> assignments);

}  // namespace sdfc
