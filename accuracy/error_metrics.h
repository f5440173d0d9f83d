// How far a render is from the reference, in the units a user can judge:
// pixels whose hit/miss disagrees, depth error in pixel footprints, normal
// error in degrees, and the shaded image's PSNR and share of visibly wrong
// pixels. Plain data in, numbers out: unit-tested on synthetic images.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ir/ir.h"

namespace sdfc::accuracy {

// One render, per pixel, row-major. Empty normal or srgb vectors skip those metrics.
struct Image {
  std::uint32_t width = 0, height = 0;
  std::vector<double> depth;                      // t along the ray; < 0 = a miss
  std::vector<ir::Vec3> normal;                   // unit, where depth >= 0
  std::vector<std::array<std::uint8_t, 3>> srgb;  // the shaded picture, 8-bit sRGB
};

// A channel off by more than this many 8-bit steps is a visible difference.
constexpr int kVisibleSteps = 8;

struct ErrorReport {
  std::size_t pixels = 0;
  std::size_t hit_mismatches = 0;  // hit in one image, miss in the other
  double hit_mismatch_percent = 0;
  std::size_t both_hit = 0;  // the pixels depth and normal errors are over
  // |t - t_ref| / (t_ref · pixel_angle): how many pixel footprints along the ray.
  double depth_mean = 0, depth_p99 = 0, depth_max = 0;
  double normal_mean_degrees = 0, normal_p99_degrees = 0;
  double psnr_db = 0;               // over RGB; +infinity when identical
  std::size_t visible_pixels = 0;  // some channel off by > kVisibleSteps
  double visible_percent = 0;
};

// Throws std::invalid_argument when the sizes differ.
ErrorReport compare(const Image& test, const Image& reference, double pixel_angle);

}  // namespace sdfc::accuracy
