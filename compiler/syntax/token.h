#pragma once
#include <string_view>

#include "diag/source.h"

namespace sdfc {

enum class TokenKind { Identifier, Number, LBrace, RBrace, Semicolon, Newline, EndOfFile };

struct Token {
  TokenKind kind = TokenKind::EndOfFile;
  Span span;
  std::string_view text;  // view into the SourceFile
  double number = 0;      // for Number
  bool invalid = false;   // a Number that was reported bad; later stages skip it silently
};

const char* token_kind_name(TokenKind kind);

}  // namespace sdfc
