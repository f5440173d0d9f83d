// The closed-form intersections that check the tracer, checked themselves by
// hand-computed values and by a brute-force scan of the ray for solid membership.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "analytic.h"
#include "scenes.h"

namespace sdfc::reference {
namespace {

using namespace analytic;
using namespace testing;

TEST(Analytic, RaySphereByHand) {
  EXPECT_DOUBLE_EQ(ray_sphere({0, 0, -5}, {0, 0, 1}, {0, 0, 0}, 1), 4);
  EXPECT_DOUBLE_EQ(ray_sphere({0, 0, -5}, {0, 0, 2}, {0, 0, 0}, 1), 2);  // t in units of the direction
  EXPECT_DOUBLE_EQ(ray_sphere({0, 1, -5}, {0, 0, 1}, {0, 0, 0}, 1), 5);  // tangent
  EXPECT_EQ(ray_sphere({0, 1.5, -5}, {0, 0, 1}, {0, 0, 0}, 1), -1);
  EXPECT_EQ(ray_sphere({0, 0, -5}, {0, 0, -1}, {0, 0, 0}, 1), -1);  // behind
  EXPECT_EQ(ray_sphere({0.2, 0, 0}, {1, 0, 0}, {0, 0, 0}, 1), 0);   // inside
  EXPECT_DOUBLE_EQ(ray_sphere({3, 7, 1}, {0, -1, 0}, {3, 2, 1}, 2), 3);
}

TEST(Analytic, RayHalfSpaceByHand) {
  const ir::Vec3 up{0, 1, 0};
  EXPECT_DOUBLE_EQ(ray_half_space({0, 2, 0}, unit({1, -1, 0}), up, 0), 2 * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(ray_half_space({0, 2, 0}, {0, -1, 0}, up, -1), 3);
  EXPECT_EQ(ray_half_space({0, 2, 0}, {1, 0, 0}, up, 0), -1);  // parallel: no NaN, no hit
  EXPECT_EQ(ray_half_space({0, 2, 0}, {0, 1, 0}, up, 0), -1);
  EXPECT_EQ(ray_half_space({0, -2, 0}, {1, 0, 0}, up, 0), 0);  // below the plane: inside
  EXPECT_EQ(ray_half_space({0, 0, 0}, {1, 0, 0}, up, 0), 0);   // on it
}

TEST(Analytic, RayBoxByHand) {
  const ir::Vec3 c{0, 0, 0}, h{1, 1, 1};
  EXPECT_DOUBLE_EQ(ray_box({-5, 0, 0}, {1, 0, 0}, c, h), 4);
  EXPECT_DOUBLE_EQ(ray_box({-3, -3, -3}, unit({1, 1, 1}), c, h), 2 * std::sqrt(3.0));
  EXPECT_EQ(ray_box({-5, 2, 0}, {1, 0, 0}, c, h), -1);  // parallel, outside the y slab
  EXPECT_DOUBLE_EQ(ray_box({-5, 1, 0}, {1, 0, 0}, c, h), 4);  // along a face
  EXPECT_EQ(ray_box({0.5, 0, 0}, {0, 1, 0}, c, h), 0);   // inside
  EXPECT_EQ(ray_box({-5, 0, 0}, {-1, 0, 0}, c, h), -1);  // behind
  EXPECT_DOUBLE_EQ(ray_box({4, 5, 6}, {0, 0, -1}, {4, 5, 0}, {1, 2, 3}), 3);
}

// First t in [0, limit] where `inside` holds: scan, then bisect; -1 if none.
double scan(const std::function<bool(ir::Vec3)>& inside, ir::Vec3 o, ir::Vec3 d, double limit) {
  const double step = 1e-3;
  if (inside(o)) return 0;
  for (double t = step; t <= limit; t += step) {
    if (!inside(o + t * d)) continue;
    double lo = t - step, hi = t;
    for (int i = 0; i < 60; ++i) {
      double mid = (lo + hi) / 2;
      if (inside(o + mid * d)) hi = mid;
      else lo = mid;
    }
    return hi;
  }
  return -1;
}

// Random rays from a shell around each solid towards points near it, so about
// half hit. A ray that only clips a solid by less than the scan step could
// disagree; the seeds below have none.
template <class Analytic>
void expect_scan_agrees(const std::function<bool(ir::Vec3)>& inside, Analytic analytic) {
  const double limit = 10;
  std::vector<ir::Vec3> origins = random_directions(150, 21), targets = random_points(150, 1.5, 22);
  int hits = 0;
  for (std::size_t i = 0; i < origins.size(); ++i) {
    ir::Vec3 o = 4 * origins[i], d = unit(targets[i] - o);
    double want = scan(inside, o, d, limit);
    double got = analytic(o, d);
    if (want < 0) {
      EXPECT_TRUE(got == -1 || got > limit) << "ray " << i << ": " << got;
    } else {
      EXPECT_NEAR(got, want, 1e-9) << "ray " << i;
      ++hits;
    }
  }
  EXPECT_GT(hits, 20);
  EXPECT_LT(hits, 150);
}

TEST(Analytic, AgreesWithBruteForceScan) {
  const ir::Vec3 c{0.2, -0.1, 0.3}, h{0.8, 0.5, 1.1}, n = unit({0.3, 1, -0.2});
  {
    SCOPED_TRACE("sphere");
    expect_scan_agrees([&](ir::Vec3 p) { return norm(p - c) <= 1.1; },
                       [&](ir::Vec3 o, ir::Vec3 d) { return ray_sphere(o, d, c, 1.1); });
  }
  {
    SCOPED_TRACE("box");
    expect_scan_agrees([&](ir::Vec3 p) { return box_distance(p - c, h) <= 0; },
                       [&](ir::Vec3 o, ir::Vec3 d) { return ray_box(o, d, c, h); });
  }
  {
    SCOPED_TRACE("half-space");
    expect_scan_agrees([&](ir::Vec3 p) { return dot(p, n) <= 0.4; },
                       [&](ir::Vec3 o, ir::Vec3 d) { return ray_half_space(o, d, n, 0.4); });
  }
}

}  // namespace
}  // namespace sdfc::reference
