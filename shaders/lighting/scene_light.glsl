// A light as shade() reads it, from the specialized shader's constants or
// the interpreter's buffer. `vector`: towards the light for a directional one,
// the position for a point light; `radiance`: colour times intensity.
struct SceneLight {
  bool directional;
  bool shadows;
  vec3 vector;
  vec3 radiance;
};
