// Shared helpers for the reference tests: scenes from text, one-primitive
// modules, small vector arithmetic and seeded sample points.
#pragma once
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

#include "ir/ir.h"

namespace sdfc::reference::testing {

// Parses and lowers `text`; throws (failing the test) with the rendered diagnostics on any error.
ir::Module scene(const std::string& text);

// A module whose root is a single primitive with the given parameters.
ir::Module primitive(ir::Op op, std::initializer_list<double> params);

// Index of the material named `name` in `module` (throws when absent).
std::uint32_t material_index(const ir::Module& module, const std::string& name);

inline ir::Vec3 operator+(ir::Vec3 a, ir::Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline ir::Vec3 operator-(ir::Vec3 a, ir::Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline ir::Vec3 operator*(double s, ir::Vec3 v) { return {s * v.x, s * v.y, s * v.z}; }
inline double dot(ir::Vec3 a, ir::Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(ir::Vec3 v) { return std::sqrt(dot(v, v)); }
inline ir::Vec3 unit(ir::Vec3 v) { return (1 / norm(v)) * v; }

// Reference box distance, not IQ's formula: outside, the distance to the
// nearest point of the box (by clamping); inside, minus the distance to the nearest face.
double box_distance(ir::Vec3 p, ir::Vec3 half_extents);

// `count` points uniform in the cube [-extent, extent]^3, the same on every run.
std::vector<ir::Vec3> random_points(std::size_t count, double extent, std::uint64_t seed = 1);

// `count` unit vectors uniform on the sphere, the same on every run.
std::vector<ir::Vec3> random_directions(std::size_t count, std::uint64_t seed = 2);

}  // namespace sdfc::reference::testing
