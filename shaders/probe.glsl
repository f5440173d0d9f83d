// The field probe's entry point (the field-probe kernel, in place of
// march.glsl): the scene's distance, material and normal at points the host
// gives, for a mesher, a collision query or the differential tester. Expects
// scene_distance(), scene_material(), scene_normal() and tolerances.glsl
// before it.
//
// The output buffer holds two vec4 per point, point i = y * width + x. The
// host writes the query into the first: xyz = the point in shader
// coordinates (world minus the reflection's world_origin), w = the normal's
// difference step (<= 0: surface_delta's at that point). The shader replaces
// them with (distance, diffuse rgb) and (unit normal xyz, specular).

layout(local_size_x = kWorkgroupSizeX, local_size_y = kWorkgroupSizeY, local_size_z = 1) in;

void main() {
  uvec2 at = gl_GlobalInvocationID.xy;
  if (at.x >= pc.width || at.y >= pc.height) return;
  uint i = 2u * (at.y * pc.width + at.x);
  vec4 query = out_image.pixels[i];
  vec3 p = query.xyz;
  float h = query.w > 0.0 ? query.w : surface_delta(p, 0.0);
  float d = scene_distance(p);
  Material mat = scene_material(p);
  vec3 n = scene_normal(p, h);
  out_image.pixels[i] = vec4(d, mat.diffuse);
  out_image.pixels[i + 1u] = vec4(n, mat.specular);
}
