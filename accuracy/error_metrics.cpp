#include "error_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "timing_stats.h"

namespace sdfc::accuracy {

namespace {

double mean(const std::vector<double>& v) { return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }

double angle_degrees(ir::Vec3 a, ir::Vec3 b) {
  double la = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z), lb = std::sqrt(b.x * b.x + b.y * b.y + b.z * b.z);
  if (!(la > 0) || !(lb > 0)) return 180;  // a missing or broken normal is as wrong as can be
  double c = (a.x * b.x + a.y * b.y + a.z * b.z) / (la * lb);
  // atan2 of |a × b| and a · b keeps small angles exact, where acos(c) loses them.
  ir::Vec3 x{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  double s = std::sqrt(x.x * x.x + x.y * x.y + x.z * x.z) / (la * lb);
  return std::atan2(s, c) * 180 / std::numbers::pi;
}

}  // namespace

ErrorReport compare(const Image& test, const Image& reference, double pixel_angle) {
  if (test.width != reference.width || test.height != reference.height || test.depth.size() != reference.depth.size())
    throw std::invalid_argument("accuracy::compare: the images differ in size");
  ErrorReport r;
  r.pixels = reference.depth.size();
  std::vector<double> depth_errors, normal_errors;
  const bool normals = !test.normal.empty() && !reference.normal.empty();
  for (std::size_t i = 0; i < r.pixels; ++i) {
    const bool a = test.depth[i] >= 0, b = reference.depth[i] >= 0;
    if (a != b) ++r.hit_mismatches;
    if (!a || !b) continue;
    ++r.both_hit;
    const double footprint = std::max(reference.depth[i] * pixel_angle, std::numeric_limits<double>::min());
    depth_errors.push_back(std::abs(test.depth[i] - reference.depth[i]) / footprint);
    if (normals) normal_errors.push_back(angle_degrees(test.normal[i], reference.normal[i]));
  }
  r.hit_mismatch_percent = r.pixels ? 100.0 * r.hit_mismatches / r.pixels : 0;
  r.depth_mean = mean(depth_errors);
  r.depth_max = depth_errors.empty() ? 0 : *std::max_element(depth_errors.begin(), depth_errors.end());
  r.depth_p99 = depth_errors.empty() ? 0 : rt::quantile(depth_errors, 0.99);
  r.normal_mean_degrees = mean(normal_errors);
  r.normal_p99_degrees = normal_errors.empty() ? 0 : rt::quantile(normal_errors, 0.99);

  if (!test.srgb.empty() && test.srgb.size() == reference.srgb.size()) {
    double squared = 0;
    for (std::size_t i = 0; i < test.srgb.size(); ++i) {
      bool visible = false;
      for (int c = 0; c < 3; ++c) {
        int diff = int(test.srgb[i][c]) - int(reference.srgb[i][c]);
        squared += double(diff) * diff;
        visible |= std::abs(diff) > kVisibleSteps;
      }
      r.visible_pixels += visible;
    }
    double mse = squared / (3.0 * test.srgb.size());
    r.psnr_db = mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
    r.visible_percent = 100.0 * r.visible_pixels / test.srgb.size();
  }
  return r;
}

}  // namespace sdfc::accuracy
