// The shader interface: bindings, workgroup size and push constants.
// This one file is included by the C++ runtime and spliced verbatim into every
// generated GLSL shader, so the two sides cannot disagree.
#ifndef SDFC_SHADER_INTERFACE_H
#define SDFC_SHADER_INTERFACE_H

#ifdef __cplusplus
#include <cstdint>
namespace sdfc::iface {
using uint = std::uint32_t;
struct vec4 {
  float x, y, z, w;
};
#define SDFC_PUSH_CONSTANTS struct PushConstants
#define SDFC_PUSH_INSTANCE
#else
#define SDFC_PUSH_CONSTANTS layout(push_constant) uniform PushConstants
#define SDFC_PUSH_INSTANCE pc
#endif

// Storage buffer: a header of kOutputHeaderWords counters (zeroed by the
// runtime before each frame), then a vec4 per pixel, row-major, top row first:
// rgb = shaded colour (linear, 0 in distance view), w = hit distance t along
// the ray, or -1 for a ray that hit nothing. A ray that runs out of march
// steps is counted and shaded at its closest approach (w = that t), never
// drawn as background. A shader compiled with instrument_evaluations writes
// (primitive evaluations, bounding-sphere tests, 0, t) instead.
const uint kOutputBinding = 0;
const uint kOutputHeaderWords = 4;
const uint kStatPrimaryExhausted = 0;  // primary rays that ran out of steps
const uint kStatShadowExhausted = 1;   // shadow rays that ran out of steps (counted as lit)
const uint kSceneBinding = 1;  // optional read-only storage buffer: the interpreter's scene, or a scene table
const uint kWorkgroupSizeX = 8;
const uint kWorkgroupSizeY = 8;

// What the shader writes to rgb.
const uint kViewShaded = 0;    // Phong shading with shadows
const uint kViewDistance = 1;  // no lighting: only t is written (the distance-field view)
const uint kViewExhausted = 2; // shaded, with rays that ran out of steps in magenta
const uint kViewNormal = 3;    // rgb = 0.5 * normal + 0.5 (the normal facing the ray's side), for checking normals
const uint kViewSteps = 4;     // r = march steps of the primary ray (a heat map: where the scene is slow)
// An instrumented build's counts (instrument_evaluations) as a heat map of
// primitive evaluations per pixel. The shader shades as in kViewShaded, so the
// count includes normals and shadow rays; only the host's picture differs.
const uint kViewEvaluations = 5;
const uint kViewCount = 6;

const uint kMaxParameters = 16;

SDFC_PUSH_CONSTANTS {
  uint width;
  uint height;
  uint view_mode;
  // > 0: the camera below replaces the one baked into the shader (a viewer's
  // orbit camera; tan of half the vertical field of view); 0: the scene's own.
  float live_tan_half_fov;
  // The scene's live `param` values, by slot (the IR's Module::parameters).
  float params[kMaxParameters];
  // The live camera, in the shader's (camera-relative) coordinates: unit
  // screen-right, screen-up and forward vectors in xyz, the position's x, y
  // and z in their w.
  vec4 live_right;
  vec4 live_up;
  vec4 live_forward;
} SDFC_PUSH_INSTANCE;

#ifndef __cplusplus
layout(std430, binding = kOutputBinding) restrict buffer Output {
  uint stats[kOutputHeaderWords];
  vec4 pixels[];
} out_image;
#endif

#ifdef __cplusplus
static_assert(sizeof(PushConstants) == 128);  // the 128 bytes every device offers
}  // namespace sdfc::iface
#endif

#endif  // SDFC_SHADER_INTERFACE_H
