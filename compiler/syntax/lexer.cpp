#include "syntax/lexer.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>

#include <fmt/format.h>

namespace sdfc {

const char* token_kind_name(TokenKind kind) {
  switch (kind) {
    case TokenKind::Identifier: return "a name";
    case TokenKind::Number: return "a number";
    case TokenKind::String: return "a string";
    case TokenKind::Plus: return "'+'";
    case TokenKind::Minus: return "'-'";
    case TokenKind::Star: return "'*'";
    case TokenKind::Slash: return "'/'";
    case TokenKind::LParen: return "'('";
    case TokenKind::RParen: return "')'";
    case TokenKind::Comma: return "','";
    case TokenKind::Equals: return "'='";
    case TokenKind::LBrace: return "'{'";
    case TokenKind::RBrace: return "'}'";
    case TokenKind::Semicolon: return "';'";
    case TokenKind::Newline: return "end of line";
    case TokenKind::EndOfFile: return "end of file";
  }
  return "?";
}

namespace {

bool is_ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

class Lexer {
 public:
  Lexer(const SourceFile& file, std::uint32_t base, Diagnostics& diags) : src_(file.text()), base_(base), diags_(diags) {}

  std::vector<Token> run() {
    // A UTF-8 byte-order mark, as some Windows editors write, is not text.
    if (src_.starts_with("\xEF\xBB\xBF")) pos_ = 3;
    while (pos_ < src_.size()) step();
    emit(TokenKind::EndOfFile, pos_, pos_);
    return std::move(tokens_);
  }

 private:
  void step() {
    char c = src_[pos_];
    if (c == '#') {  // comment to end of line; the newline itself stays a token
      while (pos_ < src_.size() && src_[pos_] != '\n') ++pos_;
    } else if (c == '\n') {
      emit(TokenKind::Newline, pos_, pos_ + 1);
      ++pos_;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      ++pos_;
    } else if (c == '{') {
      emit(TokenKind::LBrace, pos_, pos_ + 1), ++pos_;
    } else if (c == '}') {
      emit(TokenKind::RBrace, pos_, pos_ + 1), ++pos_;
    } else if (c == ';') {
      emit(TokenKind::Semicolon, pos_, pos_ + 1), ++pos_;
    } else if (is_ident_start(c)) {
      std::size_t begin = pos_;
      while (pos_ < src_.size() && is_ident_char(src_[pos_])) ++pos_;
      emit(TokenKind::Identifier, begin, pos_);
    } else if (is_digit(c) || c == '.' || ((c == '-' || c == '+') && starts_number(pos_ + 1) && !glued_to_value())) {
      number();
    } else if (const TokenKind* op = operator_kind(c)) {
      emit(*op, pos_, pos_ + 1), ++pos_;
    } else if (c == '"') {
      string();
    } else {
      std::size_t begin = pos_;
      // Report a whole UTF-8 sequence as one character.
      ++pos_;
      while (pos_ < src_.size() && (static_cast<unsigned char>(src_[pos_]) & 0xC0) == 0x80) ++pos_;
      std::string_view sequence = src_.substr(begin, pos_ - begin);
      std::optional<char32_t> code = decode_utf8(sequence);
      std::string message;
      if (!code) message = fmt::format("unexpected byte 0x{:02X} (not UTF-8 text)", static_cast<unsigned char>(c));
      else if (*code < 0x80 && std::isprint(static_cast<int>(*code))) message = fmt::format("unexpected character '{}'", sequence);
      else if (*code < 0x80) message = fmt::format("unexpected control character U+{:04X}", static_cast<std::uint32_t>(*code));
      else message = fmt::format("unexpected character '{}' (U+{:04X}); names and numbers are ASCII", sequence, static_cast<std::uint32_t>(*code));
      diags_.error(DiagnosticCode::UnexpectedCharacter, span(begin, pos_), message);
    }
  }

  // The code point of one UTF-8 sequence; nullopt when it is not one.
  static std::optional<char32_t> decode_utf8(std::string_view s) {
    auto byte = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
    if (s.size() == 1) return byte(0) < 0x80 ? std::optional<char32_t>(byte(0)) : std::nullopt;
    int length = byte(0) >= 0xF0 ? 4 : byte(0) >= 0xE0 ? 3 : byte(0) >= 0xC0 ? 2 : 0;
    if (length == 0 || static_cast<int>(s.size()) != length) return std::nullopt;
    char32_t code = byte(0) & (0x7F >> length);
    for (std::size_t i = 1; i < s.size(); ++i) code = (code << 6) | (byte(i) & 0x3F);
    return code;
  }

  static const TokenKind* operator_kind(char c) {
    static constexpr std::pair<char, TokenKind> kOperators[] = {
        {'+', TokenKind::Plus},   {'-', TokenKind::Minus},  {'*', TokenKind::Star},  {'/', TokenKind::Slash},
        {'(', TokenKind::LParen}, {')', TokenKind::RParen}, {',', TokenKind::Comma}, {'=', TokenKind::Equals}};
    for (const auto& [ch, kind] : kOperators)
      if (ch == c) return &kind;
    return nullptr;
  }

  // `a-1` is a subtraction, not `a` and `-1`: a sign directly after a value is an operator.
  bool glued_to_value() const {
    if (tokens_.empty() || pos_ == 0) return false;
    const Token& last = tokens_.back();
    bool value_end = last.kind == TokenKind::Identifier || last.kind == TokenKind::Number || last.kind == TokenKind::RParen;
    return value_end && last.span.end == pos_ + base_;
  }

  // "text": no escapes, on one line (include paths).
  void string() {
    std::size_t begin = pos_++;
    while (pos_ < src_.size() && src_[pos_] != '"' && src_[pos_] != '\n') ++pos_;
    if (pos_ >= src_.size() || src_[pos_] != '"') {
      diags_.error(DiagnosticCode::UnterminatedString, span(begin, pos_), "this string is never closed (a '\"' before the end of the line)");
      emit(TokenKind::String, begin, pos_).invalid = true;
      return;
    }
    ++pos_;
    emit(TokenKind::String, begin, pos_);
  }

  bool starts_number(std::size_t at) const {
    return at < src_.size() && (is_digit(src_[at]) || (src_[at] == '.' && at + 1 < src_.size() && is_digit(src_[at + 1])));
  }

  void number() {
    std::size_t begin = pos_;
    if (src_[pos_] == '-' || src_[pos_] == '+') ++pos_;
    while (pos_ < src_.size() && is_digit(src_[pos_])) ++pos_;
    if (pos_ < src_.size() && src_[pos_] == '.') {
      ++pos_;
      while (pos_ < src_.size() && is_digit(src_[pos_])) ++pos_;
    }
    if (pos_ < src_.size() && (src_[pos_] == 'e' || src_[pos_] == 'E')) {
      std::size_t save = pos_++;
      if (pos_ < src_.size() && (src_[pos_] == '-' || src_[pos_] == '+')) ++pos_;
      if (pos_ < src_.size() && is_digit(src_[pos_])) {
        while (pos_ < src_.size() && is_digit(src_[pos_])) ++pos_;
      } else {
        pos_ = save;  // "2e" is the number 2 followed by the name e
      }
    }
    // A number glued to letters or another point ("1.5m", "3x", "1.2.3") is a typo, not two tokens.
    std::size_t end = pos_;
    while (pos_ < src_.size() && (is_ident_char(src_[pos_]) || src_[pos_] == '.')) ++pos_;
    if (pos_ != end) {
      diags_.error(DiagnosticCode::InvalidNumber, span(begin, pos_), fmt::format("invalid number '{}'", src_.substr(begin, pos_ - begin)));
      emit(TokenKind::Number, begin, pos_).invalid = true;
      return;
    }
    std::string_view text = src_.substr(begin, end - begin);
    if (text == "." || text == "-." || text == "+.") {
      diags_.error(DiagnosticCode::InvalidNumber, span(begin, end), fmt::format("invalid number '{}'", text));
      emit(TokenKind::Number, begin, end).invalid = true;
      return;
    }
    const char* first = text.data() + (text[0] == '+' ? 1 : 0);
    double value = 0;
    auto [ptr, ec] = std::from_chars(first, text.data() + text.size(), value);
    if (ec == std::errc::result_out_of_range || !std::isfinite(value)) {
      // from_chars reports underflow as out of range too; a tiny value is still a value.
      bool underflow = ec == std::errc::result_out_of_range && std::strtod(std::string(text).c_str(), nullptr) == 0.0;
      if (!underflow) {
        diags_.error(DiagnosticCode::NumberOutOfRange, span(begin, end), fmt::format("number '{}' is out of range", text));
        emit(TokenKind::Number, begin, end).invalid = true;
        return;
      }
      value = 0.0;
    } else if (ec != std::errc() || ptr != text.data() + text.size()) {
      diags_.error(DiagnosticCode::InvalidNumber, span(begin, end), fmt::format("invalid number '{}'", text));
      emit(TokenKind::Number, begin, end).invalid = true;
      return;
    }
    Token& t = emit(TokenKind::Number, begin, end);
    t.number = value;
  }

  Token& emit(TokenKind kind, std::size_t begin, std::size_t end) {
    Token t{kind, span(begin, end), src_.substr(begin, end - begin), 0};
    t.space_before = tokens_.empty() || tokens_.back().kind == TokenKind::Newline || tokens_.back().span.end != begin + base_;
    tokens_.push_back(t);
    return tokens_.back();
  }
  Span span(std::size_t b, std::size_t e) const {
    return {static_cast<std::uint32_t>(b + base_), static_cast<std::uint32_t>(e + base_)};
  }

  std::string_view src_;
  std::uint32_t base_;  // spans are offsets in the whole compilation (diag/source.h's SourceSet)
  Diagnostics& diags_;
  std::size_t pos_ = 0;
  std::vector<Token> tokens_;
};

}  // namespace

std::vector<Token> lex(const SourceFile& file, Diagnostics& diagnostics, std::uint32_t base) {
  return Lexer(file, base, diagnostics).run();
}

}  // namespace sdfc
