#include "syntax/parser.h"

#include <fmt/format.h>

#include "syntax/lexer.h"

namespace sdfc {

const char* ast::combine_keyword(ast::Combine c) {
  switch (c) {
    case ast::Combine::Union: return "union";
    case ast::Combine::Intersect: return "intersect";
    case ast::Combine::Subtract: return "subtract";
  }
  return "union";
}

namespace {

std::optional<ast::Combine> combine_from(std::string_view word) {
  if (word == "union") return ast::Combine::Union;
  if (word == "intersect") return ast::Combine::Intersect;
  if (word == "subtract") return ast::Combine::Subtract;
  return std::nullopt;
}

class Parser {
 public:
  Parser(std::vector<Token> tokens, Diagnostics& diags) : tokens_(std::move(tokens)), diags_(diags) {}

  ast::File file() {
    ast::File out;
    for (;;) {
      skip_separators();
      if (at(TokenKind::EndOfFile)) break;
      if (at(TokenKind::RBrace)) {
        diags_.error(peek().span, "unmatched '}'");
        ++pos_;
        continue;
      }
      item(out.properties, out.blocks);
    }
    return out;
  }

 private:
  // item = block | property
  void item(std::vector<ast::Property>& properties, std::vector<ast::Block>& blocks) {
    if (!at(TokenKind::Identifier)) {
      diags_.error(peek().span, fmt::format("expected a name, found {}", describe(peek())));
      recover_line();
      return;
    }
    const Token& word = peek();
    std::optional<ast::Combine> combine = combine_from(word.text);
    bool is_block = combine || next_is(1, TokenKind::LBrace) ||
                    (next_is(1, TokenKind::Identifier) && next_is(2, TokenKind::LBrace));
    if (is_block) {
      if (auto b = block()) blocks.push_back(std::move(*b));
    } else {
      properties.push_back(property());
    }
  }

  // block = [combine] name [name] "{" { item } "}"
  std::optional<ast::Block> block() {
    ast::Block b;
    Span start = peek().span;
    if (auto c = combine_from(peek().text)) {
      b.combine = c;
      b.combine_span = peek().span;
      ++pos_;
      if (!at(TokenKind::Identifier)) {
        diags_.error(peek().span, fmt::format("expected an object after '{}', found {}", ast::combine_keyword(*c), describe(peek())));
        recover_line();
        return std::nullopt;
      }
    }
    b.keyword = std::string(peek().text);
    b.keyword_span = peek().span;
    ++pos_;
    if (at(TokenKind::Identifier)) {
      b.label = std::string(peek().text);
      b.label_span = peek().span;
      ++pos_;
    }
    if (!at(TokenKind::LBrace)) {
      diags_.error(peek().span, fmt::format("expected '{{' after '{}', found {}", b.keyword, describe(peek())));
      recover_line();
      return std::nullopt;
    }
    Span open = peek().span;
    ++pos_;
    // Deeper nesting is refused here, so no later stage (each recursive over
    // the tree) can run out of stack; the rest of the block is skipped.
    if (depth_ == kMaxNesting) {
      diags_.error(b.keyword_span, fmt::format("blocks nest more than {} deep", kMaxNesting));
      skip_to_closing_brace();
      b.refused = true;
      return b;
    }
    ++depth_;
    struct Leave {
      int& depth;
      ~Leave() { --depth; }
    } leave{depth_};
    for (;;) {
      skip_separators();
      if (at(TokenKind::RBrace)) {
        b.span = Span::cover(start, peek().span);
        ++pos_;
        return b;
      }
      if (at(TokenKind::EndOfFile)) {
        diags_.error(open, fmt::format("'{{' of '{}' is never closed", b.keyword));
        b.span = Span::cover(start, open);
        return b;
      }
      item(b.properties, b.blocks);
    }
  }

  // property = name { value } (newline | ";" | before "}")
  ast::Property property() {
    ast::Property p;
    p.name = std::string(peek().text);
    p.name_span = p.span = peek().span;
    ++pos_;
    while (at(TokenKind::Number) || at(TokenKind::Identifier)) {
      const Token& t = peek();
      ast::Value v;
      v.span = t.span;
      if (t.kind == TokenKind::Number) {
        v.kind = t.invalid ? ast::Value::Kind::Invalid : ast::Value::Kind::Number;
        v.number = t.number;
      } else {
        v.kind = ast::Value::Kind::Name;
        v.name = std::string(t.text);
      }
      p.values.push_back(std::move(v));
      p.span = Span::cover(p.span, t.span);
      ++pos_;
    }
    if (at(TokenKind::LBrace)) {
      diags_.error(peek().span, fmt::format("unexpected '{{' after the values of '{}'", p.name));
      recover_line();
    } else if (!at(TokenKind::Newline) && !at(TokenKind::Semicolon) && !at(TokenKind::RBrace) && !at(TokenKind::EndOfFile)) {
      diags_.error(peek().span, fmt::format("expected end of line after '{}', found {}", p.name, describe(peek())));
      recover_line();
    }
    return p;
  }

  void skip_separators() {
    while (at(TokenKind::Newline) || at(TokenKind::Semicolon)) ++pos_;
  }
  // Skips to the end of the line, stepping over a whole nested block if one starts.
  void recover_line() {
    int depth = 0;
    while (!at(TokenKind::EndOfFile)) {
      if (at(TokenKind::LBrace)) ++depth;
      if (at(TokenKind::RBrace)) {
        if (depth == 0) return;  // the caller's block closes here
        --depth;
      }
      if (depth == 0 && (at(TokenKind::Newline) || at(TokenKind::Semicolon))) return;
      ++pos_;
    }
  }

  std::string describe(const Token& t) const {
    if (t.kind == TokenKind::Identifier || t.kind == TokenKind::Number) return fmt::format("'{}'", t.text);
    return token_kind_name(t.kind);
  }
  const Token& peek() const { return tokens_[pos_]; }
  bool at(TokenKind k) const { return tokens_[pos_].kind == k; }
  bool next_is(std::size_t ahead, TokenKind k) const {
    return pos_ + ahead < tokens_.size() && tokens_[pos_ + ahead].kind == k;
  }

  std::vector<Token> tokens_;
  // After a block's '{': past its matching '}' (or to the end), without recursion.
  void skip_to_closing_brace() {
    for (std::size_t open = 1; !at(TokenKind::EndOfFile); ++pos_) {
      if (at(TokenKind::LBrace)) ++open;
      if (at(TokenKind::RBrace) && --open == 0) {
        ++pos_;
        return;
      }
    }
  }

  Diagnostics& diags_;
  std::size_t pos_ = 0;
  int depth_ = 0;  // blocks open around the current token
};

}  // namespace

ast::File parse(const SourceFile& file, Diagnostics& diagnostics) {
  return Parser(lex(file, diagnostics), diagnostics).file();
}

}  // namespace sdfc
