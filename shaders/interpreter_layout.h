// The interpreter's scene buffer: its layout, opcodes and stack sizes.
// This one file is included by the encoder (compiler/backend/interpreter/
// scene_encoding.cpp) and spliced verbatim into the generic shader
// (shaders/interpreter.glsl), so the two sides cannot disagree.
//
// The buffer is bound at kSceneBinding (interface.h) as
//   layout(std430) readonly buffer Scene { SceneHeader header; uvec4 words[]; }
// Every member is 16 bytes, so std430 and C++ lay it out alike. Floats in
// `words` are stored as their bit patterns (uintBitsToFloat in the shader).
//
// words[], in this order (each section's first word and size are in the header):
//   materials  2 words each: vec4(diffuse.rgb, specular), vec4(shininess, 0, 0, 0)
//   lights     3 words each: uvec4(kind, shadows 0/1, 0, 0),
//              vec4(directional: unit vector towards the light | point: position, 0),
//              vec4(radiance = colour × intensity, 0)
//   program    instructions for a stack machine, one after another; each is a
//              head uvec4(opcode, parameter words, aux, transform) and then its
//              parameter words (vec4s). See "Program" below.
#ifndef SDFC_INTERPRETER_LAYOUT_H
#define SDFC_INTERPRETER_LAYOUT_H

#ifdef __cplusplus
#include <cstdint>
namespace sdfc::interp {
using uint = std::uint32_t;
struct vec4 {
  float x, y, z, w;
};
struct uvec4 {
  uint x, y, z, w;
};
#endif

const uint kSceneMagic = 0x49464453u;  // "SDFI" in little-endian bytes
const uint kSceneVersion = 3u;

// Fixed-size stacks of the shader's evaluation loop. The encoder rejects, as a
// compile error, a scene whose program would need deeper ones.
const uint kValueStackSize = 16u;  // distances (and materials) waiting for an operator
const uint kPointStackSize = 16u;  // points saved by PUSH_* until the matching POP_*

const uint kMaterialWords = 2u;
const uint kLightWords = 3u;
const uint kLightDirectional = 0u;
const uint kLightPoint = 1u;

struct SceneHeader {
  uvec4 format;           // kSceneMagic, kSceneVersion, size of words[] in uvec4s, 0
  uvec4 counts;           // max_steps, materials, lights, instructions
  uvec4 sections;         // first word of: materials, lights, program; program size in words
  vec4 camera_position;   // xyz; w = tan(vertical fov / 2)
  vec4 camera_forward;    // unit vectors (ir::camera_basis); w = 0
  vec4 camera_right;
  vec4 camera_up;
  vec4 march;             // epsilon, max_distance, normal delta max(epsilon, 1e-4), step_scale
  vec4 background;        // rgb, 0
  vec4 ambient;           // rgb, 0
  vec4 quality;           // epsilon_pixels, omega (over-relaxation), softness, ao_distance
  uvec4 options;          // shadow_steps, normal estimator, shadow kind (ir/render_quality.h's order), ao_samples
};

// ---- Program
// A post-order walk of the SDF from the root. The machine has a current point
// p (starting at the shaded point), a stack of saved points, and a stack of
// values (a distance; in scene_material also a Material). Operands are
// evaluated in the IR's order, so materials are chosen and blended exactly as
// by the specialized shader.
//
// Primitives (opcodes as ir::Op's, 0..kOpLastPrimitive): push the primitive's
// distance at p, or at the head's transform of p (fusing a transform over a
// primitive into one instruction). aux = material index. Words: the transform
// (if any), then the primitive's parameters, ir::Node::params in order,
// packed four to a word.
const uint kOpSphere = 0u;
const uint kOpBox = 1u;
const uint kOpRoundBox = 2u;
const uint kOpBoxFrame = 3u;
const uint kOpTorus = 4u;
const uint kOpCappedTorus = 5u;
const uint kOpLink = 6u;
const uint kOpInfiniteCylinder = 7u;
const uint kOpCylinder = 8u;
const uint kOpRoundedCylinder = 9u;
const uint kOpCone = 10u;
const uint kOpCappedCone = 11u;
const uint kOpRoundCone = 12u;
const uint kOpPlane = 13u;
const uint kOpHexPrism = 14u;
const uint kOpTriPrism = 15u;
const uint kOpCapsule = 16u;
const uint kOpEllipsoid = 17u;
const uint kOpOctahedron = 18u;
const uint kOpPyramid = 19u;
const uint kOpLastPrimitive = 19u;

// A primitive's head.w: how p is transformed before the primitive sees it.
const uint kTransformNone = 0u;
const uint kTransformTranslate = 1u;  // 1 word: vec4(offset, distance scale): q = p + offset
const uint kTransformAffine = 2u;     // 4 words: vec4(row i of L, offset i) for i = 0..2, vec4(distance scale, 0, 0, 0)

// Binary: pop b, pop a, push op(a, b). Words: none, or vec4(k) / vec4(r) /
// vec4(r, steps) / vec4 of the two sizes. A smooth operator with k = 0 is
// encoded as the hard one.
const uint kOpUnion = 20u;
const uint kOpIntersect = 21u;
const uint kOpSubtract = 22u;
const uint kOpSmoothUnion = 23u;      // k
const uint kOpSmoothIntersect = 24u;  // k
const uint kOpSmoothSubtract = 25u;   // k
const uint kOpChamferUnion = 26u;     // r
const uint kOpStairsUnion = 27u;      // r, steps
const uint kOpColumnsUnion = 28u;     // r, columns
const uint kOpGrooveSubtract = 29u;   // depth, half width
const uint kOpTongueUnion = 30u;      // height, half width
const uint kOpLastBinary = 30u;

// Unary on the top value. Words: vec4 of the parameters.
const uint kOpRound = 31u;     // d - r
const uint kOpOnion = 32u;     // |d| - t
const uint kOpDisplace = 33u;  // d + a sin(f p.x) sin(f p.y) sin(f p.z): (a, f)

// Save p and move it into a child's frame. Words: vec4s of the parameters.
const uint kOpPushTranslate = 34u;  // vec4(offset, 0): p + offset
const uint kOpPushAffine = 35u;     // 3 words: vec4(row i of L, offset i)
const uint kOpPushElongate = 36u;   // vec4(h, 0)
const uint kOpPushTwist = 37u;      // vec4(rate, 0, 0, 0); aux = axis (0 x, 1 y, 2 z)
const uint kOpPushBend = 38u;       // vec4(rate, 0, 0, 0)
const uint kOpPushRepeat = 39u;     // vec4(period, 0), vec4(count, 0); 0 = not repeated / unlimited
const uint kOpPushMirror = 40u;     // vec4(flags, 0): 1 = that axis mirrored
const uint kOpPushPolar = 41u;      // vec4(sectors, 0, 0, 0); aux = axis (0 x, 1 y, 2 z)

// Restore the saved p.
const uint kOpPop = 42u;
const uint kOpPopScale = 43u;  // and multiply the top value by s: vec4(s, 0, 0, 0)
// Twist and bend's bounding-sphere guard (analysis/bounds.h): with the
// restored p, b = |p| - radius; the top value becomes b where b > threshold.
// vec4(radius, threshold, 0, 0).
const uint kOpPopGuard = 44u;

// Union early-out (-O): when the bounding sphere (vec4(centre, radius)) of
// the operands up to word aux cannot beat the running minimum on top of the
// value stack, |p - centre| - radius >= top, continue at word aux instead.
const uint kOpSkipUnlessCloser = 45u;

const uint kOpCount = 46u;

#ifdef __cplusplus
static_assert(sizeof(SceneHeader) == 12 * sizeof(uvec4));
}  // namespace sdfc::interp
#endif

#endif  // SDFC_INTERPRETER_LAYOUT_H
