// The benchmark's scenes, generated as .sdf text so that a run is
// reproducible from its output folder alone (each scene is written there).
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sdfc::bench {

struct Scene {
  std::string name;         // "seed", "grid64", ...
  std::string description;  // one line
  std::string source;       // the .sdf text
  int primitives = 0;       // primitive objects written in the file (a repeated one counts once)
  bool grid = false;        // one of the gridN family plotted against primitive count
};

// The default set, in report order.
std::vector<std::string> default_scene_names();

// "seed", "repetition", "smooth_blobs", "gridN" for any N in 1..65536
// (N mixed primitives on a floor plane), "scatterN" (N primitives at random
// places, rotations and sizes, some in smooth-blended clusters), "city"
// (dense towers, sparse houses, thin lamp posts), "blendN" (N spheres in one list with
// a smooth blend in its middle) or "lightsN" (the seed scene lit by N point
// lights), the last two for compile-time scaling; nullopt for any other name.
std::optional<Scene> make_scene(std::string_view name);

// A small scene that is none of the above: compiled and turned into a
// pipeline once before measuring, so that glslang's one-time initialization
// and the driver's first-pipeline costs are not charged to the first scene.
Scene warm_up_scene();

}  // namespace sdfc::bench
