// Polar repetition (hg_sdf's pModPolar): the plane about the origin cut into
// n equal sectors. Returns the angle that turns v into the sector centred on
// +x (angle 0): a whole number of sectors, so the turn is an exact rotation
// (rotate2) whose Jacobian is that rotation. Ties go to the sector
// counter-clockwise, as floor decides them. atan(0, 0) is undefined in GLSL:
// the origin, which every turn keeps, takes angle 0.
float polar_turn(vec2 v, float n) {
  float sector = 6.28318530717958647692 / n;
  float angle = (v.x != 0.0 || v.y != 0.0) ? atan(v.y, v.x) : 0.0;
  return -sector * floor(angle / sector + 0.5);
}
