// The colour at a hit p of a ray along rd, for both back ends: ambient
// (occluded where the scene has ambient occlusion), then Phong for every
// light, shadowed where it casts shadows. h: the normal step and shadow
// offset at p (tolerances.glsl); side: -1 for a ray that started inside a
// solid, whose normal then faces the viewer. Such a ray casts no shadow rays
// and takes no occlusion estimate: inside matter every shadow ray would be
// blocked and the field is negative all around, and the inside faces would
// show as one flat ambient colour.
// The scene provides, before or after this: scene_normal(), scene_material(),
// kAmbient, scene_light_count() and scene_light(i) with SDFC_LIGHTS,
// scene_shadow() with SDFC_SHADOWS, and with SDFC_AMBIENT_OCCLUSION
// occlusion_normal() (the direction occlusion samples along, given the
// shading normal n when there are lights). The specialized shader keeps only
// the sections its scene has, the interpreter every one (codegen::SceneFeatures).
uint scene_light_count();
#ifdef SDFC_LIGHTS
SceneLight scene_light(uint i);
#endif
#ifdef SDFC_SHADOWS
float scene_shadow(vec3 ro, vec3 rd, float max_t);
#endif
#ifdef SDFC_AMBIENT_OCCLUSION
vec3 occlusion_normal(vec3 p, float h, vec3 n);
#endif

vec3 shade(vec3 p, vec3 rd, float h, float side) {
  uint lights = scene_light_count();
  vec3 n = vec3(0.0, 1.0, 0.0);
  if (lights > 0u || pc.view_mode == kViewNormal) n = side * scene_normal(p, h);
  if (pc.view_mode == kViewNormal) return 0.5 * n + 0.5;
  Material mat = scene_material(p);
  vec3 color = kAmbient * mat.diffuse;
#ifdef SDFC_AMBIENT_OCCLUSION
  if (side > 0.0 && kAoSamples > 0u) color *= ambient_occlusion(p, occlusion_normal(p, h, n));
#endif
#ifdef SDFC_LIGHTS
  vec3 v = -rd;
#ifdef SDFC_SHADOWS
  vec3 shadow_origin = p + n * shadow_offset(p, h);
#endif
  // Unrolled where the count is a constant (the specialized shader: each
  // light with its constants folded in); a loop over the buffer otherwise.
  [[unroll]] for (uint i = 0u; i < lights; ++i) {
    SceneLight light = scene_light(i);
    vec3 l = light.vector;
    float max_t = kMaxDistance;
    if (!light.directional) {
      vec3 to_light = light.vector - p;
      max_t = length(to_light);
      l = to_light / max(max_t, 1e-20);
    }
    float lit = 1.0;
#ifdef SDFC_SHADOWS
    if (light.shadows && side > 0.0) lit = scene_shadow(shadow_origin, l, max_t);
#endif
    color += lit * phong(n, v, l, mat, light.radiance);
  }
#endif
  return color;
}
