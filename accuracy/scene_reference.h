// The CPU reference picture of a scene file, for a tool that compiles through
// the public API (sdfc-bench sweep): the file compiled as sdfc compiles it
// (the module the shader is made from, its live params at their defaults)
// and shaded converged in double precision (reference/shading.h). The
// tool never holds the IR.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "render_comparison.h"

namespace sdfc::accuracy {

struct SceneReference {
  std::string error;     // why there is no picture; the rest is then unset
  Image image;           // 8-bit sRGB and normals, as accuracy::compare reads them
  double pixel_angle = 0;  // 2 tan(fov / 2) / height: depth errors in pixel footprints
  std::size_t exhausted = 0, shadow_exhausted = 0;  // rays out of the reference's steps
};

// `quality`: knobs by their render { } names, over the file's (api::Options::quality).
SceneReference shade_scene_file(const std::string& path, const std::vector<std::pair<std::string, std::string>>& quality,
                                std::uint32_t width, std::uint32_t height, unsigned threads, double epsilon);

}  // namespace sdfc::accuracy
