// AST → IR, checking meaning on the way: known names, argument counts and
// types, valid values. Nothing downstream sees the AST.
#pragma once
#include <optional>

#include "diag/diagnostics.h"
#include "ir/ir.h"
#include "syntax/ast.h"

namespace sdfc {

// Returns no module when any error was reported.
std::optional<ir::Module> lower(const ast::File& file, Diagnostics& diagnostics);

}  // namespace sdfc
