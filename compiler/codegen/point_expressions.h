// The GLSL expressions both SDF emitters write for an operator that moves the
// point (sdf_emitter.cpp for the distance, gradient_emitter.cpp for its
// gradient), and their bounding-sphere tests: one text for one formula.
// Numbers go through float_literal in the order a TableCapture records them.
#pragma once
#include <string>

#include "analysis/bounds.h"
#include "ir/ir.h"

namespace sdfc::codegen {

// Transform: whether its linear part is the identity (the point only moves).
bool linear_part_is_identity(const ir::Node& transform);
// Transform: its linear part as a GLSL mat3 literal (GLSL takes columns; the IR stores rows).
std::string linear_part(const ir::Node& transform);
// Transform: the child's point, A p + offset.
std::string transformed_point(const ir::Node& transform, const std::string& p);
// Repeat: the child's point, each repeated axis folded into one cell.
std::string repeated_point(const ir::Node& repeat, const std::string& p);
// Mirror: the child's point, each mirrored axis folded to its positive side.
std::string mirrored_point(const ir::Node& mirror, const std::string& p);
// RepeatPolar: the swizzle of the plane it turns ("yz", "xz" or "xy"), and the
// angle that turns p's projection there into sector 0 (ops/polar.glsl).
const char* polar_plane(const ir::Node& repeat_polar);
std::string polar_turn(const ir::Node& repeat_polar, const std::string& p);
// Elongate: the half extents the point is pulled in by, as a vec3 literal.
std::string elongation(const ir::Node& elongate);
// `length(p - centre) - radius`: the distance from p to the sphere (a lower bound of what it holds).
std::string sphere_distance(const analysis::BoundingSphere& sphere, const std::string& p);
// The early-out's test: whether an operand with that sphere and value floor
// (analysis::sphere_value_floors) may have a value below `best` at p.
std::string sphere_may_beat(const analysis::BoundingSphere& sphere, double floor, const std::string& p, const std::string& best);

}  // namespace sdfc::codegen
