// The camera model, in one place for the code generator (which bakes the basis
// into the shader) and the CPU reference (which traces the same rays in double).
#pragma once
#include <cstdint>

#include "ir/ir.h"

namespace sdfc::ir {

struct CameraBasis {
  Vec3 position;
  Vec3 forward;  // unit, towards the target
  Vec3 right;    // unit, screen +x
  Vec3 up;       // unit, screen +y
  double tan_half_fov = 0;
};

CameraBasis camera_basis(const Camera& camera);

// Unit direction through the centre of pixel (x, y); (0, 0) is the top-left.
Vec3 camera_ray(const CameraBasis& basis, std::uint32_t x, std::uint32_t y, std::uint32_t width, std::uint32_t height);

}  // namespace sdfc::ir
