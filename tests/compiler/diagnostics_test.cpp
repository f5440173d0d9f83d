// The exact text users see for bad input; more cases live as golden files in
// tests/compiler/diagnostics/ (see golden_test.cpp).
#include <gtest/gtest.h>

#include "scene_helpers.h"

namespace sdfc {
namespace {

using test::errors_of;

TEST(Diagnostics, ClangStyleWithSourceLineAndCaret) {
  EXPECT_EQ(errors_of("sphere {\n  radius -2\n}\n"),
            "test.sdf:2:10: error: 'radius' must be greater than 0 (got -2)\n"
            "  radius -2\n"
            "         ^~\n"
            "1 error generated.\n");
}

TEST(Diagnostics, UnknownNamesSuggestTheClosestOne) {
  EXPECT_EQ(errors_of("sphere { radus 1 }"),
            "test.sdf:1:10: error: unknown property 'radus' in 'sphere'; did you mean 'radius'?\n"
            "sphere { radus 1 }\n"
            "         ^~~~~\n"
            "1 error generated.\n");
  EXPECT_EQ(errors_of("spher { }"),
            "test.sdf:1:1: error: unknown block 'spher'; did you mean 'sphere'?\n"
            "spher { }\n"
            "^~~~~\n"
            "1 error generated.\n");
}

TEST(Diagnostics, SeveralErrorsInSourceOrderInOneRun) {
  std::string text = errors_of("box { size 0 1 1 }\nsphere { radius 1 material nope }\ntorus { tube abc }\n");
  auto first = text.find("test.sdf:1:");
  auto second = text.find("test.sdf:2:");
  auto third = text.find("test.sdf:3:");
  ASSERT_NE(first, std::string::npos) << text;
  ASSERT_NE(second, std::string::npos) << text;
  ASSERT_NE(third, std::string::npos) << text;
  EXPECT_LT(first, second);
  EXPECT_LT(second, third);
  EXPECT_NE(text.find("3 errors generated."), std::string::npos) << text;
}

TEST(Diagnostics, NotesFollowTheirError) {
  EXPECT_EQ(errors_of("sphere {\n radius 1\n radius 2\n}"),
            "test.sdf:3:2: error: 'radius' is set more than once in 'sphere'\n"
            " radius 2\n"
            " ^~~~~~\n"
            "test.sdf:2:2: note: first set here\n"
            " radius 1\n"
            " ^~~~~~\n"
            "1 error generated.\n");
}

TEST(Diagnostics, WarningsAloneDoNotFail) {
  test::Lowered l = test::lower_text("material red { }\nsphere { }");
  EXPECT_TRUE(l.module.has_value());
  EXPECT_EQ(l.diagnostics,
            "test.sdf:1:10: warning: material 'red' is never used\n"
            "material red { }\n"
            "         ^~~\n");
}

// Each value within its own limit, their product beyond what the shader can shade with.
TEST(Diagnostics, LightRadianceThatOverflowsIsAnError) {
  EXPECT_EQ(errors_of("directional_light { color 1e30 1 1; intensity 1e30 }\nsphere { }\n"),
            "test.sdf:1:37: error: the light's color times its intensity is 1e+60, beyond what the GPU's 32-bit floats can "
            "shade with (keep it <= 1e+18)\n"
            "directional_light { color 1e30 1 1; intensity 1e30 }\n"
            "                                    ^~~~~~~~~~~~~~\n"
            "1 error generated.\n");
}

TEST(Diagnostics, InvalidValuesAreCompileErrors) {
  struct Case { const char* source; const char* message; };
  const Case cases[] = {
      {"sphere { radius 0 }", "'radius' must be greater than 0 (got 0)"},
      {"box { size 1 -1 1 }", "'size' must be greater than 0 (got -1)"},
      {"sphere { scale 0 }", "'scale' must be greater than 0 (got 0)"},
      {"torus { radius 1e31 }", "'radius' value 1e+31 is too large"},
      {"sphere { radius 1e-35 }", "'radius' is too small"},
      {"plane { normal 0 0 0 }", "'normal' must not be the zero vector"},
      {"sphere { radius 1e999 }", "number '1e999' is out of range"},
      {"sphere { radius inf }", "'radius' expects a number, found the unknown name 'inf'"},
      {"camera { fov 180 }\nsphere { }", "'fov' must be in (0, 180)"},
      {"camera { position 0 0 0; target 0 0 0 }\nsphere { }", "camera 'position' and 'target' are the same point"},
      {"camera { up 0 1 0; position 0 5 0; target 0 0 0 }\nsphere { }", "camera 'up' is parallel to the view direction"},
      {"render { max_steps 10.5 }\nsphere { }", "'max_steps' must be a whole number from 1 to 10000"},
      {"render { epsilon 2; max_distance 1 }\nsphere { }", "'epsilon' must be smaller than 'max_distance'"},
      {"directional_light { shadows maybe }\nsphere { }", "'shadows' expects 'on' or 'off'"},
      {"subtract sphere { }", "'subtract' has nothing before it in the scene to act on"},
      {"group { }", "a group needs at least one object inside it"},
      {"camera { }", "the scene has no objects"},
      {"sphere { camera { } }", "'camera' cannot appear inside an object"},
      {"material { }\nsphere { }", "a material needs a name"},
      {"material a { }\nmaterial a { }\nsphere { material a }", "material 'a' is defined more than once"},
      {"union camera { }\nsphere { }", "'union' applies to objects, not to 'camera'"},
      {"sphere { position 1 2 }", "'position' takes three numbers (x y z), but 2 values were given"},
      {"sphere radius { }", "'sphere' takes no name; its properties go inside the braces"},
      {"group g { sphere { } }", "'group' takes no name"},
      {"shape pillar { box { } }\npillar p { }", "'pillar' takes no name"},
  };
  for (const Case& c : cases) {
    std::string text = errors_of(c.source);
    EXPECT_NE(text.find(c.message), std::string::npos) << "source: " << c.source << "\ngot:\n" << text;
    EXPECT_NE(text.find(" error"), std::string::npos) << c.source;
  }
}

}  // namespace
}  // namespace sdfc
