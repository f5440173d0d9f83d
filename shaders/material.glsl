// Per-object surface properties for the Phong model.
struct Material {
  vec3 diffuse;
  float specular;
  float shininess;
};
