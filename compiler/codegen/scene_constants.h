// The constants the march, the tolerances and shade() read, one row each:
// the specialized shader bakes them in (`const float kEpsilon = 0.001;`),
// the interpreter reads them from its scene header (`#define kEpsilon
// (scene.header.march.x)`), and the scene encoder writes them there. All
// three are generated from this table, so a constant cannot be baked one way
// and encoded another.
//   X(name, type, header field, component, value, in the specialized shader when)
// `value` and `when` read `s` (the render settings), `cam` (the camera's
// basis) and `m` (the module); live(v, ids) is a colour that may read the
// parameters (a `#define` of its expressions, not a constant, then). kRaysMayStartInside and kLiveCamera are not
// here: they say what the specialized shader may fold away, and the
// interpreter keeps both true.
#pragma once
#include <array>
#include <string>

#include "ir/camera_rays.h"
#include "ir/ir.h"

#define SDFC_SCENE_CONSTANTS(X)                                                                         \
  X(kMaxSteps, Uint, counts, x, s.max_steps, true)                                                      \
  X(kShadowSteps, Uint, options, x, s.shadow_steps, true)                                               \
  X(kEpsilon, Float, march, x, s.epsilon, true)                                                         \
  X(kEpsilonPixels, Float, quality, x, s.epsilon_pixels, true)                                          \
  X(kOverRelaxation, Float, quality, y, s.omega, true)                                                  \
  X(kSoftness, Float, quality, z, s.softness, s.shadows == ir::ShadowKind::Soft)                        \
  X(kAoSamples, Uint, options, w, s.ao_samples, s.ao_samples > 0)                                       \
  X(kAoDistance, Float, quality, w, s.ao_distance, s.ao_samples > 0)                                    \
  X(kMaxDistance, Float, march, y, s.max_distance, true)                                                \
  /* The smallest normal step and shadow-ray offset; tolerances.glsl raises it */                       \
  /* with the pixel footprint and the float spacing at the hit. */                                     \
  X(kNormalDelta, Float, march, z, s.epsilon, true)                                                     \
  /* 1 / (the field's Lipschitz bound): each march step is d * kStepScale. */                           \
  X(kStepScale, Float, march, w, s.step_scale, true)                                                    \
  X(kBackground, Vec3, background, xyz, live(s.background, m.background_live), true)                    \
  X(kAmbient, Vec3, ambient, xyz, live(m.ambient, m.ambient_live), true)                                \
  X(kCameraPosition, Vec3, camera_position, xyz, cam.position, true)                                    \
  X(kTanHalfFov, Float, camera_position, w, cam.tan_half_fov, true)                                     \
  X(kCameraForward, Vec3, camera_forward, xyz, cam.forward, true)                                       \
  X(kCameraRight, Vec3, camera_right, xyz, cam.right, true)                                             \
  X(kCameraUp, Vec3, camera_up, xyz, cam.up, true)

namespace sdfc::codegen {

// A colour of the table that may read the parameters: its value at the
// defaults (what the interpreter's header holds) and its live components.
struct LiveVec3 {
  ir::Vec3 value;
  const std::array<ir::ExprId, 3>* live;
};
inline LiveVec3 live(const ir::Vec3& value, const std::array<ir::ExprId, 3>& ids) { return {value, &ids}; }

// The specialized shader's `const` lines for the module's constants.
std::string baked_scene_constants(const ir::Module& m);
// The interpreter's `#define kName (scene.header.field.component)` lines.
std::string scene_header_constants();

}  // namespace sdfc::codegen
