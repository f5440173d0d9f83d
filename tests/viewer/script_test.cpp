#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <sys/stat.h>

#include "scratch_dir.h"
#include "script.h"

namespace sdfc::view {
namespace {

TEST(Script, ParsesEveryStepWithItsArguments) {
  const Script s = parse_script_text("s.txt",
                                     "# a comment\n"
                                     "wait-frames 3\n"
                                     "\n"
                                     "write-file a.sdf b.sdf   # trailing comment\n"
                                     "write-partial a.sdf b.sdf 40\n"
                                     "wait-compile\nwait-compile 5\n"
                                     "set-param r 0.5\nview steps\nquality draft\norbit 30 -10\npan 0.1 0\nzoom 2\n"
                                     "reset-camera\nframe-scene\nresize 200 100\nscreenshot x.png\nstatus s.json\nquit\n");
  ASSERT_TRUE(s.ok()) << s.error;
  ASSERT_EQ(s.steps.size(), 17u);
  EXPECT_EQ(s.steps[7].kind, StepKind::Quality);
  EXPECT_EQ(s.steps[7].args, (std::vector<std::string>{"draft"}));
  EXPECT_EQ(s.steps[0].kind, StepKind::WaitFrames);
  EXPECT_EQ(s.steps[0].line, 2u);
  EXPECT_EQ(s.steps[1].kind, StepKind::WriteFile);
  EXPECT_EQ(s.steps[1].args, (std::vector<std::string>{"a.sdf", "b.sdf"}));
  EXPECT_EQ(s.steps[1].line, 4u);
  EXPECT_EQ(s.steps[2].args.size(), 3u);
  EXPECT_EQ(s.steps[4].args, (std::vector<std::string>{"5"}));
  EXPECT_EQ(s.steps[5].kind, StepKind::SetParam);
  EXPECT_EQ(s.steps.back().kind, StepKind::Quit);
}

TEST(Script, ReportsTheLineOfABadStep) {
  EXPECT_EQ(parse_script_text("s.txt", "wait-frames 1\nfly 3\n").error, "s.txt:2: error: unknown step 'fly'");
  EXPECT_EQ(parse_script_text("s.txt", "orbit 1\n").error, "s.txt:1: error: 'orbit' takes 2 argument(s), got 1");
  EXPECT_EQ(parse_script_text("s.txt", "zoom fast\n").error, "s.txt:1: error: 'zoom': 'fast' is not a number");
  EXPECT_EQ(parse_script_text("s.txt", "set-param r nan\n").error, "s.txt:1: error: 'set-param': 'nan' is not a number");
  EXPECT_EQ(parse_script_text("s.txt", "wait-compile 1 2\n").error,
            "s.txt:1: error: 'wait-compile' takes 0 to 1 argument(s), got 2");
}

TEST(Script, EditorStyleSaveReplacesTheFileByRename) {
  const test::ScratchDir dir("sdfview-script");
  const auto target = dir / "scene.sdf";
  { std::ofstream(target) << "old"; }
  struct stat before {}, after {};
  ASSERT_EQ(::stat(target.c_str(), &before), 0);
  ASSERT_EQ(save_like_an_editor(target, "new text"), "");
  ASSERT_EQ(::stat(target.c_str(), &after), 0);
  std::ifstream in(target);
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_EQ(text, "new text");
  EXPECT_NE(before.st_ino, after.st_ino) << "a new file renamed into place, as editors save";
  // Nothing but the target is left behind.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator()), 1);
}

}  // namespace
}  // namespace sdfc::view
