// The viewer tests' scene: a sphere on a plane under a light, its radius a
// live parameter, so that a slider has something to move.
#pragma once

namespace sdfc::view::test {

inline constexpr const char* kSphereOnPlane = R"(camera { position 0 1.5 -4; target 0 0.5 0; fov 50 }
directional_light { direction -0.5 -1 0.3; shadows on }
param radius { default 0.6; min 0.2; max 1.0 }
plane { }
sphere { position 0 0.6 0; radius radius }
)";

}  // namespace sdfc::view::test
