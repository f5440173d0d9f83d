// Recursive-descent parser for the grammar in grammar/sdf.ebnf.
#pragma once
#include "diag/diagnostics.h"
#include "syntax/ast.h"
#include "syntax/includes.h"

namespace sdfc {

// Blocks nest at most this deep (grammar/reference.md's limits).
inline constexpr int kMaxNesting = 256;
// Parentheses and operators nest at most this deep in one expression.
inline constexpr int kMaxExpressionDepth = 64;
// Operators in one value: every later stage recurses over an expression's
// tree, and a chain `1 + 1 + ...` is as deep as it is long.
inline constexpr int kMaxExpressionOperators = 1024;

// Parses sources.file(0), splicing in what it includes (read through
// `includes`; without it, an include is an error). Recovers at line and brace
// boundaries so one run reports several errors; the tree is partial when
// diagnostics has errors.
ast::File parse(SourceSet& sources, Diagnostics& diagnostics, Includes* includes);
// A single file that includes nothing.
ast::File parse(const SourceFile& file, Diagnostics& diagnostics);

}  // namespace sdfc
