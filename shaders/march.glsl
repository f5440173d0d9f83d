// Sphere tracing and the kernel entry point. Expects the generated constants
// (kCamera*, kEpsilon, kEpsilonPixels, kMaxSteps, kMaxDistance, kNormalDelta,
// kStepScale, kOverRelaxation, kBackground, kRaysMayStartInside, kLiveCamera),
// tolerances.glsl, scene_distance() and shade() before it.

layout(local_size_x = kWorkgroupSizeX, local_size_y = kWorkgroupSizeY, local_size_z = 1) in;

// The scene's camera, or the one a viewer pushes (interface.h) in a shader
// built for one (kLiveCamera): a uniform branch, folded away elsewhere.
struct Camera {
  vec3 position;
  vec3 forward;
  vec3 right;
  vec3 up;
  float tan_half_fov;
};

Camera frame_camera() {
  if (kLiveCamera && pc.live_tan_half_fov > 0.0)
    return Camera(vec3(pc.live_right.w, pc.live_up.w, pc.live_forward.w), pc.live_forward.xyz, pc.live_right.xyz,
                  pc.live_up.xyz, pc.live_tan_half_fov);
  return Camera(kCameraPosition, kCameraForward, kCameraRight, kCameraUp, kTanHalfFov);
}

// Pixel centre → unit ray direction; pixel (0, 0) is the top-left corner.
vec3 camera_ray(Camera cam, uvec2 pixel) {
  vec2 resolution = vec2(pc.width, pc.height);
  vec2 ndc = (vec2(pixel) + 0.5) / resolution * 2.0 - 1.0;
  float aspect = resolution.x / resolution.y;
  return normalize(cam.forward + (ndc.x * aspect * cam.tan_half_fov) * cam.right -
                   (ndc.y * cam.tan_half_fov) * cam.up);
}

struct MarchResult {
  float t;         // hit distance; -1 when the ray left kMaxDistance
  float side;      // 1 for a ray that started outside every solid, -1 inside
  bool exhausted;  // out of steps: t is then the closest approach
  uint steps;      // scene_distance() evaluations the march took
};

// Sphere tracing from ro along unit rd. The field's sign where the ray starts
// picks its side: a ray that starts inside a solid marches -d to the surface
// from within, so a camera inside an object sees the inside, not one colour.
// A camera on a surface decides a few normal steps along the ray. A ray that
// runs out of steps returns the point where it came closest (the smallest
// distance seen): it is shaded there and counted, never drawn as background.
// Steps are over-relaxed by kOverRelaxation (relaxation.glsl).
MarchResult march(vec3 ro, vec3 rd) {
  MarchResult r = MarchResult(0.0, 1.0, false, 0u);
  float t = 0.0;
  float closest = 3.0e38;
  bool sided = false;
  float reach = reach_of(ro);
  Relaxation relax = start_relaxation();
  for (uint i = 0u; i < kMaxSteps; ++i) {
    r.steps = i + 1u;
    float d = r.side * scene_distance(ro + rd * t);
    float tolerance = hit_tolerance(reach + t, t);
    if (kRaysMayStartInside && !sided) {
      if (t == 0.0 && abs(d) < tolerance) {
        t = 4.0 * max(tolerance, kNormalDelta);
        continue;
      }
      if (d < 0.0) {
        r.side = -1.0;
        d = -d;
      }
      sided = true;
    }
    if (step_failed(relax, t, d * kStepScale)) continue;
    if (d < tolerance) {
      r.t = t;
      return r;
    }
    if (d < closest) {
      closest = d;
      r.t = t;
    }
    t += next_step(relax, d * kStepScale);
    if (t > kMaxDistance) {
      if (overshot(relax, t, kMaxDistance)) continue;
      r.t = -1.0;
      return r;
    }
  }
  r.exhausted = true;
  return r;
}

void main() {
  uvec2 pixel = gl_GlobalInvocationID.xy;
  if (pixel.x >= pc.width || pixel.y >= pc.height) return;
  Camera cam = frame_camera();
  g_pixel_angle = 2.0 * cam.tan_half_fov / float(pc.height);
  vec3 rd = camera_ray(cam, pixel);
  MarchResult hit = march(cam.position, rd);
  g_hit_t = hit.t;
  if (hit.exhausted) atomicAdd(out_image.stats[kStatPrimaryExhausted], 1u);
  bool unlit = pc.view_mode == kViewDistance || pc.view_mode == kViewSteps;
  vec3 color = unlit ? vec3(0.0) : kBackground;
  if (pc.view_mode == kViewSteps) color.r = float(hit.steps);
  if (hit.t >= 0.0 && !unlit) {
    vec3 p = cam.position + rd * hit.t;
    color = shade(p, rd, surface_delta(p, hit.t), hit.side);
    if (hit.exhausted && pc.view_mode == kViewExhausted) color = vec3(1.0, 0.0, 1.0);
  }
#ifdef SDFC_INSTRUMENTED
  color = vec3(float(g_primitive_evaluations), float(g_bound_tests), 0.0);
#endif
  out_image.pixels[pixel.y * pc.width + pixel.x] = vec4(color, hit.t);
}
