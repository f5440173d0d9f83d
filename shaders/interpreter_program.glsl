// The interpreter's loop over the program (interpreter.glsl), written once
// and spliced in twice (interpreter_shader.cpp): as scene_distance(), and
// with SDFC_INTERPRET_MATERIAL as scene_material(), where each value on the
// stack carries its material and the operators choose or blend them as the
// specialized shader's material function does. The top of the value stack
// lives in `top`; values[] holds the ones below it.
#ifdef SDFC_INTERPRET_MATERIAL
Material scene_material(vec3 p) {
  if (scene.header.counts.y == 1u) return scene_material_record(0u);
  Material materials[kValueStackSize];
  Material top_material = Material(vec3(0.0), 0.0, 1.0);
#else
float scene_distance(vec3 p) {
#endif
  float values[kValueStackSize];
  vec3 points[kPointStackSize];
  uint depth = 0u, saved = 0u;
  float top = 0.0;
  uint pc = scene.header.sections.z;
  uint end = pc + scene.header.sections.w;
  while (pc < end) {
    uvec4 head = scene.words[pc];
    uint at = pc + 1u;
    pc = at + head.y;
    uint op = head.x;
    if (op <= kOpLastPrimitive) {
#ifdef SDFC_INTERPRET_MATERIAL
      materials[depth] = top_material;
      top_material = scene_material_record(head.z);
#else
#ifdef SDFC_INSTRUMENTED
      g_primitive_evaluations += 1u;
#endif
#endif
      values[depth++] = top;
      top = interp_primitive(head, at, p);
      continue;
    }
    switch (op) {
      case kOpUnion:
      case kOpIntersect:
      case kOpSubtract:
      case kOpSmoothUnion:
      case kOpSmoothIntersect:
      case kOpSmoothSubtract:
      case kOpChamferUnion:
      case kOpStairsUnion:
      case kOpColumnsUnion:
      case kOpGrooveSubtract:
      case kOpTongueUnion: {
        --depth;
        vec4 k = head.y > 0u ? scene_vec4(at) : vec4(0.0);
#ifdef SDFC_INTERPRET_MATERIAL
        top_material = interp_combine_material(op, values[depth], top, k, materials[depth], top_material);
#endif
        top = interp_combine(op, values[depth], top, k);
        break;
      }
      case kOpRound:
      case kOpOnion:
      case kOpDisplace:
        top = interp_unary(op, top, scene_vec4(at), p);
        break;
      case kOpPushTranslate:
      case kOpPushAffine:
      case kOpPushElongate:
      case kOpPushTwist:
      case kOpPushBend:
      case kOpPushRepeat:
      case kOpPushMirror:
      case kOpPushPolar:
        points[saved++] = p;
        p = interp_move_point(head, at, p);
        break;
      case kOpPop:
        p = points[--saved];
        break;
      case kOpPopScale:
      case kOpPopGuard:
        p = points[--saved];
        top = interp_unary(op, top, scene_vec4(at), p);
        break;
      case kOpSkipUnlessCloser: {
#ifndef SDFC_INTERPRET_MATERIAL
#ifdef SDFC_INSTRUMENTED
        g_bound_tests += 1u;
#endif
#endif
        if (!sphere_may_beat(head, at, p, top)) pc = head.z;
        break;
      }
    }
  }
#ifdef SDFC_INTERPRET_MATERIAL
  return top_material;
#else
  return top;
#endif
}
