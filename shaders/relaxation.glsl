// Over-relaxed sphere tracing (kOverRelaxation = omega > 1; Keinert et al.
// 2014, "Enhanced Sphere Tracing"), shared by the primary march and hard
// shadow rays. Each step is omega × the safe radius. The step is safe as long
// as the sphere at the new point overlaps the last one (their radii sum to at
// least the step); where they do not, a surface may lie in the gap, so the
// march goes back to the last point's own sphere and continues unrelaxed
// until the field grows again (the ray has passed what stopped it). A point
// reached by a failed step is never taken as a hit. With kOverRelaxation = 1
// every branch here folds away.
struct Relaxation {
  float omega;
  float last_radius;  // the last point's safe step, d * kStepScale
  float last_step;    // the step that led here
};

Relaxation start_relaxation() { return Relaxation(kOverRelaxation, 0.0, 0.0); }

// At a new point with safe step `radius`: true when the step that led here
// was unsafe, and then t is moved back to the last point's safe step.
bool step_failed(inout Relaxation r, inout float t, float radius) {
  if (!(kOverRelaxation > 1.0 && r.omega > 1.0 && radius + r.last_radius < r.last_step)) return false;
  t -= r.last_step - r.last_radius;
  r.omega = 1.0;
  r.last_step = 0.0;
  return true;
}

// The step to take from a point whose safe step is `radius`.
float next_step(inout Relaxation r, float radius) {
  if (kOverRelaxation > 1.0 && radius > r.last_radius) r.omega = kOverRelaxation;
  r.last_radius = radius;
  r.last_step = kOverRelaxation > 1.0 ? radius * r.omega : radius;
  return r.last_step;
}

// t has passed `limit`: true when that was a relaxed step whose safe part
// ends before it (a surface may lie between), and then t is moved back.
bool overshot(inout Relaxation r, inout float t, float limit) {
  if (!(kOverRelaxation > 1.0 && r.omega > 1.0 && t - (r.last_step - r.last_radius) <= limit)) return false;
  t -= r.last_step - r.last_radius;
  r.omega = 1.0;
  r.last_step = 0.0;
  return true;
}
