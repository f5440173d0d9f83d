#include <gtest/gtest.h>

#include "syntax/parser.h"

namespace sdfc {
namespace {

ast::File parse_ok(const std::string& text) {
  SourceFile f("t.sdf", text);
  Diagnostics d;
  ast::File file = parse(f, d);
  EXPECT_FALSE(d.has_errors()) << render_all(d, f);
  return file;
}

TEST(Parser, BlocksPropertiesAndNesting) {
  ast::File f = parse_ok(
      "ambient 0.1 0.2 0.3\n"
      "material red { diffuse 1 0 0 }\n"
      "box {\n  size 2\n  subtract sphere { radius 1.2 }\n  intersect torus toroid { tube 0.1 }\n}\n");
  ASSERT_EQ(f.properties.size(), 1u);
  EXPECT_EQ(f.properties[0].name, "ambient");
  EXPECT_EQ(f.properties[0].values.size(), 3u);
  ASSERT_EQ(f.blocks.size(), 2u);
  EXPECT_EQ(f.blocks[0].keyword, "material");
  EXPECT_EQ(f.blocks[0].label, "red");
  const ast::Block& box = f.blocks[1];
  EXPECT_FALSE(box.combine.has_value());
  ASSERT_EQ(box.blocks.size(), 2u);
  EXPECT_EQ(box.blocks[0].combine, ast::Combine::Subtract);
  EXPECT_EQ(box.blocks[0].keyword, "sphere");
  EXPECT_EQ(box.blocks[1].combine, ast::Combine::Intersect);
  EXPECT_EQ(box.blocks[1].label, "toroid");
}

TEST(Parser, SemicolonsSeparatePropertiesOnOneLine) {
  ast::File f = parse_ok("camera { position 0 1 -5; target 0 0 0; fov 40 }");
  ASSERT_EQ(f.blocks.size(), 1u);
  ASSERT_EQ(f.blocks[0].properties.size(), 3u);
  EXPECT_EQ(f.blocks[0].properties[1].name, "target");
}

TEST(Parser, NameValuesAndBlockSpans) {
  std::string text = "sphere { material red; radius 2 }";
  ast::File f = parse_ok(text);
  const ast::Property& p = f.blocks[0].properties[0];
  ASSERT_EQ(p.values.size(), 1u);
  EXPECT_EQ(p.values[0].kind, ast::Value::Kind::Name);
  EXPECT_EQ(p.values[0].name, "red");
  EXPECT_EQ(f.blocks[0].span.begin, 0u);
  EXPECT_EQ(f.blocks[0].span.end, text.size());
}

TEST(Parser, RecoversAndReportsSeveralErrors) {
  SourceFile f("t.sdf", "sphere { radius 1 {\n}\n} }\nsubtract\nbox { size 1 }\ntorus {\n");
  Diagnostics d;
  ast::File file = parse(f, d);
  EXPECT_GE(d.error_count(), 3u);
  // The well-formed box after the errors is still parsed.
  bool found_box = false;
  for (const ast::Block& b : file.blocks) found_box |= b.keyword == "box";
  EXPECT_TRUE(found_box);
}

}  // namespace
}  // namespace sdfc
