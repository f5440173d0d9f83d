// Closed-form ray–primitive intersections, independent of the SDF machinery,
// for checking the sphere tracer. Each returns the smallest t >= 0 at which
// origin + t direction lies in the closed solid (0 when the origin is already
// inside), or -1 when there is none. `direction` need not be unit length.
#pragma once
#include "ir/ir.h"

namespace sdfc::reference::analytic {

double ray_sphere(ir::Vec3 origin, ir::Vec3 direction, ir::Vec3 center, double radius);

// The half-space dot(p, normal) <= offset (normal unit), i.e. below the plane.
double ray_half_space(ir::Vec3 origin, ir::Vec3 direction, ir::Vec3 normal, double offset);

// Axis-aligned box by slabs.
double ray_box(ir::Vec3 origin, ir::Vec3 direction, ir::Vec3 center, ir::Vec3 half_extents);

}  // namespace sdfc::reference::analytic
