// Delta debugging over a scene's syntax tree: a scene that fails is shrunk
// to one that still fails and from which no single step can be taken — drop
// a block (an object, a group, a light, a material...), drop a property,
// round a number (to 0, 1, or fewer digits) — each step kept only when the
// result still fails the same predicate. Edits are made on the text at the
// tree's spans, so the result is the user's own text, shortened.
#pragma once
#include <functional>
#include <string>

namespace sdfc::differential {

struct Reduction {
  std::string scene;
  int attempts = 0;  // predicate calls
  int accepted = 0;  // steps kept
};

// `still_fails(text)` must be true for `scene` itself (else nothing is done).
// `max_attempts` bounds the predicate calls.
Reduction reduce_scene(const std::string& scene, const std::function<bool(const std::string&)>& still_fails,
                       int max_attempts = 2000);

}  // namespace sdfc::differential
