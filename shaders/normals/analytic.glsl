// Analytic normals: the gradient scene_gradient() carries through the scene
// by the chain rule (codegen/gradient_emitter.h), one evaluation; h is the
// step of the primitives it differences alone.
vec3 normal_analytic(vec3 p, float h) {
  vec3 g = scene_gradient(p, h).yzw;
  float len = length(g);
  return len > 0.0 ? g / len : vec3(0.0, 1.0, 0.0);
}
