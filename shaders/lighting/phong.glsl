// Phong reflection for one light: diffuse + specular (ambient is added once).
// n: unit normal, v: unit vector to the eye, l: unit vector to the light.
vec3 phong(vec3 n, vec3 v, vec3 l, Material m, vec3 radiance) {
  float n_dot_l = dot(n, l);
  if (n_dot_l <= 0.0) return vec3(0.0);
  vec3 r = reflect(-l, n);
  float spec = m.specular * pow(max(dot(r, v), 0.0), m.shininess);
  return radiance * (m.diffuse * n_dot_l + vec3(spec));
}
