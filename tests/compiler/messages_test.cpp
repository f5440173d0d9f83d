// Messages for input that is not what it looks like: a character outside
// the language named by its code point, a byte-order mark accepted, old Mac
// line endings read as lines, "1.2.3" refused, a second render or camera
// block refused, a directory named as a directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "driver/compile.h"
#include "scene_helpers.h"

namespace sdfc {
namespace {

using test::errors_of;

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

TEST(Messages, NonAsciiCharactersAreNamedWithTheirCodePoint) {
  EXPECT_TRUE(has(errors_of("sphere { radius 1\xE2\x80\xA6 }"), "test.sdf:1:18: error: unexpected character '\xE2\x80\xA6' (U+2026)"));
  EXPECT_TRUE(has(errors_of("sphere { radius 1 }\x07"), "test.sdf:1:20: error: unexpected control character U+0007"));
  EXPECT_TRUE(has(errors_of("sphere { \xFF }"), "test.sdf:1:10: error: unexpected byte 0xFF (not UTF-8 text)"));
}

TEST(Messages, AByteOrderMarkIsAccepted) {
  EXPECT_EQ(errors_of("\xEF\xBB\xBFsphere { radius 1 }\n"), "");
  // Columns count bytes, as everywhere: the mark's three included on line 1.
  EXPECT_TRUE(has(errors_of("\xEF\xBB\xBFsphere { radius -1 }\n"), "test.sdf:1:20: error: 'radius' must be greater than 0"));
}

TEST(Messages, CarriageReturnOnlyLinesAreLines) {
  // Read as one comment line, the scene would have no objects.
  EXPECT_EQ(errors_of("# a comment\rsphere { radius 1 }\r"), "");
  std::string errors = errors_of("# a comment\rsphere { radius -1 }\r");
  EXPECT_TRUE(has(errors, "test.sdf:2:17: error: 'radius' must be greater than 0 (got -1)\nsphere { radius -1 }\n")) << errors;
  EXPECT_EQ(errors_of("sphere { radius 1 }\r\nbox { }\r\n"), "");  // CRLF as before
}

TEST(Messages, ANumberWithTwoPointsIsOneInvalidNumber) {
  std::string errors = errors_of("sphere { radius 1.2.3 }");
  EXPECT_TRUE(has(errors, "test.sdf:1:17: error: invalid number '1.2.3'")) << errors;
  EXPECT_TRUE(has(errors, "1 error generated."));
}

TEST(Messages, ASecondRenderOrCameraBlockIsAnError) {
  std::string errors = errors_of("render { max_steps 10 }\nsphere { }\nrender { max_steps 20 }\n");
  EXPECT_TRUE(has(errors, "test.sdf:3:1: error: a second 'render' block; a scene has at most one")) << errors;
  EXPECT_TRUE(has(errors, "test.sdf:1:1: note: the first 'render' block is here")) << errors;
  EXPECT_TRUE(has(errors_of("camera { }\ncamera { }\nsphere { }"), "test.sdf:2:1: error: a second 'camera' block"));
}

TEST(Messages, ADirectoryIsNamedAsOne) {
  std::string dir = std::filesystem::temp_directory_path().string();
  CompileOutput out = compile_file(dir, {});
  EXPECT_FALSE(out.ok);
  EXPECT_EQ(out.diagnostics, "sdfc: error: '" + dir + "' is a directory, not a scene file\n");
}

}  // namespace
}  // namespace sdfc
