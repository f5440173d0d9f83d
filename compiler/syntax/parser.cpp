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
  Parser(std::vector<Token> tokens, Diagnostics& diags, SourceSet& sources, Includes* includes, std::size_t file)
      : tokens_(std::move(tokens)), diags_(diags), sources_(sources), includes_(includes), file_(file) {}

  // scene = { item }, with the top level's own items: let, shape, include.
  void items_into(ast::File& out) {
    for (;;) {
      skip_separators();
      if (at(TokenKind::EndOfFile)) break;
      if (at(TokenKind::RBrace)) {
        diags_.error(DiagnosticCode::UnmatchedCloseBrace, peek().span, "unmatched '}'");
        ++pos_;
        continue;
      }
      if (at_include()) include(out);
      else if (at_let()) out.lets.push_back(let());
      else if (at_shape()) shape(out);
      else item(out.properties, out.blocks);
    }
  }

 private:
  bool at_word(std::string_view w) const { return at(TokenKind::Identifier) && peek().text == w; }
  bool at_include() const { return at_word("include") && next_is(1, TokenKind::String); }
  bool at_let() const { return at_word("let") && next_is(1, TokenKind::Identifier) && next_is(2, TokenKind::Equals); }
  bool at_shape() const {
    return at_word("shape") && next_is(1, TokenKind::Identifier) && (next_is(2, TokenKind::LParen) || next_is(2, TokenKind::LBrace));
  }

  // item = block | property
  void item(std::vector<ast::Property>& properties, std::vector<ast::Block>& blocks) {
    if (at_include() || at_let() || at_shape()) {
      diags_.error(DiagnosticCode::NotAtTopLevel, peek().span, fmt::format("'{}' is allowed only at the top level of a file, outside every block", peek().text));
      if (at_shape()) {
        while (!at(TokenKind::LBrace) && !at(TokenKind::EndOfFile)) ++pos_;
        if (at(TokenKind::LBrace)) ++pos_, skip_to_closing_brace();
      } else {
        recover_line();
      }
      return;
    }
    if (!at(TokenKind::Identifier)) {
      diags_.error(DiagnosticCode::UnexpectedToken, peek().span, fmt::format("expected a name, found {}", describe(peek())));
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
        diags_.error(DiagnosticCode::UnexpectedToken, peek().span, fmt::format("expected an object after '{}', found {}", ast::combine_keyword(*c), describe(peek())));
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
      diags_.error(DiagnosticCode::UnexpectedToken, peek().span, fmt::format("expected '{{' after '{}', found {}", b.keyword, describe(peek())));
      recover_line();
      return std::nullopt;
    }
    block_body(b, start);
    return b;
  }

  // At the block's "{": its items and the closing "}".
  void block_body(ast::Block& b, Span start) {
    Span open = peek().span;
    ++pos_;
    // Deeper nesting is refused here, so no later stage (each recursive over
    // the tree) can run out of stack; the rest of the block is skipped.
    if (depth_ == kMaxNesting) {
      diags_.error(DiagnosticCode::NestingTooDeep, b.keyword_span, fmt::format("blocks nest more than {} deep", kMaxNesting));
      skip_to_closing_brace();
      b.refused = true;
      return;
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
        return;
      }
      if (at(TokenKind::EndOfFile)) {
        diags_.error(DiagnosticCode::UnclosedBlock, open, fmt::format("'{{' of '{}' is never closed", b.keyword));
        b.span = Span::cover(start, open);
        return;
      }
      item(b.properties, b.blocks);
    }
  }

  // include = "include" string
  void include(ast::File& out) {
    Span at_span = Span::cover(peek().span, tokens_[pos_ + 1].span);
    const Token& path = tokens_[pos_ + 1];
    pos_ += 2;
    expect_line_end("the include");
    if (path.invalid) return;
    if (!includes_) {
      diags_.error(DiagnosticCode::IncludeUnavailable, at_span, "'include' is not available here (the scene was compiled as a single file)");
      return;
    }
    std::string_view name = path.text.substr(1, path.text.size() - 2);
    std::optional<std::size_t> index = includes_->open(name, at_span, file_, diags_);
    if (!index) return;
    Parser inner(lex(sources_.file(*index), diags_, sources_.base(*index)), diags_, sources_, includes_, *index);
    inner.items_into(out);
    includes_->close();
  }

  // let = "let" name "=" value { value }
  ast::Let let() {
    ast::Let l;
    Span start = peek().span;
    l.name = std::string(tokens_[pos_ + 1].text);
    l.name_span = tokens_[pos_ + 1].span;
    pos_ += 3;
    l.values = values();
    l.span = l.values.empty() ? Span::cover(start, l.name_span) : Span::cover(start, l.values.back().span);
    if (l.values.empty() && at_value_end())
      diags_.error(DiagnosticCode::MissingValue, l.name_span, fmt::format("'let {} =' needs a value, e.g. 'let {} = 2'", l.name, l.name));
    expect_line_end(fmt::format("'let {}'", l.name));
    return l;
  }

  // shape = "shape" name [ "(" argument { "," argument } ")" ] "{" { item } "}"
  void shape(ast::File& out) {
    ast::Shape sh;
    Span start = peek().span;
    sh.name = std::string(tokens_[pos_ + 1].text);
    sh.name_span = tokens_[pos_ + 1].span;
    pos_ += 2;
    if (at(TokenKind::LParen)) {
      ++pos_;
      while (!at(TokenKind::RParen)) {
        if (!at(TokenKind::Identifier)) {
          diags_.error(DiagnosticCode::UnexpectedToken, peek().span, fmt::format("expected an argument name in shape '{}', found {}", sh.name, describe(peek())));
          break;
        }
        ast::ShapeArgument a;
        a.name = std::string(peek().text);
        a.name_span = peek().span;
        ++pos_;
        if (at(TokenKind::Equals)) {
          ++pos_;
          a.default_values = values();
          if (a.default_values.empty())
            diags_.error(DiagnosticCode::UnexpectedToken, peek().span, fmt::format("expected a default value for '{}', found {}", a.name, describe(peek())));
        }
        sh.arguments.push_back(std::move(a));
        if (at(TokenKind::Comma)) ++pos_;
        else if (!at(TokenKind::RParen)) {
          diags_.error(DiagnosticCode::UnexpectedToken, peek().span, fmt::format("expected ',' or ')' in the arguments of shape '{}', found {}", sh.name, describe(peek())));
          break;
        }
      }
      while (!at(TokenKind::RParen) && !at(TokenKind::LBrace) && !at(TokenKind::EndOfFile)) ++pos_;
      if (at(TokenKind::RParen)) ++pos_;
    }
    if (!at(TokenKind::LBrace)) {
      diags_.error(DiagnosticCode::UnexpectedToken, peek().span, fmt::format("expected '{{' after shape '{}', found {}", sh.name, describe(peek())));
      recover_line();
      return;
    }
    sh.body.keyword = "shape";
    sh.body.keyword_span = start;
    sh.body.label = sh.name;
    sh.body.label_span = sh.name_span;
    block_body(sh.body, start);
    out.shapes.push_back(std::move(sh));
  }

  // property = name { value } (newline | ";" | before "}")
  ast::Property property() {
    ast::Property p;
    p.name = std::string(peek().text);
    p.name_span = p.span = peek().span;
    ++pos_;
    p.values = values();
    if (!p.values.empty()) p.span = Span::cover(p.span, p.values.back().span);
    expect_line_end(fmt::format("'{}'", p.name));
    return p;
  }

  bool at_value_end() const {
    return at(TokenKind::Newline) || at(TokenKind::Semicolon) || at(TokenKind::RBrace) || at(TokenKind::EndOfFile);
  }
  void expect_line_end(const std::string& what) {
    if (at(TokenKind::LBrace)) {
      diags_.error(DiagnosticCode::ExpectedLineEnd, peek().span, fmt::format("unexpected '{{' after the values of {}", what));
      recover_line();
    } else if (!at_value_end()) {
      diags_.error(DiagnosticCode::ExpectedLineEnd, peek().span, fmt::format("expected end of line after {}, found {}", what, describe(peek())));
      recover_line();
    }
  }

  // ---- Values: expressions, separated by whitespace.
  bool at_value_start() const {
    return at(TokenKind::Number) || at(TokenKind::Identifier) || at(TokenKind::LParen) || at(TokenKind::Minus) ||
           at(TokenKind::Plus);
  }
  // A sign with space before and none after starts the next value (`0 -a 0`).
  bool at_prefix_sign() const {
    return (at(TokenKind::Minus) || at(TokenKind::Plus)) && peek().space_before && !tokens_[pos_ + 1].space_before;
  }

  std::vector<ast::Value> values() {
    std::vector<ast::Value> out;
    while (at_value_start()) {
      std::optional<ast::Value> v = value();
      if (!v) break;  // reported; the caller's line end check recovers
      out.push_back(std::move(*v));
    }
    return out;
  }

  std::optional<ast::Value> value() {
    invalid_ = false;
    operators_ = 0;
    std::optional<ast::Expr> e = sum(/*in_list=*/true, 0);
    if (!e) {
      recover_line();
      return std::nullopt;
    }
    ast::Value v;
    v.span = e->span;
    if (invalid_) v.kind = ast::Value::Kind::Invalid;
    else if (e->kind == ast::Expr::Kind::Number) v.number = e->number;
    else if (e->kind == ast::Expr::Kind::Name) v.kind = ast::Value::Kind::Name, v.name = e->name;
    else v.kind = ast::Value::Kind::Expression, v.expr = std::make_shared<const ast::Expr>(std::move(*e));
    return v;
  }

  bool one_more_operator() {
    if (++operators_ <= kMaxExpressionOperators) return true;
    diags_.error(DiagnosticCode::TooManyOperators, peek().span, fmt::format("an expression has more than {} operators", kMaxExpressionOperators));
    return false;
  }

  static ast::Expr binary(char op, ast::Expr a, ast::Expr b) {
    ast::Expr e;
    e.kind = ast::Expr::Kind::Binary;
    e.op = op;
    e.span = Span::cover(a.span, b.span);
    e.args.push_back(std::move(a));
    e.args.push_back(std::move(b));
    return e;
  }

  // sum = product { ("+" | "-") product }
  std::optional<ast::Expr> sum(bool in_list, int depth) {
    std::optional<ast::Expr> left = product(in_list, depth);
    while (left && (at(TokenKind::Plus) || at(TokenKind::Minus)) && !(in_list && at_prefix_sign())) {
      char op = at(TokenKind::Plus) ? '+' : '-';
      if (!one_more_operator()) return std::nullopt;
      ++pos_;
      std::optional<ast::Expr> right = product(in_list, depth);
      if (!right) return std::nullopt;
      left = binary(op, std::move(*left), std::move(*right));
    }
    return left;
  }

  // product = unary { ("*" | "/") unary }
  std::optional<ast::Expr> product(bool in_list, int depth) {
    std::optional<ast::Expr> left = unary(in_list, depth);
    while (left && (at(TokenKind::Star) || at(TokenKind::Slash))) {
      char op = at(TokenKind::Star) ? '*' : '/';
      if (!one_more_operator()) return std::nullopt;
      ++pos_;
      std::optional<ast::Expr> right = unary(in_list, depth);
      if (!right) return std::nullopt;
      left = binary(op, std::move(*left), std::move(*right));
    }
    return left;
  }

  // unary = ("-" | "+") unary | primary
  std::optional<ast::Expr> unary(bool in_list, int depth) {
    if (!deep_enough(depth)) return std::nullopt;
    if (at(TokenKind::Minus) || at(TokenKind::Plus)) {
      bool negate = at(TokenKind::Minus);
      Span sign = peek().span;
      ++pos_;
      std::optional<ast::Expr> operand = unary(in_list, depth + 1);
      if (!operand) return std::nullopt;
      if (!negate) {
        operand->span = Span::cover(sign, operand->span);
        return operand;
      }
      ast::Expr e;
      e.kind = ast::Expr::Kind::Negate;
      e.span = Span::cover(sign, operand->span);
      e.args.push_back(std::move(*operand));
      return e;
    }
    return primary(depth);
  }

  bool deep_enough(int depth) {
    if (depth < kMaxExpressionDepth) return true;
    diags_.error(DiagnosticCode::NestingTooDeep, peek().span, fmt::format("an expression nests more than {} deep", kMaxExpressionDepth));
    return false;
  }

  // primary = number | name | name "(" [ sum { "," sum } ] ")" | "(" sum ")" | "(" sum sum sum ")"
  std::optional<ast::Expr> primary(int depth) {
    ast::Expr e;
    e.span = peek().span;
    if (at(TokenKind::Number)) {
      invalid_ |= peek().invalid;
      e.number = peek().number;
      ++pos_;
      return e;
    }
    if (at(TokenKind::Identifier)) {
      e.name = std::string(peek().text);
      e.name_span = e.span;
      ++pos_;
      if (!at(TokenKind::LParen) || peek().space_before) {
        e.kind = ast::Expr::Kind::Name;
        return e;
      }
      e.kind = ast::Expr::Kind::Call;
      ++pos_;
      while (!at(TokenKind::RParen)) {
        if (!deep_enough(depth + 1)) return std::nullopt;
        std::optional<ast::Expr> arg = sum(/*in_list=*/false, depth + 1);
        if (!arg) return std::nullopt;
        e.args.push_back(std::move(*arg));
        if (at(TokenKind::Comma)) {
          ++pos_;
        } else if (!at(TokenKind::RParen)) {
          diags_.error(DiagnosticCode::UnexpectedToken, peek().span, fmt::format("expected ',' or ')' in the call of '{}', found {}", e.name, describe(peek())));
          return std::nullopt;
        }
      }
      e.span = Span::cover(e.span, peek().span);
      ++pos_;
      return e;
    }
    if (at(TokenKind::LParen)) {
      Span open = peek().span;
      ++pos_;
      std::vector<ast::Expr> items;
      while (!at(TokenKind::RParen)) {
        if (!at_value_start()) {
          diags_.error(DiagnosticCode::UnexpectedToken, peek().span, fmt::format("expected a value or ')', found {}", describe(peek())));
          diags_.note(open, "to match this '('");
          return std::nullopt;
        }
        if (!deep_enough(depth + 1)) return std::nullopt;
        std::optional<ast::Expr> item = sum(/*in_list=*/true, depth + 1);
        if (!item) return std::nullopt;
        items.push_back(std::move(*item));
      }
      Span whole = Span::cover(open, peek().span);
      ++pos_;
      if (items.size() == 1) {
        items[0].span = whole;
        return std::move(items[0]);
      }
      if (items.size() != 3) {
        diags_.error(DiagnosticCode::WrongValueCount, whole, fmt::format("parentheses hold one value or a vector of three (x y z), not {}", items.size()));
        return std::nullopt;
      }
      e.kind = ast::Expr::Kind::Vector;
      e.span = whole;
      e.args = std::move(items);
      return e;
    }
    diags_.error(DiagnosticCode::UnexpectedToken, peek().span, fmt::format("expected a value, found {}", describe(peek())));
    return std::nullopt;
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
    if (t.kind == TokenKind::Identifier || t.kind == TokenKind::Number || t.kind == TokenKind::String) return fmt::format("'{}'", t.text);
    return token_kind_name(t.kind);
  }
  const Token& peek() const { return tokens_[pos_]; }
  bool at(TokenKind k) const { return tokens_[pos_].kind == k; }
  bool next_is(std::size_t ahead, TokenKind k) const {
    return pos_ + ahead < tokens_.size() && tokens_[pos_ + ahead].kind == k;
  }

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

  std::vector<Token> tokens_;
  Diagnostics& diags_;
  SourceSet& sources_;
  Includes* includes_;
  std::size_t file_;  // this parser's file in sources_
  std::size_t pos_ = 0;
  int depth_ = 0;         // blocks open around the current token
  bool invalid_ = false;  // the value being parsed holds a malformed number
  int operators_ = 0;     // binary operators in the value being parsed
};

}  // namespace

ast::File parse(SourceSet& sources, Diagnostics& diagnostics, Includes* includes) {
  ast::File out;
  Parser(lex(sources.file(0), diagnostics), diagnostics, sources, includes, 0).items_into(out);
  return out;
}

ast::File parse(const SourceFile& file, Diagnostics& diagnostics) {
  SourceSet single(SourceFile(file.path(), std::string(file.text())));
  ast::File out;
  // Tokens view the copy's text, but the tree owns its strings: it outlives the copy.
  Parser(lex(single.file(0), diagnostics), diagnostics, single, nullptr, 0).items_into(out);
  return out;
}

}  // namespace sdfc
