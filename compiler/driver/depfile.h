// A Make-style depfile ("target: scene.sdf included.sdf ..."), as gcc -MD and
// glslc write them, for build systems (Ninja, Make, CMake's DEPFILE).
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace sdfc {

// One rule: `target` depends on the scene and every file it included.
// Spaces, '#' and '$' in names are escaped as Make and Ninja read them.
std::string make_depfile(std::string_view target, std::string_view scene, const std::vector<std::string>& included);

}  // namespace sdfc
