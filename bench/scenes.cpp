#include "scenes.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

namespace sdfc::bench {
namespace {

// A fixed hash (not std::hash: the scenes must be the same everywhere).
std::uint32_t mix(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

// Deterministic value in [0, 1) from an index and a stream number.
double unit(std::uint32_t index, std::uint32_t stream) {
  return static_cast<double>(mix(index * 0x9e3779b9U + stream * 0x85ebca6bU + 1) >> 8) / double(1u << 24);
}

const char* const kSeed = R"(# seed: the seed's typical scene. A few primitives, the three CSG operators
# (as examples/csg_operators.sdf), a smooth union (as examples/blends.sdf),
# one directional light with hard shadows.
camera { position 0 6 -15; target 0 -0.3 0; fov 45 }
render { background 0.55 0.65 0.8 }
ambient 0.1 0.1 0.12

material box_red { diffuse 0.85 0.2 0.15 }
material sphere_blue { diffuse 0.2 0.4 0.9 }
material floor { diffuse 0.5 0.5 0.5; specular 0.05 }

directional_light { direction -0.4 -1 0.5; shadows on }

plane { position 0 -1 0; material floor }

box {
  size 1.6
  position -4.5 0 0
  material box_red
  union sphere { radius 1; position 0.6 0.6 -0.6; material sphere_blue }
}
box {
  size 1.6
  position -1.5 0 0
  material box_red
  intersect sphere { radius 1; position 0.6 0.6 -0.6; material sphere_blue }
}
box {
  size 1.6
  position 1.5 0 0
  material box_red
  subtract sphere { radius 1; position 0.6 0.6 -0.6; material sphere_blue }
}
box {
  size 1.4
  position 4.5 0 0
  material box_red
  sphere { radius 0.9; position 0.7 0.6 -0.6; material sphere_blue; blend smooth 1 }
}
)";

const char* const kRepetition = R"(# repetition: as examples/repetition.sdf (seed figure 9). One torus repeated
# forever with period 3 along x and z (domain repetition), directional light
# with shadows.
camera { position 0 5 -9; target 0 0 6; fov 55 }
render { max_steps 256; max_distance 80; background 0.6 0.7 0.85 }
ambient 0.15 0.15 0.18

material gold { diffuse 0.9 0.65 0.2; specular 0.9; shininess 96 }

directional_light { direction -0.5 -1 0.3; shadows on }

torus {
  radius 0.9
  tube 0.3
  repeat 3 0 3
  material gold
}
)";

// The materials the grid cycles through.
constexpr const char* kGridMaterials[] = {"red", "gold", "jade", "blue", "white", "plum"};

// The grid's and the scatter's floor, materials, light and plane.
const char* const kFloorMaterialsAndLight =
    "material floor { diffuse 0.55 0.55 0.5; specular 0.05; shininess 4 }\n"
    "material red { diffuse 0.85 0.15 0.1; specular 0.6; shininess 64 }\n"
    "material gold { diffuse 0.9 0.65 0.2; specular 0.9; shininess 96 }\n"
    "material jade { diffuse 0.2 0.7 0.45; specular 0.3; shininess 16 }\n"
    "material blue { diffuse 0.2 0.35 0.9; specular 0.5; shininess 32 }\n"
    "material white { diffuse 0.9 0.9 0.88; specular 0.2; shininess 8 }\n"
    "material plum { diffuse 0.55 0.2 0.6; specular 0.4; shininess 48 }\n\n"
    "directional_light { direction -0.5 -1 0.35; color 1 0.96 0.9; shadows on }\n\n"
    "plane { material floor }\n";

std::string grid_source(int count) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  const double spacing = 2.4;
  const double half = (side - 1) * spacing / 2 + 1.0;  // half the grid's width, objects included
  // Looking down at about 40 degrees from a distance that fits the grid's near
  // corners into a 50 degree field of view at a square aspect.
  const double distance = 2.75 * half + 4;
  const double cam_y = 0.62 * distance, cam_z = -0.78 * distance;
  const double far = std::hypot(cam_y, -cam_z + half * 1.5, half * 1.5) * 1.2 + 10;

  std::string s = fmt::format(
      "# grid{0}: {0} mixed primitives (spheres, boxes, tori, rounded boxes) in a {1}x{1} grid\n"
      "# on a floor plane, {2} materials, one directional light with shadows.\n"
      "camera {{ position 0 {3:.3f} {4:.3f}; target 0 0 {5:.3f}; fov 50 }}\n"
      "render {{ max_steps 192; max_distance {6:.0f}; background 0.55 0.65 0.8 }}\n"
      "ambient 0.12 0.12 0.15\n\n{7}",
      count, side, std::size(kGridMaterials), cam_y, cam_z, -0.12 * half, far, kFloorMaterialsAndLight);
  const int materials = static_cast<int>(std::size(kGridMaterials));
  for (int i = 0; i < count; ++i) {
    const int row = i / side, col = i % side;
    const double x = (col - (side - 1) / 2.0) * spacing;
    const double z = (row - (side - 1) / 2.0) * spacing;
    const double size = 0.85 + 0.3 * unit(i, 1);  // 0.85 .. 1.15
    const int yaw = static_cast<int>(unit(i, 2) * 90);
    const char* material = kGridMaterials[(i + row) % materials];
    switch ((i + 2 * row) % 4) {  // shifted per row, so columns are mixed too
      case 0:
        s += fmt::format("sphere {{ radius {0:.3f}; position {1:.2f} {0:.3f} {2:.2f}; material {3} }}\n",
                         0.7 * size, x, z, material);
        break;
      case 1:
        s += fmt::format("box {{ size {0:.3f}; rotate 0 {1} 0; position {2:.2f} {3:.3f} {4:.2f}; material {5} }}\n",
                         1.2 * size, yaw, x, 0.6 * size, z, material);
        break;
      case 2:
        s += fmt::format(
            "torus {{ radius {0:.3f}; tube {1:.3f}; rotate 70 {2} 0; position {3:.2f} {4:.3f} {5:.2f}; material {6} }}\n",
            0.65 * size, 0.22 * size, yaw, x, 0.9 * size, z, material);
        break;
      default:
        s += fmt::format(
            "box {{ size {0:.3f} {1:.3f} {0:.3f}; round 0.15; rotate 0 {2} 0; position {3:.2f} {4:.3f} {5:.2f}; "
            "material {6} }}\n",
            1.0 * size, 0.7 * size, yaw, x, 0.35 * size + 0.15, z, material);
        break;
    }
  }
  return s;
}

std::string smooth_blobs_source(int count) {
  std::string s = fmt::format(
      "# smooth_blobs: {} spheres melted together by smooth unions (blend smooth 0.5),\n"
      "# floating above a floor plane, one directional light with shadows.\n"
      "camera {{ position 0 4.5 -9; target 0 1.6 0; fov 45 }}\n"
      "render {{ background 0.55 0.65 0.8 }}\n"
      "ambient 0.12 0.12 0.15\n\n"
      "material floor {{ diffuse 0.55 0.55 0.5; specular 0.05 }}\n"
      "material blob {{ diffuse 0.3 0.75 0.55; specular 0.7; shininess 64 }}\n\n"
      "directional_light {{ direction -0.5 -1 0.4; shadows on }}\n\n"
      "plane {{ material floor }}\n"
      "group {{\n"
      "  material blob\n",
      count);
  for (int i = 0; i < count; ++i) {
    const double x = -2.2 + 4.4 * unit(i, 11), y = 0.9 + 1.8 * unit(i, 12), z = -1.2 + 2.4 * unit(i, 13);
    const double radius = 0.45 + 0.35 * unit(i, 14);
    s += fmt::format("  sphere {{ radius {:.3f}; position {:.3f} {:.3f} {:.3f}{} }}\n", radius, x, y, z,
                     i == 0 ? "" : "; blend smooth 0.5");
  }
  s += "}\n";
  return s;
}

// scatter1000: primitives at random positions, rotations and sizes over a
// field (no layout to reward a regular grid or a balanced hierarchy), some
// of them melted into smooth-blended clusters, above a floor plane.
std::string scatter_source(int count) {
  const int clusters = std::max(1, count / 100), per_cluster = 5;
  const int loose = std::max(0, count - clusters * per_cluster);
  const double half = 2.0 * std::sqrt(static_cast<double>(count));  // the field's half width: about 16 objects per 64 square units
  std::string s = fmt::format(
      "# scatter{0}: {0} primitives at random positions, rotations and sizes, {1} of them in\n"
      "# {2} smooth-blended clusters, above a floor plane; one directional light with shadows.\n"
      "camera {{ position 0 {3:.2f} {4:.2f}; target 0 0 {5:.2f}; fov 50 }}\n"
      "render {{ max_steps 256; max_distance {6:.0f}; background 0.55 0.65 0.8 }}\n"
      "ambient 0.12 0.12 0.15\n\n{7}",
      count, clusters * per_cluster, clusters, 1.1 * half, -1.6 * half, -0.1 * half, 5 * half, kFloorMaterialsAndLight);
  const int materials = static_cast<int>(std::size(kGridMaterials));
  auto place = [&](int i) {
    return fmt::format("rotate {} {} {}; position {:.3f} {:.3f} {:.3f}", static_cast<int>(unit(i, 31) * 180),
                       static_cast<int>(unit(i, 32) * 180), static_cast<int>(unit(i, 33) * 180), -half + 2 * half * unit(i, 34),
                       0.6 + 5 * unit(i, 35) * unit(i, 35), -half + 2 * half * unit(i, 36));
  };
  for (int i = 0; i < loose; ++i) {
    const double size = 0.3 + 1.1 * unit(i, 37) * unit(i, 37);  // mostly small, a few large
    const char* material = kGridMaterials[i % materials];
    switch (static_cast<int>(unit(i, 38) * 6)) {
      case 0: s += fmt::format("sphere {{ radius {:.3f}; {}; material {} }}\n", 0.6 * size, place(i), material); break;
      case 1:
        s += fmt::format("box {{ size {:.3f} {:.3f} {:.3f}; {}; material {} }}\n", size, 0.5 * size, 0.8 * size, place(i), material);
        break;
      case 2:
        s += fmt::format("torus {{ radius {:.3f}; tube {:.3f}; {}; material {} }}\n", 0.5 * size, 0.15 * size, place(i), material);
        break;
      case 3:
        s += fmt::format("capsule {{ height {:.3f}; radius {:.3f}; {}; material {} }}\n", 1.5 * size, 0.25 * size, place(i), material);
        break;
      case 4:
        s += fmt::format("cylinder {{ radius {:.3f}; height {:.3f}; {}; material {} }}\n", 0.4 * size, size, place(i), material);
        break;
      default:
        s += fmt::format("box {{ size {:.3f}; round {:.3f}; {}; material {} }}\n", 0.8 * size, 0.1 * size, place(i), material);
        break;
    }
  }
  for (int c = 0; c < clusters; ++c) {
    const int i = loose + c;
    s += fmt::format("group {{\n  position {:.3f} {:.3f} {:.3f}\n  material {}\n", -half + 2 * half * unit(i, 41), 1.5 + 3 * unit(i, 42),
                     -half + 2 * half * unit(i, 43), kGridMaterials[c % materials]);
    for (int k = 0; k < per_cluster; ++k) {
      const int j = i * per_cluster + k;
      s += fmt::format("  sphere {{ radius {:.3f}; position {:.3f} {:.3f} {:.3f}{} }}\n", 0.4 + 0.4 * unit(j, 44), -1.2 + 2.4 * unit(j, 45),
                       -0.8 + 1.6 * unit(j, 46), -1.2 + 2.4 * unit(j, 47), k == 0 ? "" : "; blend smooth 0.4");
    }
    s += "}\n";
  }
  return s;
}

// city: a dense downtown of towers on a tight block grid, sparse houses
// scattered around it, and tall thin lamp posts along the streets: dense and
// empty regions side by side, and objects much taller than they are wide.
std::string city_source() {
  std::string s =
      "# city: 400 towers on a tight downtown grid, 400 houses scattered sparsely around it,\n"
      "# 200 thin lamp posts along the streets; a floor plane, one directional light with shadows.\n"
      "camera { position 0 55 -95; target 0 0 -8; fov 50 }\n"
      "render { max_steps 256; max_distance 260; background 0.55 0.65 0.8 }\n"
      "ambient 0.12 0.12 0.15\n\n"
      "material street { diffuse 0.35 0.35 0.37; specular 0.05; shininess 4 }\n"
      "material glass { diffuse 0.35 0.5 0.7; specular 0.9; shininess 96 }\n"
      "material concrete { diffuse 0.75 0.72 0.68; specular 0.1; shininess 8 }\n"
      "material brick { diffuse 0.7 0.3 0.2; specular 0.1; shininess 8 }\n"
      "material roof { diffuse 0.35 0.15 0.12; specular 0.2; shininess 16 }\n"
      "material steel { diffuse 0.6 0.6 0.62; specular 0.7; shininess 64 }\n\n"
      "directional_light { direction -0.5 -1 0.35; color 1 0.96 0.9; shadows on }\n\n"
      "plane { material street }\n";
  for (int i = 0; i < 400; ++i) {  // downtown: 20 x 20 blocks of 3, towers 1.6 to 2.6 wide
    const double x = (i % 20 - 9.5) * 3, z = (i / 20 - 9.5) * 3;
    const double width = 1.6 + 1.0 * unit(i, 51), depth = 1.6 + 1.0 * unit(i, 52);
    const double height = 3 + 27 * unit(i, 53) * unit(i, 53) * (1 - std::hypot(x, z) / 45);
    s += fmt::format("box {{ size {:.3f} {:.3f} {:.3f}; position {:.2f} {:.3f} {:.2f}; material {} }}\n", width, height, depth,
                     x, height / 2, z, i % 3 == 0 ? "concrete" : "glass");
  }
  for (int i = 0; i < 400; ++i) {  // suburbs: a ring from 40 to 110 from the centre
    const double angle = 6.283185307 * unit(i, 54), radius = 40 + 70 * std::sqrt(unit(i, 55));
    const double x = radius * std::cos(angle), z = radius * std::sin(angle);
    const int yaw = static_cast<int>(unit(i, 56) * 90);
    s += fmt::format("box {{ size 2.2 1.6 1.8; rotate 0 {} 0; position {:.2f} 0.8 {:.2f}; material brick }}\n", yaw, x, z);
    if (i % 2 == 0)  // every other house has a roof of its own
      s += fmt::format("tri_prism {{ radius 1.2; height 1.8; rotate 0 {} 0; position {:.2f} 2.0 {:.2f}; material roof }}\n",
                       yaw, x, z);
  }
  for (int i = 0; i < 200; ++i) {  // lamp posts along the downtown streets, 6 tall and 0.12 wide
    const double along = (unit(i, 57) - 0.5) * 60, across = (static_cast<int>(unit(i, 58) * 20) - 9.0) * 3;
    const bool north_south = i % 2 == 0;
    s += fmt::format("cylinder {{ radius 0.06; height 6; position {:.2f} 3 {:.2f}; material steel }}\n", north_south ? across : along,
                     north_south ? along : across);
  }
  return s;
}

// Compile-time scaling (the reliability issue's rows): N small spheres in one
// list with a smooth blend in its middle, which keeps that list out of a
// scene table; and the seed scene lit by N point lights.
std::string blend_list_source(int count) {
  std::string s = "camera { position 0 6 -12; target 0 0 0 }\ndirectional_light { direction -0.4 -1 0.3 }\n";
  const int side = static_cast<int>(std::ceil(std::sqrt(count)));
  for (int i = 0; i < count; ++i)
    s += fmt::format("sphere {{ radius 0.02; position {:.3f} 0 {:.3f}{} }}\n", -4 + 8.0 * (i % side) / side,
                     -4 + 8.0 * (i / side) / side, i == count / 2 ? "; blend smooth 0.05" : "");
  return s;
}

std::string lights_source(int count) {
  std::string s = kSeed;
  for (int i = 0; i < count; ++i)
    s += fmt::format("point_light {{ position {:.3f} 4 {:.3f}; intensity {:.3g} }}\n", -5 + 10.0 * unit(i, 21),
                     -5 + 10.0 * unit(i, 22), 2.0 / count);
  return s;
}

// N in "<prefix>N", 1..65536.
std::optional<int> counted(std::string_view name, std::string_view prefix) {
  if (!name.starts_with(prefix)) return std::nullopt;
  const std::string_view digits = name.substr(prefix.size());
  int value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() || value < 1 || value > 65536)
    return std::nullopt;
  return value;
}

std::optional<int> grid_count(std::string_view name) { return counted(name, "grid"); }

}  // namespace

std::vector<std::string> default_scene_names() {
  return {"seed", "grid16", "grid64", "grid256", "grid1024", "scatter1000", "city", "repetition", "smooth_blobs"};
}

std::optional<Scene> make_scene(std::string_view name) {
  if (name == "seed")
    return Scene{"seed", "CSG operators and a smooth union, directional light with shadows", kSeed, 9, false};
  if (name == "repetition")
    return Scene{"repetition", "one torus repeated forever (period 3 in x and z)", kRepetition, 1, false};
  if (name == "smooth_blobs")
    return Scene{"smooth_blobs", "16 spheres smooth-unioned (k 0.5) above a plane", smooth_blobs_source(16), 17,
                 false};
  if (const std::optional<int> count = grid_count(name))
    return Scene{std::string(name), fmt::format("{} mixed primitives in a grid on a plane", *count),
                 grid_source(*count), *count + 1, true};
  if (const std::optional<int> count = counted(name, "scatter"))
    return Scene{std::string(name), fmt::format("{} primitives at random positions, rotations and sizes, smooth-blended clusters", *count),
                 scatter_source(*count), *count + 1, false};
  if (name == "city")
    return Scene{"city", "a dense downtown of towers, sparse houses around it, thin lamp posts", city_source(), 1201, false};
  if (const std::optional<int> count = counted(name, "blend"))
    return Scene{std::string(name), fmt::format("{} spheres in one list, a smooth blend in its middle", *count),
                 blend_list_source(*count), *count, false};
  if (const std::optional<int> count = counted(name, "lights"))
    return Scene{std::string(name), fmt::format("the seed scene lit by {} point lights", *count), lights_source(*count), 9,
                 false};
  return std::nullopt;
}

Scene warm_up_scene() {
  return Scene{"warm-up", "not measured",
               "camera { position 0 2 -5 }\n"
               "directional_light { direction -0.3 -1 0.2; shadows on }\n"
               "plane { position 0 -1 0 }\n"
               "box { size 0.9 } \n"
               "union sphere { radius 0.6; position 0.5 0.4 0; blend smooth 0.2 }\n",
               3, false};
}

}  // namespace sdfc::bench
