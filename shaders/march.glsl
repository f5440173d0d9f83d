// Sphere tracing and the kernel entry point. Expects the generated constants
// (kCamera*, kEpsilon, kMaxSteps, kMaxDistance, kNormalDelta, kBackground) and
// scene_distance(), shade() before it.

layout(local_size_x = kWorkgroupSizeX, local_size_y = kWorkgroupSizeY, local_size_z = 1) in;

layout(std430, binding = kOutputBinding) writeonly buffer Output {
  vec4 pixels[];
} out_image;

// Pixel centre → unit ray direction; pixel (0, 0) is the top-left corner.
vec3 camera_ray(uvec2 pixel) {
  vec2 resolution = vec2(pc.width, pc.height);
  vec2 ndc = (vec2(pixel) + 0.5) / resolution * 2.0 - 1.0;
  float aspect = resolution.x / resolution.y;
  return normalize(kCameraForward + (ndc.x * aspect * kTanHalfFov) * kCameraRight -
                   (ndc.y * kTanHalfFov) * kCameraUp);
}

// Distance t along the ray to the first point closer than kEpsilon to a
// surface, or -1 when the ray leaves kMaxDistance or runs out of steps.
float march(vec3 ro, vec3 rd) {
  float t = 0.0;
  for (uint i = 0u; i < kMaxSteps; ++i) {
    float d = scene_distance(ro + rd * t);
    if (d < kEpsilon) return t;
    t += d * kStepScale;
    if (t > kMaxDistance) break;
  }
  return -1.0;
}

// Central differences (the seed's equation 2). A zero gradient (a crease or a
// centre) gives "up" rather than NaN. A loop that is not unrolled, so the
// driver inlines scene_distance() here once rather than six times: on the
// NVIDIA driver pipeline creation grows with every inlined copy (grid256:
// 22 s with eight copies in the shader). g[axis] = d(p + h) - d(p - h), as
// written out, to the bit (0 + a = a, a + -b = a - b).
vec3 scene_normal(vec3 p) {
  vec3 g = vec3(0.0);
  [[dont_unroll]] for (int i = 0; i < 6; ++i) {
    int axis = i >> 1;
    float side = (i & 1) == 0 ? 1.0 : -1.0;
    vec3 offset = vec3(0.0);
    offset[axis] = side * kNormalDelta;
    g[axis] += side * scene_distance(p + offset);
  }
  float len = length(g);
  return len > 0.0 ? g / len : vec3(0.0, 1.0, 0.0);
}

void main() {
  uvec2 pixel = gl_GlobalInvocationID.xy;
  if (pixel.x >= pc.width || pixel.y >= pc.height) return;
  vec3 rd = camera_ray(pixel);
  float t = march(kCameraPosition, rd);
  vec3 color = pc.view_mode == kViewShaded ? kBackground : vec3(0.0);
  if (t >= 0.0 && pc.view_mode == kViewShaded) color = shade(kCameraPosition + rd * t, rd);
#ifdef SDFC_INSTRUMENTED
  color = vec3(float(g_primitive_evaluations), float(g_bound_tests), 0.0);
#endif
  out_image.pixels[pixel.y * pc.width + pixel.x] = vec4(color, t);
}
