// "More than one pixel off": a pixel of one image agrees with another image
// when some pixel within one pixel of it there (its 3x3 neighbourhood) shows
// the same thing. So a silhouette moved by under a pixel is not a
// difference, and anything worse is.
#pragma once
#include <cstddef>
#include <vector>

#include "renderer.h"
#include "tracer.h"

namespace sdfc::extremes {

struct Agreement {
  std::size_t pixels = 0;  // pixels compared
  std::size_t off = 0;     // pixels with no agreeing pixel within one pixel
  std::vector<bool> off_mask;  // per pixel of the frame, whether it is one of those
  double fraction() const { return pixels ? double(off) / double(pixels) : 0; }
};

// A GPU frame in the normal view (rgb = 0.5 n + 0.5, w = t) against the
// converged reference traced from `module`: hit or miss alike, depth within
// 1 % + 4 hit tolerances (the module's, at that depth: epsilon_pixels grows
// it with t, so a hit anywhere in the wider band is the same surface), and
// normals within 18 degrees.
// `normal_defined`, when not empty, is per pixel whether the reference's
// normal is steady at the estimator's scale: elsewhere (a crease within the
// difference step) only the hit and the depth are compared.
// `skipped`, when not empty, is per pixel whether to leave it out (counted
// in neither `pixels` nor `off`): a ray the frame's march ran out of steps
// on, shaded at its closest approach by design and warned of.
Agreement agree_with_reference(const rt::Frame& normals, const reference::TraceImage& cpu, const ir::Module& module,
                               const std::vector<bool>& normal_defined = {}, const std::vector<bool>& skipped = {});

// Two shaded GPU frames: hit or miss alike and every colour channel within 0.05.
Agreement agree_in_colour(const rt::Frame& a, const rt::Frame& b);

}  // namespace sdfc::extremes
