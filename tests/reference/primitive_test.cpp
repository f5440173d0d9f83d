// Each primitive's distance against a reference computed another way: the
// Euclidean distance to the nearest surface point, by construction or search.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "evaluator.h"
#include "scenes.h"

namespace sdfc::reference {
namespace {

using namespace testing;

// Checks the reference on every point, and that the Dual path's value equals
// the plain double path bit for bit (same template, same operations).
template <class Reference>
void expect_matches(const ir::Module& m, const std::vector<ir::Vec3>& points, Reference reference, double tolerance) {
  for (const ir::Vec3& p : points) {
    double want = reference(p);
    double got = distance(m, p);
    EXPECT_NEAR(got, want, tolerance) << "at " << p.x << " " << p.y << " " << p.z;
    EXPECT_EQ(evaluate(m, p).distance, got) << "at " << p.x << " " << p.y << " " << p.z;
  }
}

// Points on a lattice that includes the faces, edges and corners of the cube
// [-h, h] exactly, plus random points around it.
std::vector<ir::Vec3> lattice_and_random(ir::Vec3 h) {
  const double f[] = {-1.7, -1, -0.6, -0.25, 0, 0.4, 1, 1.3};
  std::vector<ir::Vec3> out;
  for (double a : f)
    for (double b : f)
      for (double c : f) out.push_back({a * h.x, b * h.y, c * h.z});
  for (const ir::Vec3& p : random_points(500, 2.5 * std::max({h.x, h.y, h.z}))) out.push_back(p);
  return out;
}

TEST(Primitive, SphereIsDistanceToNearestSurfacePoint) {
  const double r = 1.3;
  ir::Module m = primitive(ir::Op::Sphere, {r});
  auto reference = [&](ir::Vec3 p) {
    double len = norm(p);
    if (len == 0) return -r;
    ir::Vec3 nearest = (r / len) * p;
    return len >= r ? norm(p - nearest) : -norm(p - nearest);
  };
  expect_matches(m, lattice_and_random({r, r, r}), reference, 1e-12);
  EXPECT_DOUBLE_EQ(distance(m, {0, 0, 0}), -r);
  EXPECT_DOUBLE_EQ(distance(m, {0, 3, 0}), 3 - r);
}

TEST(Primitive, BoxIsDistanceToNearestPointOrFace) {
  const ir::Vec3 h{1, 0.5, 0.75};  // half extents
  ir::Module m = primitive(ir::Op::Box, {h.x, h.y, h.z});
  expect_matches(m, lattice_and_random(h), [&](ir::Vec3 p) { return box_distance(p, h); }, 1e-12);
  // Hand-computed: a face, an edge, a corner, the centre.
  EXPECT_DOUBLE_EQ(distance(m, {3, 0, 0}), 2);
  EXPECT_DOUBLE_EQ(distance(m, {4, 4.5, 0}), 5);                       // (3, 4) from the edge
  EXPECT_DOUBLE_EQ(distance(m, {2, 2.5, 2.75}), std::sqrt(1 + 4 + 4));  // (1, 2, 2) from the corner
  EXPECT_DOUBLE_EQ(distance(m, {0, 0, 0}), -0.5);
  EXPECT_DOUBLE_EQ(distance(m, {1, 0.5, 0.75}), 0);
}

TEST(Primitive, PlaneIsSignedDistanceToItsFoot) {
  const ir::Vec3 n = unit({1, 2, -2});
  ir::Module m = primitive(ir::Op::Plane, {n.x, n.y, n.z});
  // An orthonormal basis of the plane; the foot of p is its projection on it.
  const ir::Vec3 u = unit({2, -1, 0});
  const ir::Vec3 v{n.y * u.z - n.z * u.y, n.z * u.x - n.x * u.z, n.x * u.y - n.y * u.x};
  auto reference = [&](ir::Vec3 p) {
    ir::Vec3 foot = dot(p, u) * u + dot(p, v) * v;
    double d = norm(p - foot);
    return dot(p - foot, n) >= 0 ? d : -d;
  };
  expect_matches(m, random_points(500, 4), reference, 1e-12);
  EXPECT_NEAR(distance(m, 3 * n + ir::Vec3{2, 1, 2}), 3, 1e-12);  // (2, 1, 2) lies in the plane
}

// Distance from p to the tube's centre circle, by dense search over the angle
// and golden-section refinement; the torus distance is that minus the tube radius.
double distance_to_circle(ir::Vec3 p, double ring) {
  auto at = [&](double phi) { return norm(p - ir::Vec3{ring * std::cos(phi), 0, ring * std::sin(phi)}); };
  const int samples = 720;
  const double step = 2 * std::numbers::pi / samples;
  double best_phi = 0;
  for (int i = 1; i < samples; ++i)
    if (at(i * step) < at(best_phi)) best_phi = i * step;
  double lo = best_phi - step, hi = best_phi + step;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int i = 0; i < 100; ++i) {
    double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (at(a) < at(b)) hi = b;
    else lo = a;
  }
  return at((lo + hi) / 2);
}

TEST(Primitive, TorusIsDistanceToTubeCircleMinusTube) {
  const double ring = 1.5, tube = 0.4;
  ir::Module m = primitive(ir::Op::Torus, {ring, tube});
  std::vector<ir::Vec3> points = random_points(300, 2.5);
  points.push_back({0, 0, 0});
  points.push_back({0, 2, 0});        // on the axis: every circle point equidistant
  points.push_back({ring, 0, 0});     // on the centre circle
  points.push_back({0, tube, -ring});  // on the surface, at the top
  expect_matches(m, points, [&](ir::Vec3 p) { return distance_to_circle(p, ring) - tube; }, 1e-9);
  EXPECT_DOUBLE_EQ(distance(m, {0, 0, 0}), ring - tube);
  EXPECT_DOUBLE_EQ(distance(m, {0, 0, -ring}), -tube);
  EXPECT_DOUBLE_EQ(distance(m, {ring, 3, 0}), 3 - tube);
  EXPECT_DOUBLE_EQ(distance(m, {0, 4, 0}), std::sqrt(ring * ring + 16) - tube);
}

TEST(Primitive, MaterialIsThePrimitives) {
  ir::Module m = primitive(ir::Op::Sphere, {1});
  m.materials.push_back({"second"});
  ir::Node n = m.node(m.root);
  n.material = 1;
  m.root = m.add(n);
  EXPECT_EQ(evaluate(m, {0, 0, 0}).material, 1u);
}

}  // namespace
}  // namespace sdfc::reference
