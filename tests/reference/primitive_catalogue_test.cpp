// Every bounded primitive's reference formula against brute force. Each case is
// a scene (so the DSL's conversions are under test too) and the plainest
// description of the solid there is: a point-membership test written from the
// DSL's own parameters. The ground-truth distance is the distance to the
// nearest of dense surface samples found from that test alone. Then:
//   exact primitives: the distance equals the ground truth, sign included;
//   bounds: 0 < d <= the distance outside, -distance <= d < 0 inside;
//   all: |Dual gradient| <= the claimed Lipschitz constant (= 1 where exact
//     and smooth), the gradient equals central differences away from creases,
//     and the claimed bounding radius encloses the shape (and is tight).
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "evaluator.h"
#include "ir/node_fields.h"
#include "ir/primitives.h"
#include "scenes.h"

namespace sdfc::reference {
namespace {

using namespace testing;

// Grid spacing of the surface search. Samples lie on the surface (to kOnSurface);
// every surface point is within a grid cell's diagonal (√3 step) of one where
// the surface crosses that cell's edges, so the sampled distance is at most that
// far above the true one; 2 steps of tolerance cover it.
constexpr double kStep = 0.01;
constexpr double kTolerance = 2 * kStep;
constexpr double kOnSurface = 1e-9;  // how far off the surface a bisected sample may be

struct Case {
  std::string name;
  std::string source;  // one primitive
  ir::Vec3 extent;     // half extents of an origin-centred box holding the shape (the search grid)
  std::function<bool(ir::Vec3)> inside;  // the closed solid
};

std::ostream& operator<<(std::ostream& os, const Case& c) { return os << c.source; }

double hypot2(double a, double b) { return std::sqrt(a * a + b * b); }
double radial(ir::Vec3 p) { return hypot2(p.x, p.z); }
double to_segment_y(ir::Vec3 p, double half_length) {  // distance to the segment |y| <= half_length of the y axis
  return norm({p.x, std::max(std::abs(p.y) - half_length, 0.0), p.z});
}
// Inside the convex polygon whose edges have outward normals at `degrees` (in the XZ plane), `apothem` from the centre.
bool in_regular_polygon(ir::Vec3 p, std::initializer_list<double> degrees, double apothem) {
  for (double d : degrees) {
    double a = d * std::numbers::pi / 180;
    if (p.x * std::cos(a) + p.z * std::sin(a) > apothem) return false;
  }
  return true;
}
double lerp(double a, double b, double t) { return a + (b - a) * t; }

// A round cone is two spheres and the frustum of the cone tangent to both,
// between the circles where it touches them.
std::function<bool(ir::Vec3)> round_cone_solid(double height, double r1, double r2) {
  double y1 = -height / 2 + r1, y2 = height / 2 - r2;
  double sin_a = (r1 - r2) / (y2 - y1), cos_a = std::sqrt(1 - sin_a * sin_a);
  double t1 = y1 + r1 * sin_a, t2 = y2 + r2 * sin_a;  // heights of the tangent circles
  return [=](ir::Vec3 p) {
    double rho = radial(p);
    if (norm(p - ir::Vec3{0, y1, 0}) <= r1 || norm(p - ir::Vec3{0, y2, 0}) <= r2) return true;
    return p.y >= t1 && p.y <= t2 && rho <= lerp(r1 * cos_a, r2 * cos_a, (p.y - t1) / (t2 - t1));
  };
}

// An arc of the ring in the XZ plane, symmetric about +z: the torus where the
// azimuth is within the arc, and a ball at each end.
std::function<bool(ir::Vec3)> capped_torus_solid(double ring, double tube, double angle_degrees) {
  double half = angle_degrees / 2 * std::numbers::pi / 180;
  return [=](ir::Vec3 p) {
    bool in_torus = hypot2(radial(p) - ring, p.y) <= tube;
    if (in_torus && std::abs(std::atan2(p.x, p.z)) <= half) return true;
    for (double side : {-1.0, 1.0})
      if (norm(p - ir::Vec3{side * ring * std::sin(half), 0, ring * std::cos(half)}) <= tube) return true;
    return false;
  };
}

std::vector<Case> cases() {
  const double s3 = std::sqrt(3.0);
  return {
      {"sphere", "sphere { radius 0.7 }", {0.8, 0.8, 0.8}, [](ir::Vec3 p) { return norm(p) <= 0.7; }},
      {"box", "box { size 1.2 0.8 1 }", {0.7, 0.5, 0.6},
       [](ir::Vec3 p) { return std::abs(p.x) <= 0.6 && std::abs(p.y) <= 0.4 && std::abs(p.z) <= 0.5; }},
      {"round_box", "round_box { size 1.2 0.8 1; rounding 0.15 }", {0.7, 0.5, 0.6},
       [](ir::Vec3 p) { return box_distance(p, {0.45, 0.25, 0.35}) <= 0.15; }},
      // In the box, and within the bars' thickness of the outer faces on at least two axes.
      {"box_frame", "box_frame { size 1.2 0.8 1; thickness 0.12 }", {0.7, 0.5, 0.6},
       [](ir::Vec3 p) {
         const double c[3] = {std::abs(p.x), std::abs(p.y), std::abs(p.z)}, h[3] = {0.6, 0.4, 0.5};
         int near_face = 0;
         for (int i = 0; i < 3; ++i) {
           if (c[i] > h[i]) return false;
           near_face += c[i] >= h[i] - 0.12;
         }
         return near_face >= 2;
       }},
      {"torus", "torus { radius 0.6; tube 0.2 }", {0.9, 0.3, 0.9},
       [](ir::Vec3 p) { return hypot2(radial(p) - 0.6, p.y) <= 0.2; }},
      {"capped_torus_wide", "capped_torus { radius 0.6; tube 0.15; angle 240 }", {0.85, 0.25, 0.85},
       capped_torus_solid(0.6, 0.15, 240)},
      {"capped_torus_narrow", "capped_torus { radius 0.6; tube 0.15; angle 100 }", {0.85, 0.25, 0.85},
       capped_torus_solid(0.6, 0.15, 100)},
      {"link", "link { length 0.6; radius 0.35; tube 0.1 }", {0.55, 0.85, 0.2},
       [](ir::Vec3 p) { return hypot2(hypot2(p.x, std::max(std::abs(p.y) - 0.3, 0.0)) - 0.35, p.z) <= 0.1; }},
      // Unbounded: the grid cuts it at |y| = 0.8, and the test points stay within |y| <= 0.3.
      {"infinite_cylinder", "infinite_cylinder { radius 0.5 }", {0.6, 0.8, 0.6}, [](ir::Vec3 p) { return radial(p) <= 0.5; }},
      {"cylinder", "cylinder { radius 0.5; height 1.2 }", {0.6, 0.7, 0.6},
       [](ir::Vec3 p) { return radial(p) <= 0.5 && std::abs(p.y) <= 0.6; }},
      // The core cylinder (radius 0.35, height 0.9) grown by the rounding.
      {"rounded_cylinder", "rounded_cylinder { radius 0.5; height 1.2; rounding 0.15 }", {0.6, 0.7, 0.6},
       [](ir::Vec3 p) { return hypot2(std::max(radial(p) - 0.35, 0.0), std::max(std::abs(p.y) - 0.45, 0.0)) <= 0.15; }},
      {"rounded_cylinder_capsule_like", "rounded_cylinder { radius 0.4; height 1; rounding 0.4 }", {0.5, 0.6, 0.5},
       [](ir::Vec3 p) { return to_segment_y(p, 0.1) <= 0.4; }},
      {"cone", "cone { radius 0.5; height 1.1 }", {0.6, 1.2, 0.6},  // base at y = 0, apex at y = 1.1
       [](ir::Vec3 p) { return p.y >= 0 && p.y <= 1.1 && radial(p) <= 0.5 * (1 - p.y / 1.1); }},
      {"capped_cone", "capped_cone { height 1; bottom_radius 0.5; top_radius 0.2 }", {0.6, 0.6, 0.6},
       [](ir::Vec3 p) { return std::abs(p.y) <= 0.5 && radial(p) <= lerp(0.5, 0.2, p.y + 0.5); }},
      {"capped_cone_upside_down", "capped_cone { height 0.8; bottom_radius 0; top_radius 0.5 }", {0.6, 0.5, 0.6},
       [](ir::Vec3 p) { return std::abs(p.y) <= 0.4 && radial(p) <= lerp(0, 0.5, (p.y + 0.4) / 0.8); }},
      {"round_cone", "round_cone { height 1.2; bottom_radius 0.35; top_radius 0.15 }", {0.45, 0.7, 0.45},
       round_cone_solid(1.2, 0.35, 0.15)},
      {"round_cone_upside_down", "round_cone { height 1; bottom_radius 0.1; top_radius 0.3 }", {0.4, 0.6, 0.4},
       round_cone_solid(1, 0.1, 0.3)},
      // Corners on ±x: the sides' normals are at 30° + k 60°, the apothem √3/2 of the corner radius.
      {"hex_prism", "hex_prism { radius 0.5; height 0.9 }", {0.6, 0.55, 0.55},
       [=](ir::Vec3 p) { return std::abs(p.y) <= 0.45 && in_regular_polygon(p, {30, 90, 150, 210, 270, 330}, 0.5 * s3 / 2); }},
      // A corner on +z: the sides' normals are at 30°, 150° and 270° (-z), the apothem half the corner radius.
      {"tri_prism", "tri_prism { radius 0.55; height 0.9 }", {0.55, 0.55, 0.65},
       [](ir::Vec3 p) { return std::abs(p.y) <= 0.45 && in_regular_polygon(p, {30, 150, 270}, 0.275); }},
      {"capsule", "capsule { radius 0.3; height 1.2 }", {0.4, 0.7, 0.4}, [](ir::Vec3 p) { return to_segment_y(p, 0.3) <= 0.3; }},
      {"ellipsoid", "ellipsoid { size 1.2 0.5 0.8 }", {0.7, 0.35, 0.5},
       [](ir::Vec3 p) { return std::pow(p.x / 0.6, 2) + std::pow(p.y / 0.25, 2) + std::pow(p.z / 0.4, 2) <= 1; }},
      {"ellipsoid_elongated", "ellipsoid { size 1.6 0.2 0.6 }", {0.9, 0.2, 0.4},
       [](ir::Vec3 p) { return std::pow(p.x / 0.8, 2) + std::pow(p.y / 0.1, 2) + std::pow(p.z / 0.3, 2) <= 1; }},
      {"octahedron", "octahedron { size 1.2 }", {0.7, 0.7, 0.7},
       [](ir::Vec3 p) { return std::abs(p.x) + std::abs(p.y) + std::abs(p.z) <= 0.6; }},
      {"pyramid", "pyramid { size 0.9; height 1 }", {0.55, 1.1, 0.55},  // base at y = 0, apex at y = 1
       [](ir::Vec3 p) { return p.y >= 0 && p.y <= 1 && std::max(std::abs(p.x), std::abs(p.z)) <= 0.45 * (1 - p.y); }},
  };
}

// Points on the surface: wherever `inside` changes along a grid edge, bisected.
std::vector<ir::Vec3> surface_samples(const Case& c) {
  const int n[3] = {static_cast<int>(std::ceil(2 * c.extent.x / kStep)), static_cast<int>(std::ceil(2 * c.extent.y / kStep)),
                    static_cast<int>(std::ceil(2 * c.extent.z / kStep))};
  auto node = [&](int i, int j, int k) { return ir::Vec3{-c.extent.x + i * kStep, -c.extent.y + j * kStep, -c.extent.z + k * kStep}; };
  auto index = [&](int i, int j, int k) { return (static_cast<std::size_t>(i) * (n[1] + 1) + j) * (n[2] + 1) + k; };
  std::vector<char> in((n[0] + 1) * static_cast<std::size_t>(n[1] + 1) * (n[2] + 1));
  for (int i = 0; i <= n[0]; ++i)
    for (int j = 0; j <= n[1]; ++j)
      for (int k = 0; k <= n[2]; ++k) in[index(i, j, k)] = c.inside(node(i, j, k));
  std::vector<ir::Vec3> out;
  auto bisect = [&](ir::Vec3 a, ir::Vec3 b) {  // a inside, b outside
    for (int i = 0; i < 30; ++i) {
      ir::Vec3 m = 0.5 * (a + b);
      (c.inside(m) ? a : b) = m;
    }
    out.push_back(0.5 * (a + b));
  };
  for (int i = 0; i <= n[0]; ++i)
    for (int j = 0; j <= n[1]; ++j)
      for (int k = 0; k <= n[2]; ++k) {
        const int next[3][3] = {{i + 1, j, k}, {i, j + 1, k}, {i, j, k + 1}};
        for (const auto& q : next) {
          if (q[0] > n[0] || q[1] > n[1] || q[2] > n[2]) continue;
          bool a = in[index(i, j, k)], b = in[index(q[0], q[1], q[2])];
          if (a == b) continue;
          ir::Vec3 pa = node(i, j, k), pb = node(q[0], q[1], q[2]);
          a ? bisect(pa, pb) : bisect(pb, pa);
        }
      }
  return out;
}

double nearest(const std::vector<ir::Vec3>& samples, ir::Vec3 p) {
  double best = INFINITY;
  for (const ir::Vec3& s : samples) {
    ir::Vec3 d = p - s;
    best = std::min(best, dot(d, d));
  }
  return std::sqrt(best);
}

// No crease crosses the segments p ± 1e-4 u: the one-sided slopes along each u agree.
bool crease_free(const ir::Module& m, ir::Vec3 p, const std::vector<ir::Vec3>& directions) {
  const double h = 1e-4, d = distance(m, p);
  for (const ir::Vec3& u : directions) {
    double forward = (distance(m, p + h * u) - d) / h, backward = (d - distance(m, p - h * u)) / h;
    if (std::abs(forward - backward) > 1e-3) return false;
  }
  return true;
}

class Catalogue : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    const Case& c = GetParam();
    module = scene(c.source);
    node = module.node(module.root);
    ASSERT_TRUE(ir::is_primitive(node.op)) << "the scene should be the bare primitive";
    facts = ir::primitive_facts(node.op);
    surface = surface_samples(c);
    ASSERT_GT(surface.size(), 1000u);
    // Random points around the shape, and points near its surface (its edges and corners included).
    bool unbounded = !std::isfinite(facts.bounding_radius(node));
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1, 1), offset(0, 0.15);
    for (int i = 0; i < 300; ++i) {
      ir::Vec3 p{1.5 * c.extent.x * u(rng), 1.5 * c.extent.y * u(rng), 1.5 * c.extent.z * u(rng)};
      if (unbounded) p.y = 0.3 * u(rng);
      points.push_back(p);
    }
    // The centre and the axes, where lengths vanish and formulas divide (NaN would fail every check).
    for (double f : {0.0, 0.25, -0.5, 0.9, 1.2}) {
      points.push_back({f * c.extent.x, 0, 0});
      points.push_back({0, unbounded ? 0.3 * f : f * c.extent.y, 0});
      points.push_back({0, 0, f * c.extent.z});
    }
    std::vector<ir::Vec3> directions = random_directions(300, 9);
    for (std::size_t i = 0; i < directions.size(); ++i) {
      ir::Vec3 p = surface[(i * 7919) % surface.size()] + offset(rng) * directions[i];
      if (!unbounded || std::abs(p.y) <= 0.3) points.push_back(p);
    }
  }

  // Signed ground truth: negative inside.
  double truth(ir::Vec3 p) const { return GetParam().inside(p) ? -nearest(surface, p) : nearest(surface, p); }

  ir::Module module;
  ir::Node node;
  ir::PrimitiveFacts facts{};
  std::vector<ir::Vec3> surface, points;
};

TEST_P(Catalogue, DistanceAgainstBruteForce) {
  int outside = 0, inside = 0;
  for (const ir::Vec3& p : points) {
    double want = truth(p), got = distance(module, p);
    SCOPED_TRACE(::testing::Message() << "at " << p.x << " " << p.y << " " << p.z << ": got " << got << ", brute force " << want);
    ASSERT_NEAR(evaluate(module, p).distance, got, 1e-12) << "the Dual and double paths differ";
    if (facts.exact) {
      ASSERT_NEAR(got, want, kTolerance);
    } else if (want > 0) {
      ASSERT_LE(got, want + kOnSurface) << "a bound must not exceed the distance";
    } else {
      ASSERT_GE(got, want - kOnSurface) << "inside, a bound must not exceed the depth";
    }
    if (std::abs(want) > kTolerance) {
      (want > 0 ? outside : inside)++;
      ASSERT_EQ(got > 0, want > 0) << "wrong side";
      ASSERT_NE(got, 0);
    }
  }
  EXPECT_GT(outside, 100);
  EXPECT_GT(inside, 30);
}

TEST_P(Catalogue, GradientWithinLipschitzAndUnitWhereExact) {
  const std::vector<ir::Vec3> dirs = random_directions(3, 4);
  for (const ir::Vec3& p : points) {
    Sample at = evaluate(module, p);
    // Exactly on the surface the formulas built from unsigned distances (|q - nearest|) meet
    // length(0), whose gradient the Dual takes as 0; hits are never exactly there.
    if (at.distance == 0) continue;
    double g = norm(at.gradient);
    ASSERT_LE(g, facts.lipschitz * (1 + 1e-12)) << "at " << p.x << " " << p.y << " " << p.z;
    // Unit length needs a smooth point: at creases the gradient is one side's.
    if (facts.exact && crease_free(module, p, dirs)) {
      ASSERT_NEAR(g, 1, 1e-9) << "at " << p.x << " " << p.y << " " << p.z;
    }
  }
}

TEST_P(Catalogue, GradientMatchesCentralDifferencesAwayFromCreases) {
  const std::vector<ir::Vec3> dirs = random_directions(3, 3);
  int tested = 0;
  for (const ir::Vec3& p : points) {
    Sample at = evaluate(module, p);
    if (at.distance == 0) continue;  // as above
    if (!crease_free(module, p, dirs)) continue;
    ++tested;
    for (const ir::Vec3& u : dirs) {
      double e = 1e-6, central = (distance(module, p + e * u) - distance(module, p - e * u)) / (2 * e);
      ASSERT_NEAR(dot(at.gradient, u), central, 1e-6) << "at " << p.x << " " << p.y << " " << p.z;
    }
  }
  EXPECT_GT(tested, static_cast<int>(points.size() * 8 / 10)) << "the crease guard skipped too much";
}

TEST_P(Catalogue, BoundingRadiusEnclosesTheShapeTightly) {
  double radius = facts.bounding_radius(node);
  if (!std::isfinite(radius)) {
    EXPECT_EQ(node.op, ir::Op::InfiniteCylinder);
    return;
  }
  double farthest = 0;
  for (const ir::Vec3& s : surface) farthest = std::max(farthest, norm(s));
  EXPECT_LE(farthest, radius + 1e-9);
  EXPECT_GE(farthest, radius - 2 * kStep) << "the radius is larger than it need be";
  for (const ir::Vec3& u : random_directions(500, 6)) {
    ir::Vec3 p = radius * (1 + 1e-6) * u;
    ASSERT_FALSE(GetParam().inside(p)) << "at " << p.x << " " << p.y << " " << p.z;
    ASSERT_GT(distance(module, p), 0) << "at " << p.x << " " << p.y << " " << p.z;
  }
}

// The early-outs' premise (analysis::sphere_value_floors): outside the
// bounding sphere, value >= floor * (distance to the sphere), on rays out of
// the shape's edges and corners as well as at random, near and far. A floor
// below 1 must also be needed: somewhere the plain test would be wrong.
TEST_P(Catalogue, ValueFloorHoldsOutsideTheBoundingSphere) {
  const double radius = facts.bounding_radius(node);
  if (!std::isfinite(radius)) return;
  double worst = INFINITY;
  for (const ir::Vec3& u : random_directions(4000, 11))
    for (double out : {1.0001, 1.01, 1.2, 2.0, 5.0, 40.0}) {
      const ir::Vec3 p = radius * out * u;
      const double to_sphere = norm(p) - radius;
      const double got = distance(module, p);
      worst = std::min(worst, got / to_sphere);
      ASSERT_GE(got, facts.sphere_value_floor * to_sphere * (1 - 1e-9)) << "at " << p.x << " " << p.y << " " << p.z;
    }
  if (facts.sphere_value_floor < 1) {
    EXPECT_LT(worst, 1) << "a floor below 1 that no point needs";
  }
  EXPECT_GE(facts.sphere_value_floor, std::min(worst, 1.0) - 0.05) << "the floor is loose: it could be " << worst;
}

INSTANTIATE_TEST_SUITE_P(Primitives, Catalogue, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(CatalogueCoverage, EveryBoundedPrimitiveHasACase) {
  for (const ir::PrimitiveFacts& f : ir::all_primitive_facts()) {
    if (f.op == ir::Op::Plane) continue;  // unbounded and flat: primitive_test.cpp
    bool found = false;
    for (const Case& c : cases()) found = found || scene(c.source).node(scene(c.source).root).op == f.op;
    EXPECT_TRUE(found) << ir::op_name(f.op);
  }
}

// The IR carries derived constants (the round cone's side normal, the capped
// torus's sine and cosine); the reference recomputes or does not read some of
// them, so check them against their definitions here.
TEST(CatalogueDerivedParameters, AreConsistent) {
  ir::Node cone = [] {
    ir::Module m = scene("round_cone { height 1.2; bottom_radius 0.35; top_radius 0.15 }");
    return m.node(m.root);
  }();
  const double nx = cone.params[ir::at(ir::Op::RoundCone, "side_nx")], ny = cone.params[ir::at(ir::Op::RoundCone, "side_ny")];
  const double length = cone.params[ir::at(ir::Op::RoundCone, "length")];
  EXPECT_NEAR(nx * nx + ny * ny, 1, 1e-15);
  EXPECT_NEAR(ny, (0.35 - 0.15) / length, 1e-15);
  EXPECT_NEAR(length, 1.2 - 0.35 - 0.15, 1e-15);
  ir::Node arc = [] {
    ir::Module m = scene("capped_torus { angle 120 }");
    return m.node(m.root);
  }();
  EXPECT_NEAR(arc.params[ir::at(ir::Op::CappedTorus, "sin_half_angle")], std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(arc.params[ir::at(ir::Op::CappedTorus, "cos_half_angle")], 0.5, 1e-15);
}

}  // namespace
}  // namespace sdfc::reference
