// Smooth operators blend materials with the weight they blend distances with.
Material mix_material(Material a, Material b, float t) {
  return Material(mix(a.diffuse, b.diffuse, t), mix(a.specular, b.specular, t), mix(a.shininess, b.shininess, t));
}
