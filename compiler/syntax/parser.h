// Recursive-descent parser for the grammar in grammar/sdf.ebnf.
#pragma once
#include "diag/diagnostics.h"
#include "syntax/ast.h"

namespace sdfc {

// Blocks nest at most this deep (grammar/reference.md's limits).
inline constexpr int kMaxNesting = 256;

// Parses a whole file. Recovers at line and brace boundaries so one run reports
// several errors; the tree is partial when diagnostics has errors.
ast::File parse(const SourceFile& file, Diagnostics& diagnostics);

}  // namespace sdfc
