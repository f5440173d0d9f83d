// The sweep's error metrics on synthetic images whose answers are known by
// construction.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "error_metrics.h"

namespace sdfc::accuracy {
namespace {

Image flat(std::uint32_t w, std::uint32_t h, double depth, ir::Vec3 normal, std::uint8_t grey) {
  Image image;
  image.width = w, image.height = h;
  image.depth.assign(std::size_t{w} * h, depth);
  image.normal.assign(std::size_t{w} * h, normal);
  image.srgb.assign(std::size_t{w} * h, {grey, grey, grey});
  return image;
}

TEST(ErrorMetrics, IdenticalImagesHaveNoError) {
  Image a = flat(8, 4, 5.0, {0, 1, 0}, 100);
  ErrorReport r = compare(a, a, 0.01);
  EXPECT_EQ(r.pixels, 32u);
  EXPECT_EQ(r.hit_mismatches, 0u);
  EXPECT_EQ(r.both_hit, 32u);
  EXPECT_EQ(r.depth_max, 0);
  EXPECT_EQ(r.normal_mean_degrees, 0);
  EXPECT_TRUE(std::isinf(r.psnr_db));
  EXPECT_EQ(r.visible_pixels, 0u);
}

TEST(ErrorMetrics, HitMismatchesCountEitherWay) {
  Image ref = flat(10, 10, 2.0, {0, 1, 0}, 50);
  Image test = ref;
  test.depth[3] = -1;   // the test misses
  ref.depth[7] = -1;    // the reference misses
  ErrorReport r = compare(test, ref, 0.01);
  EXPECT_EQ(r.hit_mismatches, 2u);
  EXPECT_DOUBLE_EQ(r.hit_mismatch_percent, 2.0);
  EXPECT_EQ(r.both_hit, 98u);
}

TEST(ErrorMetrics, DepthErrorIsInPixelFootprints) {
  // At t = 10 a pixel of 0.01 rad spans 0.1: 0.05 too far is half a footprint.
  Image ref = flat(4, 1, 10.0, {0, 0, 1}, 0);
  Image test = ref;
  test.depth = {10.05, 10.0, 9.9, 10.0};
  ErrorReport r = compare(test, ref, 0.01);
  EXPECT_NEAR(r.depth_max, 1.0, 1e-9);                 // 0.1 / 0.1
  EXPECT_NEAR(r.depth_mean, (0.5 + 1.0) / 4, 1e-9);
}

TEST(ErrorMetrics, NormalErrorIsTheAngleInDegrees) {
  Image ref = flat(2, 1, 1.0, {0, 0, 1}, 0);
  Image test = ref;
  const double one_degree = std::numbers::pi / 180;
  test.normal[0] = {std::sin(one_degree), 0, std::cos(one_degree)};
  test.normal[1] = {1, 0, 0};  // perpendicular
  ErrorReport r = compare(test, ref, 0.01);
  EXPECT_NEAR(r.normal_mean_degrees, (1.0 + 90.0) / 2, 1e-9);
}

TEST(ErrorMetrics, TinyNormalAnglesStayExact) {
  Image ref = flat(1, 1, 1.0, {0, 0, 1}, 0);
  Image test = ref;
  const double angle = 1e-7;  // acos(cos(1e-7 rad)) would round to 0
  test.normal[0] = {std::sin(angle), 0, std::cos(angle)};
  EXPECT_NEAR(compare(test, ref, 0.01).normal_mean_degrees, angle * 180 / std::numbers::pi, 1e-15);
}

TEST(ErrorMetrics, PsnrAndVisiblePixels) {
  // Every channel one step off: MSE 1, PSNR 20 log10(255) = 48.13 dB; no pixel visibly wrong.
  Image ref = flat(4, 4, 1.0, {0, 0, 1}, 100);
  Image test = flat(4, 4, 1.0, {0, 0, 1}, 101);
  ErrorReport r = compare(test, ref, 0.01);
  EXPECT_NEAR(r.psnr_db, 20 * std::log10(255.0), 1e-9);
  EXPECT_EQ(r.visible_pixels, 0u);
  // One channel of one pixel 9 steps off (> 8/255): one visible pixel of 16.
  test = ref;
  test.srgb[5][1] = 109;
  r = compare(test, ref, 0.01);
  EXPECT_EQ(r.visible_pixels, 1u);
  EXPECT_DOUBLE_EQ(r.visible_percent, 100.0 / 16);
  EXPECT_NEAR(r.psnr_db, 10 * std::log10(255.0 * 255.0 / (81.0 / 48)), 1e-9);
  // Exactly 8 steps is not visible.
  test.srgb[5][1] = 108;
  EXPECT_EQ(compare(test, ref, 0.01).visible_pixels, 0u);
}

TEST(ErrorMetrics, MissingNormalsOrColoursSkipThoseMetrics) {
  Image ref = flat(2, 2, 1.0, {0, 0, 1}, 10);
  Image test = ref;
  test.normal.clear();
  test.srgb.clear();
  ErrorReport r = compare(test, ref, 0.01);
  EXPECT_EQ(r.normal_mean_degrees, 0);
  EXPECT_EQ(r.visible_pixels, 0u);
  EXPECT_EQ(r.both_hit, 4u);
}

TEST(ErrorMetrics, DifferentSizesAreRefused) {
  EXPECT_THROW(compare(flat(2, 2, 1, {0, 0, 1}, 0), flat(3, 2, 1, {0, 0, 1}, 0), 0.01), std::invalid_argument);
}

}  // namespace
}  // namespace sdfc::accuracy
