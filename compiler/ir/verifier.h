// Checks the IR's invariants. Back ends accept only verified IR; tests run it
// after every pass.
#pragma once
#include <string>
#include <vector>

#include "ir/ir.h"

namespace sdfc::ir {

// One message per broken invariant; empty when the module is well formed.
std::vector<std::string> verify(const Module& module);

}  // namespace sdfc::ir
