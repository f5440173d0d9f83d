// Splits scene source into tokens. Newlines are tokens: they end a property.
#pragma once
#include <vector>

#include "diag/diagnostics.h"
#include "syntax/token.h"

namespace sdfc {

// Always ends with EndOfFile. Bad characters and numbers are reported and skipped.
// Spans are `base` + the offset in `file` (its place in a SourceSet).
std::vector<Token> lex(const SourceFile& file, Diagnostics& diagnostics, std::uint32_t base = 0);

}  // namespace sdfc
