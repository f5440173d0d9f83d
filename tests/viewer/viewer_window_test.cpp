// sdfview in a real window (Xvfb, lavapipe, the validation layer), driven by
// a script: an edit shows and equals a headless sdfr render of the new file;
// a broken save keeps the last good frame and shows the error; a fix
// recovers; a half-written save crashes nothing; a slider changes the picture
// without a compile; the camera orbits and resets; the window resizes.
// Run under xvfb-run (tests/viewer/CMakeLists.txt).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include "ir/render_quality.h"
#include "scratch_dir.h"
#include "test_scene.h"

namespace {

namespace fs = std::filesystem;

struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
};

Png load(const fs::path& path) {
  Png png;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &png.width, &png.height, &channels, 4);
  if (!data) {
    ADD_FAILURE() << "cannot read " << path;
    return png;
  }
  png.rgba.assign(data, data + std::size_t(png.width) * png.height * 4);
  stbi_image_free(data);
  return png;
}

// Pixels whose largest channel difference exceeds `tolerance` (of 255).
std::size_t differing_pixels(const Png& a, const Png& b, int tolerance) {
  if (a.width != b.width || a.height != b.height) {
    ADD_FAILURE() << fmt::format("sizes differ: {}x{} vs {}x{}", a.width, a.height, b.width, b.height);
    return std::size_t(-1);
  }
  std::size_t count = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    int most = 0;
    for (int c = 0; c < 3; ++c) most = std::max(most, std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])));
    if (most > tolerance) ++count;
  }
  return count;
}

nlohmann::json read_status(const fs::path& path) {
  std::ifstream in(path);
  if (!in) {
    ADD_FAILURE() << "no status " << path;
    return {};
  }
  return nlohmann::json::parse(in);
}

int run(const std::string& command) {
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

constexpr const char* kVersion1 = sdfc::view::test::kSphereOnPlane;
// The edit: a box joins, the sphere moves.
constexpr const char* kVersion2 = R"(camera { position 0 1.5 -4; target 0 0.5 0; fov 50 }
directional_light { direction -0.5 -1 0.3; shadows on }
param radius { default 0.6; min 0.2; max 1.0 }
plane { }
sphere { position -0.8 0.6 0; radius radius }
box { position 0.9 0.5 0.3; size 0.8 }
)";
// Another edit (the box grows), and one that moves the file's camera.
const std::string kVersion2b = std::string(kVersion2).replace(std::string(kVersion2).find("size 0.8"), 8, "size 1.1");
const std::string kVersion4 =
    std::string(kVersion2).replace(0, std::string(kVersion2).find(';'), "camera { position 1 2 -5");
constexpr const char* kBroken = R"(camera { position 0 1.5 -4; target 0 0.5 0; fov 50 }
plane { }
sphere { position 0 0.6 0; radius -2 }
)";

// Same size, same camera; both lavapipe. The viewer's shader reads the
// camera from push constants and sdfr's bakes it, so a few pixels may round
// differently: at most 0.5 % of pixels may differ by more than 2/255.
constexpr int kTolerance = 2;
constexpr double kDifferingShare = 0.005;

class ViewerWindow : public ::testing::Test {
 protected:
  fs::path at(const std::string& name) const { return dir_ / name; }
  int sdfr(const fs::path& scene, const fs::path& png, const std::string& extra = "") const {
    return run(fmt::format("'{}' '{}' -o '{}' --size 160x120 {} > /dev/null", SDFR_PATH, scene.string(), png.string(),
                           extra));
  }
  sdfc::view::test::ScratchDir dir_{"sdfview-window"};
};

TEST_F(ViewerWindow, EditBreakFixSliderCameraResize) {
  write(at("scene.sdf"), kVersion1);
  write(at("v1.sdf"), kVersion1);
  write(at("v2.sdf"), kVersion2);
  write(at("broken.sdf"), kBroken);
  write(at("v2b.sdf"), kVersion2b);
  write(at("v4.sdf"), kVersion4);
  const std::string d = dir_.path().string() + "/";
  write(at("script.txt"), fmt::format(R"(wait-compile
screenshot {0}shot_v1.png
status {0}s_v1.json
write-file {0}scene.sdf {0}v2.sdf
wait-compile
screenshot {0}shot_v2.png
status {0}s_v2.json
write-file {0}scene.sdf {0}broken.sdf
wait-compile
wait-frames 2
screenshot {0}shot_broken.png
status {0}s_broken.json
write-partial {0}scene.sdf {0}v2.sdf 75
wait-compile
wait-frames 1
screenshot {0}shot_partial.png
status {0}s_partial.json
write-file {0}scene.sdf {0}v2.sdf
wait-compile
status {0}s_fixed.json
set-param radius 0.9
wait-frames 2
screenshot {0}shot_param.png
status {0}s_param.json
orbit 40 10
wait-frames 1
screenshot {0}shot_orbit.png
reset-camera
wait-frames 2
screenshot {0}shot_reset.png
view steps
wait-frames 2
screenshot {0}shot_steps.png
view shaded
resize 200 140
wait-frames 5
screenshot {0}shot_resized.png
status {0}s_resized.json
orbit 30 0
wait-frames 1
status {0}s_orbited.json
write-file {0}scene.sdf {0}v2b.sdf
wait-compile
status {0}s_kept.json
write-file {0}scene.sdf {0}v4.sdf
wait-compile
status {0}s_new_camera.json
quality draft
wait-compile
status {0}s_draft.json
quality file
wait-compile
status {0}s_file_quality.json
quit
)",
                                      d));
  const int viewer = run(fmt::format("SDFC_DEVICE=cpu '{}' '{}' --size 160x120 --validation --script '{}' > '{}' 2> '{}'",
                                     SDFVIEW_PATH, at("scene.sdf").string(), at("script.txt").string(),
                                     at("stdout.txt").string(), at("stderr.txt").string()));
  std::ifstream err(at("stderr.txt"));
  const std::string stderr_text{std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>()};
  ASSERT_EQ(viewer, 0) << "sdfview failed (3: validation messages):\n" << stderr_text;

  ASSERT_EQ(sdfr(at("v1.sdf"), at("ref_v1.png")), 0);
  ASSERT_EQ(sdfr(at("v2.sdf"), at("ref_v2.png")), 0);
  ASSERT_EQ(sdfr(at("v2.sdf"), at("ref_param.png"), "--param radius=0.9"), 0);
  const Png v1 = load(at("shot_v1.png")), v2 = load(at("shot_v2.png"));
  const std::size_t pixels = std::size_t(v1.width) * v1.height;
  ASSERT_EQ(v1.width, 160);
  ASSERT_EQ(v1.height, 120);

  // The first version and the edit, each as sdfr draws it.
  const std::size_t v1_off = differing_pixels(v1, load(at("ref_v1.png")), kTolerance);
  const std::size_t v2_off = differing_pixels(v2, load(at("ref_v2.png")), kTolerance);
  std::cout << fmt::format("viewer vs sdfr: v1 {} of {} pixels differ by > {}/255, v2 {}\n", v1_off, pixels,
                           kTolerance, v2_off);
  EXPECT_LE(v1_off, pixels * kDifferingShare);
  EXPECT_LE(v2_off, pixels * kDifferingShare);
  EXPECT_GT(differing_pixels(v1, v2, kTolerance), pixels / 20) << "the edit must show";
  const nlohmann::json s_v1 = read_status(at("s_v1.json")), s_v2 = read_status(at("s_v2.json"));
  EXPECT_EQ(s_v1["shader"], "specialized");
  EXPECT_EQ(s_v2["shader"], "specialized");
  EXPECT_GT(s_v2["generation"], s_v1["generation"]);
  EXPECT_EQ(s_v2["error"], "");

  // A broken save: the last good frame stays, the error is on screen with file:line:col and a caret.
  EXPECT_EQ(differing_pixels(load(at("shot_broken.png")), v2, 0), 0u);
  const nlohmann::json s_broken = read_status(at("s_broken.json"));
  const std::string error = s_broken["error"];
  EXPECT_NE(error.find("scene.sdf:3:35: error:"), std::string::npos) << error;
  EXPECT_NE(error.find('^'), std::string::npos) << error;
  EXPECT_EQ(s_broken["generation"], s_v2["generation"]) << "still showing the last good version";
  EXPECT_NE(stderr_text.find("scene.sdf:3:35: error:"), std::string::npos) << "the terminal shows it too";

  // Half a file: one more failed compile, the last good frame, no crash.
  EXPECT_NE(read_status(at("s_partial.json"))["error"], "");
  EXPECT_EQ(differing_pixels(load(at("shot_partial.png")), v2, 0), 0u);

  // Fixed: the error clears.
  const nlohmann::json s_fixed = read_status(at("s_fixed.json"));
  EXPECT_EQ(s_fixed["error"], "");
  EXPECT_GT(s_fixed["generation"], s_v2["generation"]);

  // A slider: a different picture, the one sdfr draws for that value, and no compile.
  const nlohmann::json s_param = read_status(at("s_param.json"));
  EXPECT_EQ(s_param["compiles_started"], s_fixed["compiles_started"]);
  EXPECT_NEAR(double(s_param["parameters"]["radius"]), 0.9, 1e-6);  // pushed as a float
  const Png param = load(at("shot_param.png"));
  EXPECT_GT(differing_pixels(param, v2, kTolerance), pixels / 100);
  EXPECT_LE(differing_pixels(param, load(at("ref_param.png")), kTolerance), pixels * kDifferingShare);

  // The camera orbits, and resets to the file's.
  EXPECT_GT(differing_pixels(load(at("shot_orbit.png")), param, kTolerance), pixels / 20);
  EXPECT_EQ(differing_pixels(load(at("shot_reset.png")), param, 0), 0u);

  // The step heat map is another picture.
  EXPECT_GT(differing_pixels(load(at("shot_steps.png")), param, kTolerance), pixels / 4);

  // The window resized, and the render with it.
  const Png resized = load(at("shot_resized.png"));
  EXPECT_EQ(resized.width, 200);
  EXPECT_EQ(resized.height, 140);
  EXPECT_EQ(read_status(at("s_resized.json"))["width"], 200);

  // A reload keeps the user's camera, unless the file's camera changed.
  const nlohmann::json orbited = read_status(at("s_orbited.json")), kept = read_status(at("s_kept.json"));
  EXPECT_GT(kept["generation"], orbited["generation"]);
  EXPECT_EQ(kept["camera"], orbited["camera"]);
  EXPECT_NE(orbited["camera"]["position"], (nlohmann::json{0.0, 1.5, -4.0}));
  const nlohmann::json moved = read_status(at("s_new_camera.json"));
  EXPECT_EQ(moved["camera"]["position"], (nlohmann::json{1.0, 2.0, -5.0}));

  // The overlay's quality choice recompiles with the preset, and back.
  const nlohmann::json draft = read_status(at("s_draft.json")), file_quality = read_status(at("s_file_quality.json"));
  EXPECT_GT(draft["generation"], moved["generation"]);
  EXPECT_EQ(draft["quality"]["preset"], "draft");
  EXPECT_EQ(draft["quality"]["max_steps"], sdfc::ir::preset_knobs(sdfc::ir::Quality::Draft).max_steps);
  EXPECT_EQ(file_quality["quality"]["preset"], "balanced");
  EXPECT_EQ(draft["camera"], moved["camera"]) << "a quality change keeps the camera";
}

TEST_F(ViewerWindow, ScreenshotFlagWritesTheViewAndQuits) {
  write(at("scene.sdf"), kVersion1);
  ASSERT_EQ(run(fmt::format("SDFC_DEVICE=cpu '{}' '{}' --size 160x120 --validation --screenshot '{}' > /dev/null",
                            SDFVIEW_PATH, at("scene.sdf").string(), at("shot.png").string())),
            0);
  ASSERT_EQ(sdfr(at("scene.sdf"), at("ref.png")), 0);
  const Png shot = load(at("shot.png"));
  EXPECT_LE(differing_pixels(shot, load(at("ref.png")), kTolerance), 160 * 120 * kDifferingShare);
}

// The viewer's clock: --time starts it at an instant, set-time moves it; the
// picture is the one sdfr renders at that instant, and the sphere moves.
TEST_F(ViewerWindow, TheAnimationsClockShowsTheInstantSdfrRenders) {
  write(at("moving.sdf"), "animation { duration 2; fps 10 }\ncamera { position 0 0 -5; target 0 0 0 }\n"
                          "sphere { radius 0.6; position 1.5 * sin(time * pi) 0 0 }\n");
  ASSERT_EQ(run(fmt::format("SDFC_DEVICE=cpu '{}' '{}' --offscreen --size 160x120 --validation --time 0.5 --screenshot '{}' > /dev/null",
                            SDFVIEW_PATH, at("moving.sdf").string(), at("half.png").string())),
            0);
  ASSERT_EQ(sdfr(at("moving.sdf"), at("ref_half.png"), "--time 0.5"), 0);
  ASSERT_EQ(sdfr(at("moving.sdf"), at("ref_start.png"), "--time 0"), 0);
  const Png half = load(at("half.png"));
  EXPECT_LE(differing_pixels(half, load(at("ref_half.png")), kTolerance), 160 * 120 * kDifferingShare);
  EXPECT_GT(differing_pixels(half, load(at("ref_start.png")), kTolerance), 160 * 120 / 20) << "the sphere moved";

  write(at("script.txt"), fmt::format("wait-compile\nset-time 1.5\nwait-frames 2\nstatus {}\nscreenshot {}\nquit\n",
                                      at("status.json").string(), at("late.png").string()));
  ASSERT_EQ(run(fmt::format("SDFC_DEVICE=cpu '{}' '{}' --offscreen --size 160x120 --validation --script '{}' > /dev/null",
                            SDFVIEW_PATH, at("moving.sdf").string(), at("script.txt").string())),
            0);
  const nlohmann::json status = read_status(at("status.json"));
  EXPECT_EQ(status["animation"]["time"], 1.5);
  EXPECT_EQ(status["animation"]["frame"], 15);
  EXPECT_FALSE(status["animation"]["playing"].get<bool>());
  ASSERT_EQ(sdfr(at("moving.sdf"), at("ref_late.png"), "--time 1.5"), 0);
  EXPECT_LE(differing_pixels(load(at("late.png")), load(at("ref_late.png")), kTolerance), 160 * 120 * kDifferingShare);

  // In a window, `play` runs the clock by the frames' own times.
  write(at("play.txt"), fmt::format("wait-compile\nset-time 0\nplay\nwait-frames 6\nstatus {}\nquit\n", at("played.json").string()));
  ASSERT_EQ(run(fmt::format("SDFC_DEVICE=cpu '{}' '{}' --size 160x120 --validation --script '{}' > /dev/null", SDFVIEW_PATH,
                            at("moving.sdf").string(), at("play.txt").string())),
            0);
  const nlohmann::json played = read_status(at("played.json"));
  EXPECT_TRUE(played["animation"]["playing"].get<bool>());
  EXPECT_GT(played["animation"]["time"].get<double>(), 0.0) << "six frames later the clock has moved";

  write(at("bad.txt"), "wait-compile\nset-param time 1\nquit\n");
  EXPECT_EQ(run(fmt::format("SDFC_DEVICE=cpu '{}' '{}' --offscreen --size 64x48 --script '{}' > /dev/null 2>&1", SDFVIEW_PATH,
                            at("moving.sdf").string(), at("bad.txt").string())),
            1)
      << "the clock is set with set-time, not set-param";
}

TEST_F(ViewerWindow, AFileThatNeverCompilesIsAnErrorForScreenshot) {
  write(at("scene.sdf"), kBroken);
  EXPECT_EQ(run(fmt::format("SDFC_DEVICE=cpu '{}' '{}' --size 64x48 --screenshot '{}' > /dev/null 2>&1", SDFVIEW_PATH,
                            at("scene.sdf").string(), at("shot.png").string())),
            1);
  EXPECT_FALSE(fs::exists(at("shot.png")));
}

}  // namespace
