// The stable text form of the IR (`sdfc --emit ir`, `--print-ir-after`).
#pragma once
#include <string>

#include "ir/ir.h"

namespace sdfc::ir {

std::string print(const Module& module);

}  // namespace sdfc::ir
