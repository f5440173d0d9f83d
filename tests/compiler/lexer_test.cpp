#include <memory>

#include <gtest/gtest.h>

#include "syntax/lexer.h"

namespace sdfc {
namespace {

// Tokens view their SourceFile's text: keep every file alive for the test run.
std::vector<Token> lex_ok(const std::string& text) {
  static std::vector<std::unique_ptr<SourceFile>> files;
  files.push_back(std::make_unique<SourceFile>("t.sdf", text));
  const SourceFile& f = *files.back();
  Diagnostics d;
  auto tokens = lex(f, d);
  EXPECT_FALSE(d.has_errors());
  return tokens;
}

TEST(Lexer, TokenKindsAndNewlines) {
  auto t = lex_ok("sphere {\n  radius 1.5 # comment\n}\n");
  std::vector<TokenKind> kinds;
  for (const Token& tok : t) kinds.push_back(tok.kind);
  std::vector<TokenKind> want = {TokenKind::Identifier, TokenKind::LBrace,  TokenKind::Newline, TokenKind::Identifier,
                                 TokenKind::Number,     TokenKind::Newline, TokenKind::RBrace,  TokenKind::Newline,
                                 TokenKind::EndOfFile};
  EXPECT_EQ(kinds, want);
  EXPECT_EQ(t[3].text, "radius");
  EXPECT_DOUBLE_EQ(t[4].number, 1.5);
}

TEST(Lexer, NumberForms) {
  auto t = lex_ok("-1 +2 .5 -.25 3. 1e3 2.5E-2");
  ASSERT_EQ(t.size(), 8u);
  EXPECT_DOUBLE_EQ(t[0].number, -1);
  EXPECT_DOUBLE_EQ(t[1].number, 2);
  EXPECT_DOUBLE_EQ(t[2].number, 0.5);
  EXPECT_DOUBLE_EQ(t[3].number, -0.25);
  EXPECT_DOUBLE_EQ(t[4].number, 3);
  EXPECT_DOUBLE_EQ(t[5].number, 1000);
  EXPECT_DOUBLE_EQ(t[6].number, 0.025);
  // "7e" is the number 7 glued to a name: reported, not silently split.
  SourceFile f("t.sdf", "7e");
  Diagnostics d;
  lex(f, d);
  EXPECT_TRUE(d.has_errors());
}

TEST(Lexer, SpansPointIntoTheSource) {
  auto t = lex_ok("box  { size 2 }");
  EXPECT_EQ(t[0].span.begin, 0u);
  EXPECT_EQ(t[0].span.end, 3u);
  EXPECT_EQ(t[1].span.begin, 5u);
  EXPECT_EQ(t[3].text, "2");
  EXPECT_EQ(t[3].span.begin, 12u);
}

TEST(Lexer, BadInputIsReportedAndSkipped) {
  SourceFile f("t.sdf", "sphere @ { radius 1e999 } 1.5x");
  Diagnostics d;
  auto t = lex(f, d);
  ASSERT_EQ(d.error_count(), 3u);
  EXPECT_EQ(d.all()[0].message, "unexpected character '@'");
  EXPECT_EQ(d.all()[1].message, "number '1e999' is out of range");
  EXPECT_EQ(d.all()[2].message, "invalid number '1.5x'");
  EXPECT_EQ(t.back().kind, TokenKind::EndOfFile);
}

TEST(Lexer, TinyNumbersUnderflowToZeroWithoutError) {
  auto t = lex_ok("1e-400");
  EXPECT_EQ(t[0].number, 0.0);
}

TEST(Lexer, NonAsciiCharacterIsOneError) {
  SourceFile f("t.sdf", "sphere { radius 1 } \xc3\xa9");
  Diagnostics d;
  lex(f, d);
  ASSERT_EQ(d.error_count(), 1u);
  EXPECT_EQ(d.all()[0].span.end - d.all()[0].span.begin, 2u);
}

}  // namespace
}  // namespace sdfc
