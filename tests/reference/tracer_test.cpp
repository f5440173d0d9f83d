// The sphere tracer against closed-form intersections, and its edge cases:
// starting inside, misses, grazing rays, step and distance limits, images.
#include <cmath>

#include <gtest/gtest.h>

#include "analytic.h"
#include "evaluator.h"
#include "ir/camera_rays.h"
#include "scenes.h"
#include "tracer.h"

namespace sdfc::reference {
namespace {

using namespace analytic;
using namespace testing;

constexpr double kSlack = 1e-9;  // rounding in t; everything else is a real bound

bool finite(ir::Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Sphere tracing an exact SDF never passes the surface and stops once within
// epsilon of it, so a hit lies between the analytic entry into the solid
// inflated by epsilon and the entry into the solid itself; on a convex surface
// that gap is at most epsilon / cos(angle of incidence).
void expect_hit_between(const TraceResult& r, double inflated, double exact, double cosine, double epsilon) {
  ASSERT_TRUE(r.hit()) << "analytic hit at " << exact;
  EXPECT_GE(r.depth, inflated - kSlack);
  EXPECT_LE(r.depth, exact + kSlack);
  EXPECT_GE(r.depth, exact - epsilon / cosine - kSlack);
  EXPECT_NEAR(norm(r.normal), 1, 1e-12);
}

TEST(Tracer, SphereHitsMatchAnalytic) {
  const ir::Vec3 c{0.3, 0.5, -0.2};
  ir::Module m = scene("sphere { radius 1.2; position 0.3 0.5 -0.2 }");
  const double eps = m.settings.epsilon;
  std::vector<ir::Vec3> from = random_directions(300, 31), to = random_points(300, 1.1, 32);
  int hits = 0, misses = 0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    SCOPED_TRACE(i);
    ir::Vec3 o = c + 6 * from[i], d = unit(c + to[i] - o);  // aimed at the bounding cube: many hit, some miss
    TraceResult r = trace_ray(m, o, d);
    double exact = ray_sphere(o, d, c, 1.2), inflated = ray_sphere(o, d, c, 1.2 + eps);
    if (inflated < 0) {
      EXPECT_FALSE(r.hit());
      ++misses;
    } else if (exact >= 0) {
      ir::Vec3 n = unit(o + exact * d - c);
      expect_hit_between(r, inflated, exact, -dot(n, d), eps);
      // The normal is radial through the point where the march stopped.
      ir::Vec3 radial = unit(o + r.depth * d - c);
      EXPECT_NEAR(dot(r.normal, radial), 1, 1e-12);
      ++hits;
    }  // else: passes within epsilon of the silhouette; either answer is right
  }
  EXPECT_GT(hits, 100);
  EXPECT_GT(misses, 10);
}

TEST(Tracer, PlaneHitsWithinEpsilonOverCosine) {
  ir::Module m = scene("plane { normal 0 1 0; position 0 -1 0 }");
  const double eps = m.settings.epsilon;
  const ir::Vec3 up{0, 1, 0};
  std::vector<ir::Vec3> starts = random_points(200, 3, 41), dirs = random_directions(200, 42);
  int tested = 0;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    SCOPED_TRACE(i);
    ir::Vec3 o{starts[i].x, 1 + std::abs(starts[i].y), starts[i].z}, d = dirs[i];
    double cosine = -dot(d, up);
    if (cosine < 0.2) continue;  // shallow rays need more than max_steps on a plane
    ++tested;
    TraceResult r = trace_ray(m, o, d);
    expect_hit_between(r, ray_half_space(o, d, up, -1 + eps), ray_half_space(o, d, up, -1), cosine, eps);
    EXPECT_NEAR(r.normal.y, 1, 1e-12);
  }
  EXPECT_GT(tested, 50);
}

// A box rotated 90° about Y is axis-aligned again, with x and z extents swapped.
TEST(Tracer, BoxHitsMatchSlabs) {
  ir::Module m = scene("box { size 2 1 1.5; position 0.5 0 0; rotate 0 90 0 }");
  const ir::Vec3 c{0.5, 0, 0}, h{0.75, 0.5, 1};
  const double eps = m.settings.epsilon;
  std::vector<ir::Vec3> from = random_directions(300, 51), to = random_points(300, 0.7, 52);
  for (std::size_t i = 0; i < from.size(); ++i) {
    SCOPED_TRACE(i);
    ir::Vec3 o = c + 5 * from[i];
    ir::Vec3 aim{c.x + to[i].x * h.x / 0.7, c.y + to[i].y * h.y / 0.7, c.z + to[i].z * h.z / 0.7};
    ir::Vec3 d = unit(aim - o);  // aimed inside the box: always hits
    double exact = ray_box(o, d, c, h);
    ASSERT_GT(exact, 0);
    // The face entered is the slab whose boundary the hit point is on.
    ir::Vec3 at = o + exact * d - c;
    double gaps[3] = {h.x - std::abs(at.x), h.y - std::abs(at.y), h.z - std::abs(at.z)};
    double dc[3] = {d.x, d.y, d.z};
    int face = gaps[0] < gaps[1] ? (gaps[0] < gaps[2] ? 0 : 2) : (gaps[1] < gaps[2] ? 1 : 2);
    TraceResult r = trace_ray(m, o, d);
    expect_hit_between(r, ray_box(o, d, c, {h.x + eps, h.y + eps, h.z + eps}), exact, std::abs(dc[face]), eps);
  }
}

// A ray that starts inside a solid marches -d and finds the surface from
// within: at the sphere's radius from its centre, its normal facing the ray.
TEST(Tracer, StartingInsideFindsTheSurfaceFromWithin) {
  ir::Module m = scene("sphere { radius 1 } box { size 1; position 3 0 0 }");
  const ir::Vec3 d = unit({1, 2, 3});
  TraceResult centre = trace_ray(m, {0, 0, 0}, d);
  ASSERT_TRUE(centre.hit());
  EXPECT_EQ(centre.side, -1);
  EXPECT_NEAR(centre.depth, 1, m.settings.epsilon);
  EXPECT_NEAR(centre.normal.x * d.x + centre.normal.y * d.y + centre.normal.z * d.z, -1, 1e-6) << "faces the ray";
  for (ir::Vec3 o : {ir::Vec3{0.2, 0.1, 0}, ir::Vec3{3.3, 0.2, -0.1}}) {
    TraceResult r = trace_ray(m, o, d);
    ASSERT_TRUE(r.hit());
    EXPECT_EQ(r.side, -1);
    EXPECT_GT(r.depth, 0.05);
    EXPECT_LT(r.depth, 1.2);
    EXPECT_TRUE(finite(r.normal));
    EXPECT_NEAR(norm(r.normal), 1, 1e-12);
    ir::Vec3 p{o.x + d.x * r.depth, o.y + d.y * r.depth, o.z + d.z * r.depth};
    EXPECT_LT(std::abs(distance(m, p)), m.settings.epsilon);
  }
  // On the surface: the ray going out sees the box, the ray going in the far side of the sphere.
  TraceResult out = trace_ray(m, {1, 0, 0}, {1, 0, 0});
  EXPECT_EQ(out.side, 1);
  EXPECT_NEAR(out.depth, 1.5, 1e-2);
  TraceResult in = trace_ray(m, {1, 0, 0}, {-1, 0, 0});
  EXPECT_EQ(in.side, -1);
  EXPECT_NEAR(in.depth, 2, 1e-2);
}

TEST(Tracer, MissReturnsMinusOne) {
  ir::Module m = scene("sphere { radius 1 }");
  TraceResult away = trace_ray(m, {0, 0, -5}, {0, 0, -1});
  EXPECT_EQ(away.depth, -1);
  EXPECT_FALSE(away.hit());
  EXPECT_EQ(away.material, 0u);
  EXPECT_EQ(away.normal, (ir::Vec3{}));
  EXPECT_LT(away.steps, 10u);  // t doubles each step: soon past max_distance
  TraceResult beside = trace_ray(m, {0, 1.01, -5}, {0, 0, 1});
  EXPECT_EQ(beside.depth, -1);
}

TEST(Tracer, GrazingRaysStayFinite) {
  ir::Module m = scene("sphere { radius 1 } box { size 2; position 0 0 5 } plane { position 0 -3 0 }");
  struct Ray {
    ir::Vec3 o, d;
  };
  const Ray rays[] = {
      {{-5, 1, 0}, {1, 0, 0}},            // tangent to the sphere
      {{-5, 1, 5}, {1, 0, 0}},            // along the box's top face
      {{-5, 1, 6}, {1, 0, 0}},            // along the box's top back edge
      {{-5, 1 + 1e-9, 0}, {1, 0, 0}},     // just above the tangent
      {{-50, -3 + 0.5, 20}, {1, 0, 0}},  // parallel to the plane
      {{-50, -3, 20}, {1, 0, 0}},         // in the plane
  };
  for (const Ray& ray : rays) {
    TraceResult r = trace_ray(m, ray.o, ray.d);
    EXPECT_TRUE(std::isfinite(r.depth));
    EXPECT_TRUE(finite(r.normal));
    EXPECT_LE(r.steps, m.settings.max_steps);
    if (r.hit()) {
      EXPECT_NEAR(norm(r.normal), 1, 1e-12);
    }
  }
  // The tangent point is reached to within epsilon: d ≈ (t - 5)^2 / 2 there.
  TraceResult tangent = trace_ray(m, rays[0].o, rays[0].d);
  ASSERT_TRUE(tangent.hit());
  EXPECT_NEAR(tangent.depth, 5, std::sqrt(2 * m.settings.epsilon));
  EXPECT_GT(tangent.normal.y, 0.99);
  // Lying in the plane: on a surface at the start, so the side is decided a
  // few epsilons along, where the ray is still on it: a hit there.
  TraceResult in_plane = trace_ray(m, rays[5].o, rays[5].d);
  ASSERT_TRUE(in_plane.hit());
  EXPECT_LE(in_plane.depth, 4 * m.settings.epsilon * (1 + 1e-12));
}

TEST(Tracer, StepAndDistanceLimitsComeFromTheSettings) {
  // Parallel to a plane one unit away: t grows by exactly 1 a step and passes
  // max_distance (100) on the 101st.
  ir::Module plane = scene("plane { }");
  TraceResult parallel = trace_ray(plane, {0, 1, 0}, {1, 0, 0});
  EXPECT_EQ(parallel.depth, -1);
  EXPECT_EQ(parallel.steps, 101u);
  // A shallow ray on a plane: height shrinks by (1 - cos) a step.
  const ir::Vec3 shallow = unit({1, -0.1, 0});
  EXPECT_TRUE(trace_ray(plane, {0, 1, 0}, shallow).hit());
  ir::Module few_steps = scene("render { max_steps 3 } plane { }");
  TraceResult out_of_steps = trace_ray(few_steps, {0, 1, 0}, shallow);
  EXPECT_TRUE(out_of_steps.exhausted);
  EXPECT_EQ(out_of_steps.steps, 3u);
  // Shaded at its closest approach: the third point, the lowest the ray reached.
  EXPECT_GT(out_of_steps.depth, 0);
  EXPECT_LT(out_of_steps.depth, 10);
  EXPECT_FALSE(trace_ray(few_steps, {0, 1, 0}, shallow, TraceOptions::converged()).exhausted);
  // max_distance: a sphere 9 units ahead is a hit by default, a miss with 3.
  EXPECT_DOUBLE_EQ(trace_ray(scene("sphere { position 0 0 10 }"), {0, 0, 0}, {0, 0, 1}).depth, 9);
  TraceResult near_only = trace_ray(scene("render { max_distance 3 } sphere { position 0 0 10 }"), {0, 0, 0}, {0, 0, 1});
  EXPECT_EQ(near_only.depth, -1);
  EXPECT_EQ(near_only.steps, 1u);
  // A coarse epsilon stops the march visibly earlier on a slanted ray.
  ir::Module coarse = scene("render { epsilon 0.1 } plane { }");
  const ir::Vec3 slant = unit({1, -1, 0});
  double t = trace_ray(coarse, {0, 1, 0}, slant).depth;
  EXPECT_LT(t, std::sqrt(2.0) - 0.05);
  EXPECT_GE(t, std::sqrt(2.0) - 0.1 * std::sqrt(2.0) - kSlack);
}

TEST(Tracer, MaterialAtTheHit) {
  ir::Module m = scene(R"(
    material red { diffuse 1 0 0 }
    material blue { diffuse 0 0 1 }
    sphere { radius 1; position -2 0 0; material red }
    sphere { radius 1; position 2 0 0; material blue }
  )");
  EXPECT_EQ(trace_ray(m, {-2, 0, -5}, {0, 0, 1}).material, material_index(m, "red"));
  EXPECT_EQ(trace_ray(m, {2, 0, -5}, {0, 0, 1}).material, material_index(m, "blue"));
}

// Left–right mirror scene; the camera's right axis is exactly +x and the
// image width a power of two, so mirrored pixels trace mirrored rays bit for bit.
const char* kMirrorScene = R"(
  material red { diffuse 1 0 0 }
  material blue { diffuse 0 0 1 }
  camera { position 0 2 -6; target 0 0.5 0; fov 50 }
  plane { }
  sphere { radius 1; position -1.5 1 0; material red }
  sphere { radius 1; position 1.5 1 0; material blue }
  box { size 0.8; position 0 0.4 1 }
  torus { radius 0.6; tube 0.15; rotate 90 0 0; position 0 1.6 1 }
)";

TEST(Tracer, ImageIsMirrorSymmetricWhereTheSceneIs) {
  ir::Module m = scene(kMirrorScene);
  const std::uint32_t w = 64, h = 48;
  TraceImage image = trace(m, w, h);
  ASSERT_EQ(image.depth.size(), std::size_t{w} * h);
  const std::uint32_t red = material_index(m, "red"), blue = material_index(m, "blue");
  int hits = 0, misses = 0;
  for (std::uint32_t y = 0; y < h; ++y) {
    for (std::uint32_t x = 0; x < w; ++x) {
      std::size_t i = image.index(x, y), j = image.index(w - 1 - x, y);
      ASSERT_EQ(image.depth[i], image.depth[j]) << x << "," << y;
      EXPECT_EQ(image.steps[i], image.steps[j]) << x << "," << y;
      EXPECT_EQ(image.normal[i].x, -image.normal[j].x) << x << "," << y;
      EXPECT_EQ(image.normal[i].y, image.normal[j].y) << x << "," << y;
      // The spheres swap materials in the mirror; everything else keeps its own.
      std::uint32_t mirrored = image.material[j] == red ? blue : image.material[j] == blue ? red : image.material[j];
      EXPECT_EQ(image.material[i], mirrored) << x << "," << y;
      image.depth[i] >= 0 ? ++hits : ++misses;
    }
  }
  EXPECT_GT(hits, 100);  // the plane's far edge leaves sky at the top
  EXPECT_GT(misses, 100);
  EXPECT_EQ(image.material[image.index(w / 4, h / 2)], red);  // the left sphere is on the left
}

TEST(Tracer, ImageIsFourFoldSymmetricOnAxis) {
  ir::Module m = scene("camera { position 0 0 -5; target 0 0 0 } box { size 1.2 } torus { radius 1.3; tube 0.2; rotate 90 0 0 }");
  const std::uint32_t w = 32, h = 32;
  TraceImage image = trace(m, w, h);
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      double d = image.depth[image.index(x, y)];
      EXPECT_EQ(d, image.depth[image.index(w - 1 - x, y)]) << x << "," << y;
      EXPECT_EQ(d, image.depth[image.index(x, h - 1 - y)]) << x << "," << y;
    }
  EXPECT_LT(image.depth[image.index(0, 0)], 0);          // corner: sky
  EXPECT_GE(image.depth[image.index(w / 2, h / 2)], 0);  // centre: the box
}

TEST(Tracer, ImagePixelsAreCameraRays) {
  ir::Module m = scene("camera { position 0.3 1 -4; target 0 0 0; fov 70 } sphere { radius 1 } plane { position 0 -1 0 }");
  const std::uint32_t w = 33, h = 21;
  TraceImage image = trace(m, w, h);
  ir::CameraBasis basis = ir::camera_basis(m.camera);
  for (std::uint32_t y = 0; y < h; y += 5)
    for (std::uint32_t x = 0; x < w; x += 4) {
      TraceResult r = trace_ray(m, m.camera.position, ir::camera_ray(basis, x, y, w, h));
      std::size_t i = image.index(x, y);
      EXPECT_EQ(image.depth[i], r.depth);
      EXPECT_EQ(image.steps[i], r.steps);
      EXPECT_EQ(image.normal[i], r.normal);
      EXPECT_EQ(image.material[i], r.material);
    }
  // The centre pixel looks straight at the target: the sphere's near side.
  double centre = image.depth[image.index(w / 2, h / 2)];
  double exact = norm(m.camera.position) - 1;
  EXPECT_LE(centre, exact + kSlack);
  EXPECT_GE(centre, exact - m.settings.epsilon - kSlack);
}

TEST(Tracer, ImageIsDeterministicAcrossRunsAndThreadCounts) {
  ir::Module m = scene(kMirrorScene);
  TraceImage first = trace(m, 40, 30), second = trace(m, 40, 30);
  for (unsigned threads : {1u, 3u, 7u}) {
    TraceImage other = trace(m, 40, 30, threads);
    EXPECT_EQ(other.depth, first.depth) << threads;
    EXPECT_EQ(other.steps, first.steps) << threads;
    EXPECT_EQ(other.material, first.material) << threads;
    EXPECT_EQ(other.normal, first.normal) << threads;
  }
  EXPECT_EQ(second.depth, first.depth);
  EXPECT_EQ(second.normal, first.normal);
  EXPECT_EQ(second.steps, first.steps);
  EXPECT_EQ(second.material, first.material);
}

}  // namespace
}  // namespace sdfc::reference
