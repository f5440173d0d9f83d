// Splits scene source into tokens. Newlines are tokens: they end a property.
#pragma once
#include <vector>

#include "diag/diagnostics.h"
#include "syntax/token.h"

namespace sdfc {

// Always ends with EndOfFile. Bad characters and numbers are reported and skipped.
std::vector<Token> lex(const SourceFile& file, Diagnostics& diagnostics);

}  // namespace sdfc
