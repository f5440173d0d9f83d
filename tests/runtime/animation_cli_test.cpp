// sdfr renders animations as a user runs it: --time for one instant,
// --animate for every frame (numbered PNGs, or a clip that ffmpeg encodes,
// which tools/install-deps.sh installs), one compile for the whole sequence.
// Each frame of a sequence is the picture --time renders at its instant.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "run_command.h"

namespace sdfc {
namespace {

namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// 1 s at 8 fps, looping: frames 0-7 at time 0, 0.125, ... 0.875.
constexpr const char* kScene =
    "animation { duration 1; fps 8 }\ncamera { position 0 0 -5; target 0 0 0 }\n"
    "sphere { radius 0.6; position 1.5 * sin(time * 2 * pi) 0 0 }\n";

class AnimationCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sdfc-animation-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(at("moving.sdf")) << kScene;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  test::Finished sdfr(const std::string& flags) const {
    return test::run_command(std::string(SDFR) + " " + at("moving.sdf") + " --device cpu --validation --size 40x30 " + flags);
  }

  fs::path dir_;
};

TEST_F(AnimationCli, NumberedPngsAreTheFramesTimeRendersAtTheirInstants) {
  test::Finished r = sdfr("--animate -o " + at("frames/f%03d.png"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r.output, "animation: 8 frames (1 s at 8 fps, looping)")) << r.output;
  EXPECT_EQ(r.output.find("compile:"), r.output.rfind("compile:")) << "one compile for the whole sequence:\n" << r.output;
  for (int i = 0; i < 8; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frames/f%03d.png", i);
    EXPECT_TRUE(fs::exists(at(name))) << name;
  }
  EXPECT_FALSE(fs::exists(at("frames/f008.png"))) << "a loop's last instant is its first frame";
  // The sphere moves: frames 0 and 2 (time 0 and 0.25) differ; frame 2 is --time 0.25.
  EXPECT_NE(read(at("frames/f000.png")), read(at("frames/f002.png")));
  ASSERT_EQ(sdfr("--time 0.25 -o " + at("quarter.png")).status, 0);
  EXPECT_EQ(read(at("frames/f002.png")), read(at("quarter.png")));
  ASSERT_EQ(sdfr("--time 0 -o " + at("start.png")).status, 0);
  EXPECT_EQ(read(at("frames/f000.png")), read(at("start.png")));
}

TEST_F(AnimationCli, ClipsAreEncodedByFfmpegAndLandWhole) {
  for (const char* name : {"clip.gif", "clip.mp4"}) {
    test::Finished r = sdfr(std::string("--animate -o ") + at(name));
    ASSERT_EQ(r.status, 0) << r.output;
    ASSERT_TRUE(fs::exists(at(name))) << name;
    EXPECT_GT(fs::file_size(at(name)), 100u) << name;
    const test::Finished probe =
        test::run_command("ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 " + at(name));
    ASSERT_EQ(probe.status, 0) << probe.output;
    EXPECT_EQ(std::stoi(probe.output), 8) << name;
  }
  for (const fs::directory_entry& e : fs::directory_iterator(dir_))
    EXPECT_FALSE(has(e.path().filename().string(), ".partial")) << "a temporary left behind: " << e.path();
}

TEST_F(AnimationCli, MistakesAreClearErrorsThatWriteNothing) {
  struct Bad {
    std::string flags, message;
  };
  const Bad cases[] = {
      {"--animate -o " + at("one.png"), "an animation needs a numbered name with one %d or %04d"},
      {"--animate -o " + at("two%d%d.png"), "an animation needs a numbered name"},
      {"--time 1.5 -o " + at("late.png"), "--time 1.5 is outside the scene's animation, [0, 1] seconds"},
      {"--time 0.5 --animate -o " + at("f%d.png"), "excludes"},
      {"--param time=0.5 -o " + at("p.png"), "'time' is the animation's clock; give the instant with --time SECONDS"},
      {"--backend interpret --animate -o " + at("i%d.png"), "--animate needs the specialized shader"},
  };
  for (const Bad& c : cases) {
    test::Finished r = sdfr(c.flags);
    EXPECT_NE(r.status, 0) << c.flags;
    EXPECT_TRUE(has(r.output, c.message)) << c.flags << "\n" << r.output;
  }
  std::ofstream(at("still.sdf")) << "sphere { }\n";
  test::Finished still =
      test::run_command(std::string(SDFR) + " " + at("still.sdf") + " --device cpu --size 8x8 --time 0 -o " + at("s.png"));
  EXPECT_EQ(still.status, 1);
  EXPECT_TRUE(has(still.output, "--time needs a scene that moves")) << still.output;
  for (const fs::directory_entry& e : fs::directory_iterator(dir_))
    EXPECT_NE(e.path().extension(), ".png") << "written despite the error: " << e.path();
}

}  // namespace
}  // namespace sdfc
