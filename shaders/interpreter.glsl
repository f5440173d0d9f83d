// The generic scene interpreter: one shader for every scene. It reads the
// scene from the storage buffer at kSceneBinding (layout and opcodes in
// interpreter_layout.h, written by compiler/backend/interpreter/
// scene_encoding.cpp) and evaluates the SDF with a loop and a switch per
// instruction. Expects, before it: interface.h, interpreter_layout.h,
// material.glsl, material_mix.glsl, ops/*.glsl and every sdf/*.glsl; after it:
// tolerances.glsl, normals/*.glsl, lighting/*.glsl and march.glsl, which read
// the scene constants through the macros below and are the very code the
// specialized shader uses.

layout(std430, binding = kSceneBinding) restrict readonly buffer Scene {
  SceneHeader header;
  uvec4 words[];
} scene;

// The constants the specialized shader bakes in are read from the header
// instead (codegen/scene_constants.h writes their #defines before this file).
#define kRaysMayStartInside true
#define kLiveCamera true

vec4 scene_vec4(uint word) { return uintBitsToFloat(scene.words[word]); }

Material scene_material_record(uint index) {
  uint at = scene.header.sections.x + index * kMaterialWords;
  vec4 a = scene_vec4(at);
  return Material(a.xyz, a.w, scene_vec4(at + 1u).x);
}

// A primitive's distance at p. `at` is its first parameter word; a fused
// transform (head.w) comes first.
float interp_primitive(uvec4 head, uint at, vec3 p) {
  float scale = 1.0;
  if (head.w == kTransformTranslate) {
    vec4 t = scene_vec4(at);
    p = p + t.xyz;
    scale = t.w;
    at += 1u;
  } else if (head.w == kTransformAffine) {
    vec4 r0 = scene_vec4(at), r1 = scene_vec4(at + 1u), r2 = scene_vec4(at + 2u);
    p = vec3(dot(r0.xyz, p), dot(r1.xyz, p), dot(r2.xyz, p)) + vec3(r0.w, r1.w, r2.w);
    scale = scene_vec4(at + 3u).x;
    at += 4u;
  }
  vec4 a = scene_vec4(at);
  float d = 0.0;
  switch (head.x) {
    case kOpSphere: d = sd_sphere(p, a.x); break;
    case kOpBox: d = sd_box(p, a.xyz); break;
    case kOpRoundBox: d = sd_round_box(p, a.xyz, a.w); break;
    case kOpBoxFrame: d = sd_box_frame(p, a.xyz, a.w); break;
    case kOpTorus: d = sd_torus(p, a.xy); break;
    case kOpCappedTorus: d = sd_capped_torus(p, a.zw, a.x, a.y); break;
    case kOpLink: d = sd_link(p, a.x, a.y, a.z); break;
    case kOpInfiniteCylinder: d = sd_infinite_cylinder(p, a.x); break;
    case kOpCylinder: d = sd_cylinder(p, a.x, a.y); break;
    case kOpRoundedCylinder: d = sd_rounded_cylinder(p, a.x, a.y, a.z); break;
    case kOpCone: d = sd_cone(p, a.x, a.y); break;
    case kOpCappedCone: d = sd_capped_cone(p, a.x, a.y, a.z); break;
    case kOpRoundCone: d = sd_round_cone(p, a.x, a.y, a.z, a.w, scene_vec4(at + 1u).xy); break;
    case kOpPlane: d = sd_plane(p, a.xyz); break;
    case kOpHexPrism: d = sd_hex_prism(p, a.xy); break;
    case kOpTriPrism: d = sd_tri_prism(p, a.xy); break;
    case kOpCapsule: d = sd_capsule(p, a.x, a.y); break;
    case kOpEllipsoid: d = sd_ellipsoid(p, a.xyz); break;
    case kOpOctahedron: d = sd_octahedron(p, a.x); break;
    case kOpPyramid: d = sd_pyramid(p, a.x, a.y); break;
  }
  return d * scale;
}

// Binary operators on distances; k is the parameter word (unused by the hard ones).
float interp_combine(uint op, float a, float b, vec4 k) {
  switch (op) {
    case kOpUnion: return min(a, b);
    case kOpIntersect: return max(a, b);
    case kOpSubtract: return max(a, -b);
    case kOpSmoothUnion: return smooth_min(a, b, k.x);
    case kOpSmoothIntersect: return -smooth_min(-a, -b, k.x);
    case kOpSmoothSubtract: return -smooth_min(-a, b, k.x);
    case kOpChamferUnion: return chamfer_union(a, b, k.x);
    case kOpStairsUnion: return stairs_union(a, b, k.x, k.y);
    case kOpColumnsUnion: return columns_union(a, b, k.x, k.y);
    case kOpGrooveSubtract: return groove_subtract(a, b, k.x, k.y);
    case kOpTongueUnion: return tongue_union(a, b, k.x, k.y);
  }
  return a;
}

// The material of op(a, b): the hard operators pick an operand's, the smooth
// ones blend with the distances' weight, groove and tongue keep a's (as
// sdf_emitter.cpp).
Material interp_combine_material(uint op, float a, float b, vec4 k, Material ma, Material mb) {
  switch (op) {
    case kOpUnion:
    case kOpChamferUnion:
    case kOpStairsUnion:
    case kOpColumnsUnion: return a <= b ? ma : mb;
    case kOpIntersect: return a >= b ? ma : mb;
    case kOpSubtract: return a >= -b ? ma : mb;
    case kOpSmoothUnion: return mix_material(mb, ma, smooth_weight(a, b, k.x));
    case kOpSmoothIntersect: return mix_material(mb, ma, smooth_weight(-a, -b, k.x));
    case kOpSmoothSubtract: return mix_material(mb, ma, smooth_weight(-a, b, k.x));
  }
  return ma;
}

// The PUSH_* instructions: p in the child's frame.
vec3 interp_move_point(uvec4 head, uint at, vec3 p) {
  vec4 a = scene_vec4(at);
  vec3 q = p;
  switch (head.x) {
    case kOpPushTranslate: q = p + a.xyz; break;
    case kOpPushAffine: {
      vec4 r1 = scene_vec4(at + 1u), r2 = scene_vec4(at + 2u);
      q = vec3(dot(a.xyz, p), dot(r1.xyz, p), dot(r2.xyz, p)) + vec3(a.w, r1.w, r2.w);
      break;
    }
    case kOpPushElongate: q = p - clamp(p, -a.xyz, a.xyz); break;
    case kOpPushTwist:
      // The planes of sdf_emitter.cpp: each slice turns as `rotate` turns it.
      if (head.z == 0u) q.zy = rotate2(p.zy, a.x * p.x);
      else if (head.z == 1u) q.xz = rotate2(p.xz, a.x * p.y);
      else q.yx = rotate2(p.yx, a.x * p.z);
      break;
    case kOpPushBend: q.yx = rotate2(p.yx, a.x * p.x); break;
    case kOpPushRepeat: {
      vec4 n = scene_vec4(at + 1u);
      if (a.x != 0.0) q.x = n.x == 0.0 ? repeat_axis(p.x, a.x) : repeat_axis_limited(p.x, a.x, n.x);
      if (a.y != 0.0) q.y = n.y == 0.0 ? repeat_axis(p.y, a.y) : repeat_axis_limited(p.y, a.y, n.y);
      if (a.z != 0.0) q.z = n.z == 0.0 ? repeat_axis(p.z, a.z) : repeat_axis_limited(p.z, a.z, n.z);
      break;
    }
    case kOpPushMirror: q = vec3(a.x != 0.0 ? abs(p.x) : p.x, a.y != 0.0 ? abs(p.y) : p.y, a.z != 0.0 ? abs(p.z) : p.z); break;
    case kOpPushPolar:
      if (head.z == 0u) q.yz = rotate2(p.yz, polar_turn(p.yz, a.x));
      else if (head.z == 1u) q.xz = rotate2(p.xz, polar_turn(p.xz, a.x));
      else q.xy = rotate2(p.xy, polar_turn(p.xy, a.x));
      break;
  }
  return q;
}

// The unary instructions and the POP_* ones' effect on the top value d; p is
// the current point (after a POP, the restored one).
float interp_unary(uint op, float d, vec4 k, vec3 p) {
  switch (op) {
    case kOpRound: return d - k.x;
    case kOpOnion: return abs(d) - k.x;
    case kOpDisplace: return d + k.x * (sin(k.y * p.x) * sin(k.y * p.y) * sin(k.y * p.z));
    case kOpPopScale: return d * k.x;
    case kOpPopGuard: {
      float outside = length(p) - k.x;
      return outside > k.y ? outside : d;
    }
  }
  return d;
}

// The distance at p: the program run on a stack machine. The top of the value
// stack lives in `top`; values[] holds the ones below it.
// kOpSkipUnlessCloser: whether the operands it guards may beat `best` at p.
// A second word is a value floor f < 1 (analysis/bounds.h): their value is
// at least f times the sphere's distance outside it, as in the specialized
// shader's early-outs (codegen/point_expressions.cpp, sphere_may_beat).
bool sphere_may_beat(uvec4 head, uint at, vec3 p, float best) {
  vec4 s = scene_vec4(at);
  float d = length(p - s.xyz) - s.w;
  if (head.y < 2u) return d < best;
  return d * scene_vec4(at + 1u).x < max(best, 0.0);
}

// scene_distance() and scene_material() are interpreter_program.glsl, spliced
// in twice after this file (interpreter_shader.cpp): one loop over the program.
float scene_distance(vec3 p);
Material scene_material(vec3 p);

// The estimator the header names (normals/*.glsl, the very code the
// specialized shader includes one of).
vec3 normal_central(vec3 p, float h);
vec3 normal_forward(vec3 p, float h);
vec3 normal_tetrahedral(vec3 p, float h);
vec3 scene_normal(vec3 p, float h) {
  uint estimator = scene.header.options.y;
  if (estimator == 1u) return normal_forward(p, h);
  if (estimator == 2u) return normal_tetrahedral(p, h);
  return normal_central(p, h);
}

// What lighting/shade.glsl reads (the specialized shader has them as
// constants): the lights in the buffer, hard or soft shadows as the header
// says, occlusion when it asks for samples. Every section of shade() is kept
// (codegen::SceneFeatures).
float hard_shadow(vec3 ro, vec3 rd, float max_t);
float soft_shadow(vec3 ro, vec3 rd, float max_t);

uint scene_light_count() { return scene.header.counts.z; }
SceneLight scene_light(uint i) {
  uint at = scene.header.sections.y + i * kLightWords;
  uvec4 info = scene.words[at];
  return SceneLight(info.x == kLightDirectional, info.y != 0u, scene_vec4(at + 1u).xyz, scene_vec4(at + 2u).xyz);
}
float scene_shadow(vec3 ro, vec3 rd, float max_t) {
  return scene.header.options.z == 1u ? soft_shadow(ro, rd, max_t) : hard_shadow(ro, rd, max_t);
}
vec3 occlusion_normal(vec3 p, float h, vec3 n) { return scene_light_count() > 0u ? n : scene_normal(p, h); }
