#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "image_output.h"
#include "interface.h"

namespace sdfc::rt {
namespace {

namespace fs = std::filesystem;

// A 1-row frame with the given t values (rgb left at 0).
Frame distance_frame(std::initializer_list<float> ts) {
  Frame frame{static_cast<std::uint32_t>(ts.size()), 1, {}, {}};
  for (float t : ts) frame.pixels.insert(frame.pixels.end(), {0.0f, 0.0f, 0.0f, t});
  return frame;
}

std::uint8_t grey(const Rgba8Image& image, std::size_t pixel) { return image.pixels[pixel * 4]; }

TEST(DistanceView, NearestHitIsWhiteFarthestIsDimMissesAreBlack) {
  const Rgba8Image image = to_rgba8(distance_frame({2.0f, 6.0f, -1.0f, 4.0f}), iface::kViewDistance);
  EXPECT_EQ(grey(image, 0), 255);                              // nearest hit: 1.0
  EXPECT_EQ(grey(image, 1), std::lround(0.15f * 255));         // farthest hit: 0.15
  EXPECT_EQ(grey(image, 2), 0);                                // miss
  EXPECT_EQ(grey(image, 3), std::lround((1.0f + 0.15f) / 2 * 255));  // halfway: linear in t
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(image.pixels[i * 4 + 1], image.pixels[i * 4]);
    EXPECT_EQ(image.pixels[i * 4 + 2], image.pixels[i * 4]);
    EXPECT_EQ(image.pixels[i * 4 + 3], 255);
  }
}

TEST(DistanceView, SingleDistanceIsWhiteAndNonFiniteIsAMiss) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Rgba8Image image = to_rgba8(distance_frame({3.0f, nan, 3.0f}), iface::kViewDistance);
  EXPECT_EQ(grey(image, 0), 255);
  EXPECT_EQ(grey(image, 1), 0);
  EXPECT_EQ(grey(image, 2), 255);
}

TEST(ShadedView, EncodesLinearToSrgbAndClamps) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Frame frame{2, 1, {0.0f, 1.0f, 0.5f, 1.0f, 2.0f, -1.0f, nan, -1.0f}, {}};
  const Rgba8Image image = to_rgba8(frame, iface::kViewShaded);
  const std::vector<std::uint8_t> expected{0, 255, 188, 255, 255, 0, 0, 255};
  EXPECT_EQ(image.pixels, expected);
}

// The normal view holds 0.5 n + 0.5: written as is, not sRGB-encoded; the
// exhausted view is shaded colour like the shaded view.
// Every linear value lands on the byte the sRGB curve (here in double, an
// independent formula) rounds to, give or take the float rounding at a step.
TEST(ShadedView, SrgbBytesFollowTheCurveAcrossTheRange) {
  constexpr int kValues = 20000;
  Frame frame{kValues, 1, {}, {}};
  for (int i = 0; i < kValues; ++i) frame.pixels.insert(frame.pixels.end(), {float(i) / (kValues - 1), 0, 0, 1});
  const Rgba8Image image = to_rgba8(frame, iface::kViewShaded);
  int exact = 0, previous = 0;
  for (int i = 0; i < kValues; ++i) {
    const double c = double(float(i) / (kValues - 1));
    const double srgb = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
    const int expected = int(std::lround(srgb * 255)), got = image.pixels[std::size_t(i) * 4];
    EXPECT_LE(std::abs(got - expected), 1) << c;
    exact += got == expected;
    EXPECT_GE(got, previous) << "monotonic";
    previous = got;
  }
  EXPECT_GE(exact, kValues * 999 / 1000);
  EXPECT_EQ(image.pixels[0], 0);
  EXPECT_EQ(image.pixels[std::size_t(kValues - 1) * 4], 255);
}

TEST(NormalAndExhaustedViews, NormalsAreLinearExhaustedIsShaded) {
  const Frame frame{2, 1, {0.5f, 1.0f, 0.0f, 3.0f, 0.25f, 0.75f, 1.5f, 3.0f}, {}};
  const std::vector<std::uint8_t> normal{128, 255, 0, 255, 64, 191, 255, 255};
  EXPECT_EQ(to_rgba8(frame, iface::kViewNormal).pixels, normal);
  EXPECT_EQ(to_rgba8(frame, iface::kViewExhausted).pixels, to_rgba8(frame, iface::kViewShaded).pixels);
}

TEST(ToRgba8, RejectsUnknownViewAndMalformedFrame) {
  EXPECT_THROW(to_rgba8(distance_frame({1.0f}), 7), std::invalid_argument);
  EXPECT_THROW(to_rgba8(Frame{2, 2, {0.0f}, {}}, iface::kViewShaded), std::invalid_argument);
}

// A 1-row frame of counts in r, as the steps view and an instrumented build write them.
Frame count_frame(std::initializer_list<float> counts) {
  Frame frame{static_cast<std::uint32_t>(counts.size()), 1, {}, {}};
  for (float c : counts) frame.pixels.insert(frame.pixels.end(), {c, 0.0f, 0.0f, 1.0f});
  return frame;
}

TEST(HeatViews, RunFromBlackAtZeroToWhiteAtTheFramesMost) {
  for (std::uint32_t view : {iface::kViewSteps, iface::kViewEvaluations}) {
    const Frame frame = count_frame({0.0f, 40.0f, 10.0f, 20.0f});
    const Rgba8Image image = to_rgba8(frame, view);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(image.pixels[0 * 4 + c], 0);    // no steps: black
      EXPECT_EQ(image.pixels[1 * 4 + c], 255);  // the most: white
    }
    // Brighter with more steps (the ramp's luminance rises).
    auto luminance = [&](std::size_t i) {
      return 0.2126 * image.pixels[i * 4] + 0.7152 * image.pixels[i * 4 + 1] + 0.0722 * image.pixels[i * 4 + 2];
    };
    EXPECT_LT(luminance(2), luminance(3));
    EXPECT_LT(luminance(3), luminance(1));
    const HeatScale scale = heat_scale(frame);
    EXPECT_DOUBLE_EQ(scale.max, 40.0);
    EXPECT_DOUBLE_EQ(scale.mean, 17.5);
  }
  EXPECT_TRUE(is_heat_view(iface::kViewSteps));
  EXPECT_FALSE(is_heat_view(iface::kViewShaded));
  EXPECT_EQ(heat_colour(-1.0f), heat_colour(0.0f));  // clamped
  EXPECT_EQ(heat_colour(2.0f), heat_colour(1.0f));
}

TEST(ViewNames, RoundTripAndRejectUnknown) {
  for (std::uint32_t view = 0; view < iface::kViewCount; ++view)
    EXPECT_EQ(parse_view_mode(view_mode_name(view)), view);
  EXPECT_FALSE(parse_view_mode("heat"));
  EXPECT_EQ(parse_view_mode("steps"), iface::kViewSteps);
}

TEST(ImageSize, ParsesWxHAndRejectsTheRest) {
  const auto size = parse_image_size("640x480");
  ASSERT_TRUE(size);
  EXPECT_EQ(size->width, 640u);
  EXPECT_EQ(size->height, 480u);
  for (const char* bad : {"640", "0x480", "640x", "x480", "640x480x2", "-1x2", "64 x48"})
    EXPECT_FALSE(parse_image_size(bad)) << bad;
}

TEST(CountNonFinite, CountsPlantedValues) {
  Frame frame{4, 4, std::vector<float>(64, 0.5f), {}};
  EXPECT_EQ(count_non_finite(frame), 0u);
  frame.pixels[0] = std::numeric_limits<float>::quiet_NaN();
  frame.pixels[17] = std::numeric_limits<float>::quiet_NaN();
  frame.pixels[42] = std::numeric_limits<float>::infinity();
  frame.pixels[63] = -std::numeric_limits<float>::infinity();
  EXPECT_EQ(count_non_finite(frame), 4u);
}

class WritePng : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sdfc_runtime_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static Rgba8Image image() {
    return to_rgba8(Frame{3, 2, std::vector<float>(24, 0.25f), {}}, iface::kViewShaded);
  }
  static fs::path tmp_of(fs::path path) { return path += ".tmp"; }

  fs::path dir_;
};

TEST_F(WritePng, WritesAPngAndLeavesNoTmp) {
  const fs::path path = dir_ / "out.png";
  ASSERT_EQ(write_png(path, image()), "");
  std::ifstream in(path, std::ios::binary);
  std::string header(8, '\0');
  in.read(header.data(), 8);
  EXPECT_EQ(header, "\x89PNG\r\n\x1a\n");
  EXPECT_FALSE(fs::exists(tmp_of(path)));
}

TEST_F(WritePng, ReplacesAnExistingFile) {
  const fs::path path = dir_ / "out.png";
  std::ofstream(path) << "old";
  ASSERT_EQ(write_png(path, image()), "");
  EXPECT_GT(fs::file_size(path), 3u);
  EXPECT_FALSE(fs::exists(tmp_of(path)));
}

TEST_F(WritePng, MissingDirectoryIsAnErrorAndLeavesNothing) {
  const fs::path path = dir_ / "no" / "such" / "dir" / "out.png";
  const std::string error = write_png(path, image());
  EXPECT_NE(error, "");
  EXPECT_NE(error.find("out.png"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(tmp_of(path)));
  EXPECT_FALSE(fs::exists(dir_ / "no"));
}

TEST_F(WritePng, MalformedImageIsAnError) {
  const fs::path path = dir_ / "out.png";
  EXPECT_NE(write_png(path, Rgba8Image{2, 2, {1, 2, 3}}), "");
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace sdfc::rt
