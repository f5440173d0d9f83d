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

// The operators: X(Name, opcode, text name), one table for the encoder, its
// names (the disassembly, scene_encoding.cpp), these constants and the test
// that the shader handles each (tests/interpreter/encoding_test.cpp).
//
// Binary (20-30): pop b, pop a, push op(a, b). Words: none, or vec4(k) /
// vec4(r) / vec4(r, steps or columns) / vec4 of the two sizes (groove: depth,
// half width; tongue: height, half width). A smooth operator with k = 0 is
// encoded as the hard one.
// Unary (31-33) on the top value. Words: vec4 of the parameters: round
// d - r, onion |d| - t, displace d + a sin(f p.x) sin(f p.y) sin(f p.z): (a, f).
// Push (34-41): save p and move it into a child's frame. Words: vec4s of the
// parameters: translate vec4(offset, 0): p + offset; affine 3 words vec4(row
// i of L, offset i); elongate vec4(h, 0); twist vec4(rate, 0, 0, 0), aux =
// axis (0 x, 1 y, 2 z); bend vec4(rate, 0, 0, 0); repeat vec4(period, 0),
// vec4(count, 0), 0 = not repeated / unlimited; mirror vec4(flags, 0), 1 =
// that axis mirrored; polar vec4(sectors, 0, 0, 0), aux = axis.
// Pop (42-44): restore the saved p; pop_scale then multiplies the top value
// by s: vec4(s, 0, 0, 0); pop_guard is twist and bend's bounding-sphere guard
// (analysis/bounds.h): with the restored p, b = |p| - radius, and the top
// value becomes b where b > threshold: vec4(radius, threshold, 0, 0).
// skip_unless_closer (45), the union early-out (-O): when the bounding sphere
// (vec4(centre, radius)) of the operands up to word aux cannot beat the
// running minimum on top of the value stack, floor · (|p - centre| - radius)
// >= top (vec4(floor, 0, 0, 0) second), continue at word aux instead.
#define SDFC_INTERPRETER_OPERATORS(X)              \
  X(Union, 20u, union)                             \
  X(Intersect, 21u, intersect)                     \
  X(Subtract, 22u, subtract)                       \
  X(SmoothUnion, 23u, smooth_union)                \
  X(SmoothIntersect, 24u, smooth_intersect)        \
  X(SmoothSubtract, 25u, smooth_subtract)          \
  X(ChamferUnion, 26u, chamfer_union)              \
  X(StairsUnion, 27u, stairs_union)                \
  X(ColumnsUnion, 28u, columns_union)              \
  X(GrooveSubtract, 29u, groove_subtract)          \
  X(TongueUnion, 30u, tongue_union)                \
  X(Round, 31u, round)                             \
  X(Onion, 32u, onion)                             \
  X(Displace, 33u, displace)                       \
  X(PushTranslate, 34u, push_translate)            \
  X(PushAffine, 35u, push_affine)                  \
  X(PushElongate, 36u, push_elongate)              \
  X(PushTwist, 37u, push_twist)                    \
  X(PushBend, 38u, push_bend)                      \
  X(PushRepeat, 39u, push_repeat)                  \
  X(PushMirror, 40u, push_mirror)                  \
  X(PushPolar, 41u, push_polar)                    \
  X(Pop, 42u, pop)                                 \
  X(PopScale, 43u, pop_scale)                      \
  X(PopGuard, 44u, pop_guard)                      \
  X(SkipUnlessCloser, 45u, skip_unless_closer)

#define SDFC_OPCODE_CONSTANT(name, opcode, text) const uint kOp##name = opcode;
SDFC_INTERPRETER_OPERATORS(SDFC_OPCODE_CONSTANT)
#undef SDFC_OPCODE_CONSTANT
const uint kOpLastBinary = 30u;
const uint kOpCount = 46u;

#ifdef __cplusplus
static_assert(sizeof(SceneHeader) == 12 * sizeof(uvec4));
}  // namespace sdfc::interp
#endif

#endif  // SDFC_INTERPRETER_LAYOUT_H
