// The reference formulas for every primitive, written once for double and
// Dual (exact gradients). Independent of the GLSL in shaders/sdf/: where
// Quilez's formulas fold and project cleverly, these build the distance from
// plain geometry (segments, polygons, profiles of revolution) instead. Only the
// two bounds (tri_prism, ellipsoid) repeat the GLSL's formula, since a bound
// is that formula's field, not a geometric fact.
#pragma once
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <numbers>

#include "ir/ir.h"
#include "ir/node_fields.h"
#include "vec.h"

namespace sdfc::reference {

namespace shapes {

// A corner of a 2D outline: (radial, y) for profiles, (x, z) for cross-sections.
struct Corner {
  double u, v;
};

template <class T>
Point<T> at(double x, double y, double z = 0) {
  return {T(x), T(y), T(z)};
}

// Distance from p to the segment a–b (to a when they coincide).
template <class T>
T segment_distance(const Point<T>& p, const Point<T>& a, const Point<T>& b) {
  Point<T> ab = b - a, ap = p - a;
  T len2 = dot(ab, ab);
  T t = len2 > T(0) ? clamp(dot(ap, ab) / len2, T(0), T(1)) : T(0);
  return length(ap - t * ab);
}

// Axis-aligned box with half extents h centred at the origin: the distance to
// the nearest point outside, minus the distance to the nearest face inside.
template <class T>
T box(const Point<T>& p, double hx, double hy, double hz) {
  Point<T> q{abs(p.x) - hx, abs(p.y) - hy, abs(p.z) - hz};
  Point<T> outside{max(q.x, T(0)), max(q.y, T(0)), max(q.z, T(0))};
  return length(outside) + min(max(q.x, max(q.y, q.z)), T(0));
}

// The solid swept by a profile in the (radial, y) half-plane turning about y.
// `outline` runs from the axis around to the axis; the closing segment along
// the axis is not surface. The nearest surface point lies in p's own
// half-plane, so the distance is the 2D one to the outline.
template <class T, std::size_t N>
T revolved(const Point<T>& p, const std::array<Corner, N>& outline) {
  Point<T> q{length2(p.x, p.z), p.y, T(0)};
  auto corner = [&](std::size_t i) { return at<T>(outline[i].u, outline[i].v); };
  T d = segment_distance(q, corner(0), corner(1));
  for (std::size_t i = 1; i + 1 < N; ++i) d = min(d, segment_distance(q, corner(i), corner(i + 1)));
  bool inside = false;  // crossing number of the closed outline
  for (std::size_t i = 0, j = N - 1; i < N; j = i++) {
    const Corner &a = outline[i], &b = outline[j];
    if ((q.y < T(a.v)) != (q.y < T(b.v)) && q.x < T(a.u) + (q.y - T(a.v)) * T((b.u - a.u) / (b.v - a.v))) inside = !inside;
  }
  return inside ? -d : d;
}

// Signed distance to a convex polygon with counter-clockwise corners, in the
// plane of (q.x, q.y): inside, the nearest edge's line; outside, the nearest edge.
template <class T, std::size_t N>
T convex_polygon(const Point<T>& q, const std::array<Corner, N>& corners) {
  T deepest(0), nearest(0);
  for (std::size_t i = 0; i < N; ++i) {
    const Corner &a = corners[i], &b = corners[(i + 1) % N];
    double len = std::hypot(b.u - a.u, b.v - a.v);
    T line = ((q.x - T(a.u)) * T(b.v - a.v) - (q.y - T(a.v)) * T(b.u - a.u)) / T(len);  // outward normal
    T edge = segment_distance(q, at<T>(a.u, a.v), at<T>(b.u, b.v));
    deepest = i == 0 ? line : max(deepest, line);
    nearest = i == 0 ? edge : min(nearest, edge);
  }
  return deepest <= T(0) ? deepest : nearest;
}

// A 2D signed distance d2 extruded along y to half height h (exact when d2 is).
template <class T>
T extruded(const T& d2, const T& y, double h) {
  T w = abs(y) - T(h);
  return min(max(d2, w), T(0)) + length2(max(d2, T(0)), max(w, T(0)));
}

// Distance to the triangle a b c: to its plane where p projects inside it, else to its nearest edge.
template <class T>
T triangle_distance(const Point<T>& p, const Point<double>& a, const Point<double>& b, const Point<double>& c) {
  Point<double> n = cross(b - a, c - a);
  n = (1 / length(n)) * n;
  auto lift = [](const Point<double>& v) { return Point<T>{T(v.x), T(v.y), T(v.z)}; };
  const Point<double> corners[3] = {a, b, c};
  bool projects_inside = true;
  T nearest_edge(0);
  for (int i = 0; i < 3; ++i) {
    Point<double> from = corners[i], to = corners[(i + 1) % 3];
    projects_inside = projects_inside && dot(cross(lift(to - from), p - lift(from)), lift(n)) >= T(0);
    T edge = segment_distance(p, lift(from), lift(to));
    nearest_edge = i == 0 ? edge : min(nearest_edge, edge);
  }
  return projects_inside ? abs(dot(p - lift(a), lift(n))) : nearest_edge;
}

}  // namespace shapes

template <class T>
T primitive_distance(const ir::Node& n, const Point<T>& p) {
  using namespace shapes;
  using enum ir::Op;
  // Each case reads its op's fields by the op table's names (compiler/ir/op_info.h).
  auto f = [&](int offset) { return n.params[static_cast<std::size_t>(offset)]; };
  switch (n.op) {
    case Sphere: return length(p) - f(ir::at(Sphere, "radius"));
    case Box: return box(p, f(ir::at(Box, "half_size", 0)), f(ir::at(Box, "half_size", 1)), f(ir::at(Box, "half_size", 2)));
    case RoundBox: {  // a smaller box grown
      const double e = f(ir::at(RoundBox, "rounding"));
      return box(p, f(ir::at(RoundBox, "half_size", 0)) - e, f(ir::at(RoundBox, "half_size", 1)) - e, f(ir::at(RoundBox, "half_size", 2)) - e) - e;
    }
    case BoxFrame: {
      // By symmetry the nearest of the 12 bars is one of the three at the (+, +, +) corner.
      Point<T> q{abs(p.x), abs(p.y), abs(p.z)};
      const double hx = f(ir::at(BoxFrame, "half_size", 0)), hy = f(ir::at(BoxFrame, "half_size", 1)), hz = f(ir::at(BoxFrame, "half_size", 2));
      const double e = f(ir::at(BoxFrame, "half_thickness"));
      T along_x = box(q - at<T>(0, hy - e, hz - e), hx, e, e);
      T along_y = box(q - at<T>(hx - e, 0, hz - e), e, hy, e);
      T along_z = box(q - at<T>(hx - e, hy - e, 0), e, e, hz);
      return min(along_x, min(along_y, along_z));
    }
    case Torus: {
      T ring = length2(p.x, p.z) - f(ir::at(Torus, "radius"));
      return length2(ring, p.y) - f(ir::at(Torus, "tube"));
    }
    case CappedTorus: {
      // The arc covers the directions within the half angle of +z, i.e. z >= |xz| cos.
      const double ra = f(ir::at(CappedTorus, "radius")), sin_half = f(ir::at(CappedTorus, "sin_half_angle")),
                   cos_half = f(ir::at(CappedTorus, "cos_half_angle"));
      T rho = length2(p.x, p.z);
      T to_arc = p.z >= rho * cos_half ? length2(rho - ra, p.y)                                     // beside it
                                       : length(Point<T>{abs(p.x) - ra * sin_half, p.y, p.z - ra * cos_half});  // its end
      return to_arc - f(ir::at(CappedTorus, "tube"));
    }
    case Link: {
      // The tube follows a stadium in the XY plane: the points r1 from the segment |y| <= le on the y axis.
      T to_segment = length2(p.x, max(abs(p.y) - f(ir::at(Link, "half_length")), T(0)));
      return length2(to_segment - f(ir::at(Link, "radius")), p.z) - f(ir::at(Link, "tube"));
    }
    case InfiniteCylinder: return length2(p.x, p.z) - f(ir::at(InfiniteCylinder, "radius"));
    case Cylinder: {
      const double r = f(ir::at(Cylinder, "radius")), h = f(ir::at(Cylinder, "half_height"));
      return revolved<T, 4>(p, {{{0, h}, {r, h}, {r, -h}, {0, -h}}});
    }
    case RoundedCylinder: {
      const double r = f(ir::at(RoundedCylinder, "core_radius")), h = f(ir::at(RoundedCylinder, "core_half_height"));
      return revolved<T, 4>(p, {{{0, h}, {r, h}, {r, -h}, {0, -h}}}) - f(ir::at(RoundedCylinder, "rounding"));
    }
    case Cone: {
      const double r = f(ir::at(Cone, "radius")), h = f(ir::at(Cone, "height"));
      return revolved<T, 3>(p, {{{0, h}, {r, 0}, {0, 0}}});
    }
    case CappedCone: {
      const double h = f(ir::at(CappedCone, "half_height")), bottom = f(ir::at(CappedCone, "bottom_radius")),
                   top = f(ir::at(CappedCone, "top_radius"));
      return revolved<T, 4>(p, {{{0, h}, {top, h}, {bottom, -h}, {0, -h}}});
    }
    case RoundCone: {
      // The union of the spheres centred (0, y1 + t h) of radius r1 + (r2 - r1) t, t in [0, 1].
      // The nearest is where p - centre makes the side's slope with the axis; the
      // slope is recomputed here rather than read from side_nx, side_ny.
      const double r1 = f(ir::at(RoundCone, "bottom_radius")), r2 = f(ir::at(RoundCone, "top_radius")), y1 = f(ir::at(RoundCone, "bottom_y")),
                   h = f(ir::at(RoundCone, "length"));
      double slope = (r1 - r2) / h, cos_slope = std::sqrt(1 - slope * slope);
      T rho = length2(p.x, p.z), y = p.y - y1;
      T t = clamp((y - rho * (slope / cos_slope)) / h, T(0), T(1));
      return length2(rho, y - t * h) - (T(r1) + t * (r2 - r1));
    }
    case Plane: return p.x * f(ir::at(Plane, "normal", 0)) + p.y * f(ir::at(Plane, "normal", 1)) + p.z * f(ir::at(Plane, "normal", 2));
    case HexPrism: {
      double corner = f(ir::at(HexPrism, "apothem")) * 2 / std::sqrt(3.0);  // corners on ±x, flat sides facing ±z
      std::array<Corner, 6> hexagon;
      for (int i = 0; i < 6; ++i) hexagon[i] = {corner * std::cos(i * std::numbers::pi / 3), corner * std::sin(i * std::numbers::pi / 3)};
      return extruded(convex_polygon(Point<T>{p.x, p.z, T(0)}, hexagon), p.y, f(ir::at(HexPrism, "half_height")));
    }
    case TriPrism: {
      // The GLSL's bound: the farthest of the face planes (edge normals at 30°, 150°, 270° in XZ).
      T across = -p.z;
      for (double degrees : {30.0, 150.0}) {
        double a = degrees * std::numbers::pi / 180;
        across = max(across, p.x * std::cos(a) + p.z * std::sin(a));
      }
      return max(abs(p.y) - f(ir::at(TriPrism, "half_height")), across - f(ir::at(TriPrism, "apothem")));
    }
    case Capsule: {
      const double half = f(ir::at(Capsule, "half_length"));
      return segment_distance(p, at<T>(0, -half), at<T>(0, half)) - f(ir::at(Capsule, "radius"));
    }
    case Ellipsoid: {
      // The GLSL's bound (see shaders/sdf/ellipsoid.glsl).
      const double rx = f(ir::at(Ellipsoid, "radii", 0)), ry = f(ir::at(Ellipsoid, "radii", 1)), rz = f(ir::at(Ellipsoid, "radii", 2));
      T squashed = (length(Point<T>{p.x / rx, p.y / ry, p.z / rz}) - T(1)) * std::min({rx, ry, rz});
      return max(squashed, length(p) - std::max({rx, ry, rz}));
    }
    case Octahedron: {
      // By symmetry the nearest face is the one in p's octant; inside, its plane is nearest.
      Point<T> q{abs(p.x), abs(p.y), abs(p.z)};
      const double s = f(ir::at(Octahedron, "radius"));
      T plane = (q.x + q.y + q.z - s) / std::sqrt(3.0);
      return plane <= T(0) ? plane : triangle_distance(q, {s, 0, 0}, {0, s, 0}, {0, 0, s});
    }
    case Pyramid: {
      // By symmetry the nearest faces are the +x and +z sides and the base; inside, the nearest face plane.
      Point<T> q{abs(p.x), p.y, abs(p.z)};
      const double base = f(ir::at(Pyramid, "base"));
      double w = base / 2, h = base * f(ir::at(Pyramid, "height_over_base")), slant = std::hypot(h, w);
      T side_x = (q.x * h + q.y * w - h * w) / slant, side_z = (q.z * h + q.y * w - h * w) / slant;
      T deepest = max(max(side_x, side_z), -q.y);
      if (deepest <= T(0)) return deepest;
      Point<double> apex{0, h, 0};
      T to_side_x = triangle_distance(q, {w, 0, -w}, {w, 0, w}, apex);
      T to_side_z = triangle_distance(q, {-w, 0, w}, {w, 0, w}, apex);
      T to_base = box(q, w, 0, w);  // a flat box: the square
      return min(to_base, min(to_side_x, to_side_z));
    }
    SDFC_BINARY_CASES SDFC_UNARY_CASES break;
  }
  assert(false && "primitive without a reference formula");
  return T(0);
}

}  // namespace sdfc::reference
