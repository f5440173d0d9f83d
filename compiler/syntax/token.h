#pragma once
#include <string_view>

#include "diag/source.h"

namespace sdfc {

enum class TokenKind {
  Identifier, Number, String, LBrace, RBrace, Semicolon, Newline, EndOfFile,
  // Expressions.
  Plus, Minus, Star, Slash, LParen, RParen, Comma, Equals,
};

struct Token {
  TokenKind kind = TokenKind::EndOfFile;
  Span span;
  std::string_view text;  // view into the SourceFile
  double number = 0;      // for Number
  bool invalid = false;   // a Number or String that was reported bad; later stages skip it silently
  // Whitespace (or a line start) directly before it: `0 -1` is two values,
  // `a - 1` and `a-1` one (a sign glued to what follows, apart from what precedes, starts a value).
  bool space_before = false;
};

const char* token_kind_name(TokenKind kind);

}  // namespace sdfc
