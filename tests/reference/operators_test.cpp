// Every operator, alteration and distortion of the reference evaluator against
// values computed independently here (closed forms, brute force).
#include <cmath>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "analysis/lipschitz.h"
#include "evaluator.h"
#include "scenes.h"

namespace sdfc::reference {
namespace {

using testing::scene;

double len(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }

std::vector<ir::Vec3> samples(int n, double extent, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-extent, extent);
  std::vector<ir::Vec3> out;
  for (int i = 0; i < n; ++i) out.push_back({u(rng), u(rng), u(rng)});
  return out;
}

TEST(Operators, SmoothUnionIsQuilezPolynomialAndBoundedByMin) {
  ir::Module m = scene("sphere { position -0.8 0 0 }\nsphere { position 0.8 0 0; blend smooth 0.5 }");
  for (const ir::Vec3& p : samples(300, 3)) {
    double a = len(p.x + 0.8, p.y, p.z) - 1, b = len(p.x - 0.8, p.y, p.z) - 1, k = 0.5;
    double h = std::clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
    double expected = b * (1 - h) + a * h - k * h * (1 - h);
    EXPECT_NEAR(distance(m, p), expected, 1e-12);
    EXPECT_LE(distance(m, p), std::min(a, b) + 1e-12);
    EXPECT_GE(distance(m, p), std::min(a, b) - k / 4 - 1e-12);
  }
}

TEST(Operators, SmoothIntersectAndSubtractAreTheDualForms) {
  ir::Module i = scene("sphere { position -0.5 0 0 }\nintersect sphere { position 0.5 0 0; blend smooth 0.4 }");
  ir::Module s = scene("sphere { position -0.5 0 0 }\nsubtract sphere { position 0.5 0 0; blend smooth 0.4 }");
  for (const ir::Vec3& p : samples(300, 3)) {
    double a = len(p.x + 0.5, p.y, p.z) - 1, b = len(p.x - 0.5, p.y, p.z) - 1, k = 0.4;
    auto smin = [k](double x, double y) {
      double h = std::clamp(0.5 + 0.5 * (y - x) / k, 0.0, 1.0);
      return y * (1 - h) + x * h - k * h * (1 - h);
    };
    EXPECT_NEAR(distance(i, p), -smin(-a, -b), 1e-12);
    EXPECT_NEAR(distance(s, p), -smin(-a, b), 1e-12);
    EXPECT_GE(distance(i, p), std::max(a, b) - 1e-12);
  }
}

TEST(Operators, ZeroBlendIsExactlyTheHardOperator) {
  const char* ops[] = {"union", "intersect", "subtract"};
  for (const char* op : ops) {
    std::string hard = std::string("sphere { }\n") + op + " box { position 0.7 0 0 }";
    std::string soft = std::string("sphere { }\n") + op + " box { position 0.7 0 0; blend smooth 0 }";
    ir::Module a = scene(hard), b = scene(soft);
    for (const ir::Vec3& p : samples(200, 2)) EXPECT_EQ(distance(a, p), distance(b, p)) << op;
  }
}

TEST(Operators, SmoothBlendMixesMaterialsWithTheDistanceWeight) {
  ir::Module m = scene(
      "material red { diffuse 1 0 0 }\nmaterial blue { diffuse 0 0 1 }\n"
      "sphere { position -1 0 0; material red }\nsphere { position 1 0 0; material blue; blend smooth 1 }");
  // On the mid plane both distances are equal: h = 1/2, an even mix.
  Sample mid = evaluate(m, {0, 0.3, 0.2});
  EXPECT_NEAR(mid.blended.diffuse.x, 0.5, 1e-12);
  EXPECT_NEAR(mid.blended.diffuse.z, 0.5, 1e-12);
  // Far to the left only red counts.
  Sample left = evaluate(m, {-2.5, 0, 0});
  EXPECT_EQ(left.blended.diffuse.x, 1.0);
  EXPECT_EQ(left.material, 0u);
}

TEST(Operators, ChamferAndStairsFollowHgSdf) {
  ir::Module c = scene("box { size 2 }\nbox { size 2; position 1.5 1.5 0; blend chamfer 0.3 }");
  ir::Module s = scene("box { size 2 }\nbox { size 2; position 1.5 1.5 0; blend stairs 0.4 3 }");
  auto box = [](double x, double y, double z) {
    double qx = std::abs(x) - 1, qy = std::abs(y) - 1, qz = std::abs(z) - 1;
    return len(std::max(qx, 0.0), std::max(qy, 0.0), std::max(qz, 0.0)) + std::min(std::max(qx, std::max(qy, qz)), 0.0);
  };
  for (const ir::Vec3& p : samples(300, 3)) {
    double a = box(p.x, p.y, p.z), b = box(p.x - 1.5, p.y - 1.5, p.z);
    EXPECT_NEAR(distance(c, p), std::min(std::min(a, b), (a - 0.3 + b) * std::sqrt(0.5)), 1e-12);
    double r = 0.4, n = 3, st = r / (n + 1), u = b - r;  // hg_sdf's n - 1 steps, with its n = 4
    double m = std::fmod(u - a + st, 2 * st);
    if (m < 0) m += 2 * st;
    EXPECT_NEAR(distance(s, p), std::min(std::min(a, b), 0.5 * (u + a + std::abs(m - st))), 1e-9);
  }
}

// Two half-spaces meeting at a right angle along the z axis: a = y (solid
// below y = 0), b = x (solid left of x = 0), so (a, b) is the point itself.
constexpr const char* kFloorAndWall = "plane { }\nplane { normal 1 0 0; ";

TEST(Operators, ColumnsOnlyAddNearTheSeamAndStandNOfThemAlongIt) {
  const double r = 1;
  for (int n = 1; n <= 6; ++n) {
    ir::Module m = scene(std::string(kFloorAndWall) + fmt::format("blend columns {} {} }}", r, n));
    for (const ir::Vec3& p : samples(300, 3)) {
      double d = distance(m, p), hard = std::min(p.x, p.y);
      EXPECT_LE(d, hard + 1e-12);
      if (p.x >= r || p.y >= r) { EXPECT_EQ(d, hard); }
    }
    // Along a line parallel to the seam's chamfer, at the columns' outer
    // edge, the empty stretches between solid ones are the gaps between the
    // n columns and the two faces: n + 1 of them (hg_sdf's n is ours + 1).
    double column = r * std::sqrt(2.0) / (n * 2 + std::sqrt(2.0));
    double sum = std::sqrt(2.0) * (0.9 * column - column * std::sqrt(2.0) + std::sqrt(0.5) * r);  // x + y on that line
    int gaps = 0;
    bool was_solid = true;
    for (int i = 0; i <= 6000; ++i) {
      double t = -3 + 6.0 * i / 6000;  // x - y
      bool solid = distance(m, {(sum + t) / 2, (sum - t) / 2, 0.3}) < 0;
      gaps += was_solid && !solid;
      was_solid = solid;
    }
    EXPECT_EQ(gaps, n + 1) << n << " columns";
  }
}

// The section of `blend stairs 1 N` across the seam of a floor and a wall,
// walked along x: the solid's top drops N times, N - 1 times from tread to
// tread and once from the last onto the floor. Counted, not computed.
TEST(Operators, StairsMakeNStepsAlongTheSeam) {
  for (int n = 1; n <= 6; ++n) {
    ir::Module m = scene(std::string(kFloorAndWall) + fmt::format("blend stairs 1 {} }}", n));
    auto top = [&](double x) {
      for (int j = 600; j > 0; --j)
        if (distance(m, {x, 1.5 * j / 600, 0}) < 0) return 1.5 * j / 600;
      return 0.0;
    };
    int drops = 0;
    double last = top(1.0 / 600);
    for (int i = 2; i < 600; ++i) {
      double t = top(i / 600.0);
      drops += last - t > 0.25 / (n + 1);
      last = t;
    }
    EXPECT_EQ(drops, n) << n << " steps";
  }
}

// A groove 0.3 deep and 0.4 wide where the wall's surface (x = 0) crosses the
// floor: empty inside |x| < 0.2, -0.3 < y < 0; the floor elsewhere.
TEST(Operators, GrooveCutsItsDepthAndWidthIntoTheFirstShape) {
  ir::Module m = scene("plane { }\nsubtract plane { normal 1 0 0; blend groove 0.3 0.4 }");
  for (double x : {-0.15, 0.0, 0.1, 0.19}) {
    EXPECT_GT(distance(m, {x, -0.01, 0.5}), 0) << x;  // in the groove
    EXPECT_GT(distance(m, {x, -0.29, 0.5}), 0) << x;
    EXPECT_LT(distance(m, {x, -0.31, 0.5}), 0) << x;  // below its bottom
  }
  for (double x : {-0.5, 0.35, 2.0}) EXPECT_NEAR(distance(m, {x, -0.1, 0}), -0.1, 1e-12) << x;  // beside it: the floor
  for (const ir::Vec3& p : samples(300, 3)) {
    EXPECT_GE(distance(m, p), p.y - 1e-12);  // only removes from the floor
    if (std::abs(p.x) >= 0.2 + std::abs(p.y)) { EXPECT_EQ(distance(m, p), p.y); }  // farther from the groove than the floor
  }
  EXPECT_EQ(m.node(m.root).op, ir::Op::GrooveSubtract);
}

// A tongue 0.3 high and 0.4 wide on the floor along x = 0.
TEST(Operators, TongueAddsItsHeightAndWidthToTheFirstShape) {
  ir::Module m = scene("plane { }\nplane { normal 1 0 0; blend tongue 0.3 0.4 }");
  for (double x : {-0.15, 0.0, 0.1, 0.19}) {
    EXPECT_LT(distance(m, {x, 0.01, 0.5}), 0) << x;  // in the tongue
    EXPECT_LT(distance(m, {x, 0.29, 0.5}), 0) << x;
    EXPECT_GT(distance(m, {x, 0.31, 0.5}), 0) << x;  // above it
  }
  for (double x : {-0.5, 0.35, 2.0}) EXPECT_NEAR(distance(m, {x, 0.1, 0}), 0.1, 1e-12) << x;
  for (const ir::Vec3& p : samples(300, 3)) {
    EXPECT_LE(distance(m, p), p.y + 1e-12);  // only adds to the floor
    if (std::abs(p.x) >= 0.2 + std::abs(p.y)) { EXPECT_EQ(distance(m, p), p.y); }  // farther from the tongue than the floor
  }
  EXPECT_EQ(m.node(m.root).op, ir::Op::TongueUnion);
}

TEST(Alterations, ElongatedSphereIsACapsule) {
  ir::Module m = scene("sphere { radius 0.5; elongate 0 1 0 }");
  for (const ir::Vec3& p : samples(300, 3)) {
    double y = std::clamp(p.y, -1.0, 1.0);
    EXPECT_NEAR(distance(m, p), len(p.x, p.y - y, p.z) - 0.5, 1e-12);
  }
}

TEST(Alterations, RoundAndNestedOnion) {
  ir::Module rounded = scene("sphere { radius 1; round 0.25 }");
  ir::Module onion = scene("sphere { radius 1; onion 0.2 0.05 }");
  for (const ir::Vec3& p : samples(300, 3)) {
    double s = len(p.x, p.y, p.z) - 1;
    EXPECT_NEAR(distance(rounded, p), s - 0.25, 1e-12);
    EXPECT_NEAR(distance(onion, p), std::abs(std::abs(s) - 0.2) - 0.05, 1e-12);
  }
}

TEST(Distortions, DisplacementAddsTheSinePattern) {
  ir::Module m = scene("sphere { displace 0.1 4 }");
  for (const ir::Vec3& p : samples(300, 2))
    EXPECT_NEAR(distance(m, p), len(p.x, p.y, p.z) - 1 + 0.1 * std::sin(4 * p.x) * std::sin(4 * p.y) * std::sin(4 * p.z), 1e-12);
}

// Twist and bend use the distance to the child's bounding sphere (radius r)
// beyond twice that radius, where their stretch would be unbounded.
double guarded(const ir::Vec3& p, double r, double field) {
  double outside = len(p.x, p.y, p.z) - r;
  return outside > r ? outside : field;
}

TEST(Distortions, TwistRotatesEachSliceByRateTimesHeight) {
  ir::Module m = scene("box { size 2 0.2 0.2; twist 90 }");  // 90 degrees per unit of y
  for (const ir::Vec3& p : samples(300, 2)) {
    double a = M_PI / 2 * p.y;
    double x = std::cos(a) * p.x - std::sin(a) * p.z, z = std::sin(a) * p.x + std::cos(a) * p.z;
    double qx = std::abs(x) - 1, qy = std::abs(p.y) - 0.1, qz = std::abs(z) - 0.1;
    double box = len(std::max(qx, 0.0), std::max(qy, 0.0), std::max(qz, 0.0)) + std::min(std::max(qx, std::max(qy, qz)), 0.0);
    EXPECT_NEAR(distance(m, p), guarded(p, len(1, 0.1, 0.1), box), 1e-12);
  }
  // A sphere on the axis is unchanged by any twist.
  ir::Module twisted = scene("sphere { twist 300 z }"), plain = scene("sphere { }");
  for (const ir::Vec3& p : samples(100, 2)) EXPECT_NEAR(distance(twisted, p), distance(plain, p), 1e-12);
}

// Each slice of a twisted object, at c along the axis, is the object turned
// by DEG * c with `rotate` (ir/affine's matrices, not the evaluator's rotate2):
// the same field there, on every axis.
TEST(Distortions, TwistTurnsEachSliceAsRotateTurnsAboutTheSameAxis) {
  const char* axes = "xyz";
  for (int axis = 0; axis < 3; ++axis)
    for (double c : {-0.6, 0.3, 0.8}) {
      ir::Module twisted = scene(fmt::format("box {{ size 0.4 1.2 2; twist 40 {} }}", axes[axis]));
      double deg[3] = {0, 0, 0};
      deg[axis] = 40 * c;
      ir::Module rotated = scene(fmt::format("box {{ size 0.4 1.2 2; rotate {} {} {} }}", deg[0], deg[1], deg[2]));
      for (ir::Vec3 p : samples(100, 1)) {  // inside the distortion guard (2 x 1.18 from the origin)
        (axis == 0 ? p.x : axis == 1 ? p.y : p.z) = c;
        EXPECT_NEAR(distance(twisted, p), distance(rotated, p), 1e-12) << "twist about " << axes[axis] << " at " << c;
      }
    }
}

// A bar along x with a positive bend curves up: both ends above y = 0.
TEST(Distortions, PositiveBendCurvesABarUp) {
  ir::Module m = scene("box { size 3 0.2 0.2; bend 60 }");
  for (double x : {-0.9, 0.9}) {
    EXPECT_LT(distance(m, {x, 1.13, 0}), 0) << x;  // the solid there spans y in (1.07, 1.2)
    EXPECT_GT(distance(m, {x, -1.13, 0}), 0) << x;
    EXPECT_GT(distance(m, {x, 0, 0}), 0) << x;
  }
  EXPECT_LT(distance(m, {0, 0, 0}), 0);
}

TEST(Distortions, BendRotatesTheXyPlaneByRateTimesX) {
  ir::Module m = scene("box { size 4 0.2 0.2; bend 30 }");
  for (const ir::Vec3& p : samples(300, 2)) {
    double a = M_PI / 6 * p.x;  // the point turned back by a: the slice turned by +a
    double x = std::cos(a) * p.x + std::sin(a) * p.y, y = -std::sin(a) * p.x + std::cos(a) * p.y;
    double qx = std::abs(x) - 2, qy = std::abs(y) - 0.1, qz = std::abs(p.z) - 0.1;
    double box = len(std::max(qx, 0.0), std::max(qy, 0.0), std::max(qz, 0.0)) + std::min(std::max(qx, std::max(qy, qz)), 0.0);
    EXPECT_NEAR(distance(m, p), guarded(p, len(2, 0.1, 0.1), box), 1e-12);
  }
}

TEST(Repetition, InfiniteRepetitionIsTheNearestCopy) {
  ir::Module m = scene("sphere { radius 0.5; repeat 2 0 3 }");
  for (const ir::Vec3& p : samples(300, 10)) {
    double best = 1e9;
    for (int i = -8; i <= 8; ++i)
      for (int j = -8; j <= 8; ++j) best = std::min(best, len(p.x - 2 * i, p.y, p.z - 3 * j) - 0.5);
    EXPECT_NEAR(distance(m, p), best, 1e-9);
  }
}

TEST(Repetition, SeedFormulaInItsCorrectedForm) {
  // mod(p + c/2, c) - c/2 with GLSL's mod, at cell centres, edges and negatives.
  ir::Module m = scene("sphere { radius 0.1; repeat 4 0 0 }");
  for (double x : {-9.0, -6.0, -2.0, -1.9, 0.0, 1.0, 2.0, 5.5, 7.9}) {
    double q = std::fmod(x + 2, 4.0);
    if (q < 0) q += 4;
    q -= 2;
    EXPECT_NEAR(distance(m, {x, 0.3, 0}), len(q, 0.3, 0) - 0.1, 1e-12) << x;
  }
}

TEST(Repetition, LimitedRepetitionMakesCountCopies) {
  ir::Module m = scene("sphere { radius 0.3; repeat 1 0 0; repeat_count 4 0 0 }");  // copies at -1.5, -0.5, 0.5, 1.5
  for (const ir::Vec3& p : samples(300, 4)) {
    double best = 1e9;
    for (double c : {-1.5, -0.5, 0.5, 1.5}) best = std::min(best, len(p.x - c, p.y, p.z) - 0.3);
    EXPECT_NEAR(distance(m, p), best, 1e-12);
  }
}

TEST(Repetition, MirrorReflectsAcrossTheChosenAxes) {
  ir::Module m = scene("group { mirror x z\n sphere { radius 0.5; position 1 0 2 } }");
  for (const ir::Vec3& p : samples(300, 4)) {
    double best = 1e9;
    for (double sx : {-1.0, 1.0})
      for (double sz : {-1.0, 1.0}) best = std::min(best, len(p.x - sx, p.y, p.z - 2 * sz) - 0.5);
    EXPECT_NEAR(distance(m, p), best, 1e-12);
  }
}

// The copies of polar repetition written out here: sector k's copy is the
// object turned by k·360°/N, from the plane's first axis towards its second.
ir::Vec3 turned(const ir::Vec3& p, int axis, double degrees) {
  double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a);
  if (axis == 0) return {p.x, c * p.y - s * p.z, s * p.y + c * p.z};
  if (axis == 1) return {c * p.x - s * p.z, p.y, s * p.x + c * p.z};
  return {c * p.x - s * p.y, s * p.x + c * p.y, p.z};
}

TEST(Repetition, PolarRepetitionIsTheNearestOfTheCopiesWrittenOut) {
  struct Case { const char* source; ir::Vec3 centre; double radius; int axis, count; };
  const Case cases[] = {
      {"sphere { radius 0.5; position 2 0 0; repeat_polar 4 y }", {2, 0, 0}, 0.5, 1, 4},
      {"sphere { radius 0.5; position 2 0.3 0; repeat_polar 6 }", {2, 0.3, 0}, 0.5, 1, 6},
      {"sphere { radius 0.4; position 0.2 1.5 0; repeat_polar 5 x }", {0.2, 1.5, 0}, 0.4, 0, 5},
      {"sphere { radius 0.3; position 1 0 -0.4; repeat_polar 7 z }", {1, 0, -0.4}, 0.3, 2, 7},
  };
  for (const Case& c : cases) {
    ir::Module m = scene(c.source);
    std::vector<ir::Vec3> copies;
    for (int k = 0; k < c.count; ++k) copies.push_back(turned(c.centre, c.axis, k * 360.0 / c.count));
    // Centred copies: each sector's own copy is the nearest, so the field is
    // exact, and its gradient points away from that copy's centre.
    for (const ir::Vec3& p : samples(400, 3)) {
      double best = 1e9;
      ir::Vec3 nearest;
      for (const ir::Vec3& q : copies)
        if (double d = len(p.x - q.x, p.y - q.y, p.z - q.z); d < best) best = d, nearest = q;
      Sample s = evaluate(m, p);
      EXPECT_NEAR(s.distance, best - c.radius, 1e-12) << c.source;
      EXPECT_NEAR(s.gradient.x, (p.x - nearest.x) / best, 1e-9) << c.source;
      EXPECT_NEAR(s.gradient.y, (p.y - nearest.y) / best, 1e-9) << c.source;
      EXPECT_NEAR(s.gradient.z, (p.z - nearest.z) / best, 1e-9) << c.source;
    }
  }
}

// Off-centre in its sector, the copy shows which way the sectors turn: copy k
// is the object turned by +k·72° (y: from +x towards +z), not by -k·72°.
TEST(Repetition, PolarRepetitionTurnsFromTheFirstAxisTowardsTheSecond) {
  ir::Module m = scene("sphere { radius 0.2; position 2 0 0.5; repeat_polar 5 }");
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(distance(m, turned({2, 0, 0.5}, 1, k * 72.0)), -0.2, 1e-12) << k;
    EXPECT_GT(distance(m, turned({2, 0, -0.5}, 1, k * 72.0)), 0.5) << k;
  }
}

// atan2 at the axis: the field there and along the whole axis is finite, the
// distance to the copies (all equally far).
TEST(Repetition, PolarRepetitionIsFiniteOnItsAxis) {
  ir::Module m = scene("sphere { radius 0.5; position 2 0 0; repeat_polar 6 }");
  for (double y : {0.0, -1.0, 3.5}) {
    Sample s = evaluate(m, {0, y, 0});
    EXPECT_NEAR(s.distance, len(2, y, 0) - 0.5, 1e-12) << y;
    EXPECT_TRUE(std::isfinite(s.gradient.x) && std::isfinite(s.gradient.y) && std::isfinite(s.gradient.z)) << y;
  }
}

TEST(Scale, NonUniformScaleIsAConservativeBound) {
  ir::Module m = scene("sphere { scale 2 1 0.5 }");  // an ellipsoid with radii 2, 1, 0.5
  // True distance to the ellipsoid by dense sampling of its surface.
  std::vector<ir::Vec3> surface;
  for (int i = 0; i <= 120; ++i)
    for (int j = 0; j < 240; ++j) {
      double th = M_PI * i / 120, ph = 2 * M_PI * j / 240;
      surface.push_back({2 * std::sin(th) * std::cos(ph), std::cos(th), 0.5 * std::sin(th) * std::sin(ph)});
    }
  for (const ir::Vec3& p : samples(60, 4)) {
    double inside = (p.x / 2) * (p.x / 2) + p.y * p.y + (p.z / 0.5) * (p.z / 0.5) < 1;
    double d = distance(m, p);
    EXPECT_EQ(d < 0, static_cast<bool>(inside));
    if (inside) continue;
    double truth = 1e9;
    for (const ir::Vec3& s : surface) truth = std::min(truth, len(p.x - s.x, p.y - s.y, p.z - s.z));
    EXPECT_LE(d, truth + 0.02);  // sampling error of the surface grid
    EXPECT_GT(d, 0);
  }
}

// The Lipschitz analysis's bound holds: the exact gradient never exceeds it.
TEST(Lipschitz, SampledGradientsStayWithinTheComputedBound) {
  const char* scenes[] = {
      "box { size 0.8 2.2 0.8; twist 70 }",
      "box { size 3 0.3 0.3; bend 40 }",
      "sphere { displace 0.1 9 }",
      "box { size 1 }\nbox { size 1; position 0.8 0.8 0; blend chamfer 0.3 }",
      "sphere { scale 3 1 0.5 }",
      "torus { twist 120 x }",
  };
  for (const char* text : scenes) {
    ir::Module m = scene(text);
    double bound = analysis::lipschitz_bounds(m).bound[m.root.index];
    double worst = 0;
    for (const ir::Vec3& p : samples(4000, 2.5)) {
      Sample s = evaluate(m, p);
      worst = std::max(worst, len(s.gradient.x, s.gradient.y, s.gradient.z));
    }
    EXPECT_LE(worst, bound * (1 + 1e-9)) << text;
    EXPECT_GT(worst, 0.5) << text;
  }
}

}  // namespace
}  // namespace sdfc::reference
