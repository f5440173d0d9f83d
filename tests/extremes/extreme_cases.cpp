#include "extreme_cases.h"

#include <cmath>

#include <fmt/format.h>

namespace sdfc::extremes {

namespace {

// A small lit scene (floor, box, sphere, torus) moved by `offset` on every
// axis and scaled by `scale`, camera included; `render` goes in its render block.
std::string small_scene(double offset, double scale, const std::string& render = "") {
  auto at = [&](double x, double y, double z) {
    return fmt::format("{} {} {}", offset + scale * x, offset + scale * y, offset + scale * z);
  };
  return fmt::format(
      "camera {{ position {}; target {}; fov 50 }}\n"
      "{}"
      "directional_light {{ direction -0.4 -1 0.5; shadows on }}\n"
      "material red {{ diffuse 0.9 0.2 0.15 }}\nmaterial blue {{ diffuse 0.2 0.35 0.9 }}\n"
      "plane {{ position {} }}\n"
      "box {{ size {}; position {}; material red }}\n"
      "sphere {{ radius {}; position {}; material blue }}\n"
      "torus {{ radius {}; tube {}; position {} }}\n",
      at(0.3, 2, -6), at(0, 0.5, 0), render.empty() ? "" : "render { " + render + " }\n", at(0, 0, 0), scale * 1,
      at(-1.3, 0.5, 0), scale * 0.6, at(0.4, 0.6, 0), scale * 0.5, scale * 0.15, at(1.7, 0.15, 0.3));
}

// One object over a floor, seen from the side, lit.
std::string object_scene(const std::string& object, const std::string& render = "") {
  return "camera { position 0.5 1.6 -4; target 0 0.5 0; fov 50 }\n" + (render.empty() ? "" : "render { " + render + " }\n") +
         "directional_light { direction -0.4 -1 0.5; shadows on }\nplane { }\n" + object + "\n";
}

// 1e-07 → "1em7", 0.01 → "1em2", 1000 → "1e3": a gtest-safe name.
std::string number_name(double v) {
  if (v == 0) return "0";
  int exponent = static_cast<int>(std::floor(std::log10(v) + 1e-9));
  double mantissa = v / std::pow(10.0, exponent);
  std::string m = std::abs(mantissa - std::round(mantissa)) < 1e-9 ? fmt::format("{}", std::lround(mantissa)) : "x";
  return exponent < 0 ? fmt::format("{}em{}", m, -exponent) : fmt::format("{}e{}", m, exponent);
}

}  // namespace

std::vector<ExtremeCase> extreme_cases() {
  std::vector<ExtremeCase> cases;
  // Offsets: the same scene far from the origin must render like it does at the origin.
  for (double offset : {0.0, 1e3, 1e4, 1e5, 1e6, 1e7, 1e9, 1e12}) {
    ExtremeCase c{"offset_" + number_name(offset), "offsets", small_scene(offset, 1)};
    if (offset != 0) c.same_as = "offset_0";
    cases.push_back(c);
  }
  // From about 1e13 the scene file's own doubles cannot place the objects
  // (double spacing there is 2e-3 and more): the positions themselves move.
  for (double offset : {1e13, 1e15})
    cases.push_back({"offset_" + number_name(offset), "offsets", small_scene(offset, 1), Expect::Warn, "double-precision numbers",
                     0.005, "offset_0"});
  // Scales: with epsilon and max_distance scaled along they must match; left
  // at their defaults the compiler must say why the picture is wrong.
  for (double scale : {1e-4, 1e-2, 1e2, 1e4}) {
    std::string render = fmt::format("epsilon {}; max_distance {}", 1e-3 * scale, 100 * scale);
    cases.push_back({"scale_" + number_name(scale) + "_settings_scaled", "scales", small_scene(0, scale, render)});
    // Unset, the length knobs follow the view (passes/fit_to_view.h): the
    // same picture as the scaled settings, with no warning.
    cases.push_back({"scale_" + number_name(scale) + "_settings_default", "scales", small_scene(0, scale)});
  }
  // Smooth blends: k towards 0 is the hard union; a huge k swallows the scene.
  for (double k : {1e-7, 1e-30}) {
    cases.push_back({"blend_k_" + number_name(k), "blends",
                     object_scene(fmt::format("sphere {{ radius 0.6; position -0.35 0.6 0\n"
                                              "  sphere {{ radius 0.6; position 0.7 0 0; blend smooth {} }} }}",
                                              k))});
  }
  cases.push_back({"blend_k_huge", "blends",
                   object_scene("sphere { radius 0.6; position -0.35 0.6 0\n"
                                "  sphere { radius 0.6; position 0.7 0 0; blend smooth 1000 } }"),
                   Expect::Warn, "camera is inside"});
  // Degenerate and equal-limit parameters.
  cases.push_back({"torus_tube_equals_radius", "parameters", object_scene("torus { radius 0.5; tube 0.5; position 0 0.5 0 }")});
  cases.push_back({"capsule_radius_half_height", "parameters", object_scene("capsule { radius 0.5; height 1; position 0 0.5 0 }")});
  cases.push_back({"cone_radius_1em30", "parameters", object_scene("cone { radius 1e-30; height 1 }"), Expect::Warn,
                   "under 10 x epsilon"});
  cases.push_back({"onion_1em6", "parameters", object_scene("box { size 1; position 0 0.5 0; onion 1e-6 }")});
  cases.push_back({"elongate_1em7", "parameters", object_scene("torus { radius 0.4; tube 0.15; position 0 0.5 0; elongate 1e-7 0 0 }")});
  // Repetition periods.
  cases.push_back({"repeat_period_1em3", "repetition",
                   "camera { position 0.0003 0.0021 -0.003; target 0 0 0; fov 50 }\nrender { epsilon 1e-6; max_distance 0.05 }\n"
                   "directional_light { direction -0.4 -1 0.5 }\nsphere { radius 0.0003; repeat 0.001 0 0.001 }\n"});
  cases.push_back({"repeat_period_1e6", "repetition",
                   "camera { position 0.5 1.6 -4; target 0 0.5 0; fov 50 }\nrender { max_distance 3e6 }\n"
                   "directional_light { direction -0.4 -1 0.5 }\nsphere { radius 1; position 0 0.5 0; repeat 1e6 0 1e6 }\n"});
  // Distortions far beyond what the march can take quickly: warned.
  cases.push_back({"twist_1e4_deg_per_unit", "distortions", object_scene("box { size 0.2 1 0.2; position 0 0.5 0; twist 10000 }"),
                   Expect::Warn, "take steps"});
  cases.push_back({"displace_frequency_1e4", "distortions",
                   object_scene("sphere { radius 0.6; position 0 0.6 0; displace 0.05 10000 }"), Expect::Warn, "take steps"});
  // Grazing rays.
  // A level camera low over a plane: the rays near the horizon need ~1900
  // steps; with the default 512 the compiler says so, with 2048 they converge.
  const std::string level = "camera { position 0 0.3 0; target 0 0.3 10; fov 60 }\ndirectional_light { direction -0.4 -1 0.5 }\n"
                            "plane { }\nbox { size 1; position 2 0.5 8 }\n";
  cases.push_back({"grazing_horizon", "grazing", level, Expect::Warn, "horizon need about"});
  cases.push_back({"grazing_horizon_2048_steps", "grazing", "render { max_steps 2048 }\n" + level});
  cases.push_back({"grazing_box_face", "grazing",
                   "camera { position -3 0.5 0.2; target 3 0.5 0.2; fov 40 }\ndirectional_light { direction -0.4 -1 0.5 }\n"
                   "box { size 4 1 1 }\n"});
  // The camera inside, on and just outside a surface.
  cases.push_back({"camera_inside", "camera",
                   "camera { position 0 0 0; target 0 0 1; fov 70 }\ndirectional_light { direction -0.4 -1 0.5 }\n"
                   "box { size 3 2 4 }\nsphere { radius 0.3; position 0.5 0 1 }\n",
                   Expect::Warn, "camera is inside"});
  cases.push_back({"camera_on_surface", "camera",
                   "camera { position 0 0 -1; target 0 0.5 1; fov 70 }\ndirectional_light { direction -0.4 -1 0.5 }\n"
                   "sphere { radius 1 }\nbox { size 0.5; position 0 1.5 2 }\n",
                   Expect::Warn, "camera is on the surface"});
  cases.push_back({"camera_just_outside", "camera",
                   "camera { position 0 0 -1.01; target 0 0.2 0; fov 70 }\ndirectional_light { direction -0.4 -1 0.5 }\n"
                   "sphere { radius 1 }\n"});
  // Values no 32-bit shader can hold: refused at the object.
  cases.push_back({"refused_scale_1em30_far", "refused", object_scene("sphere { position 0 0 1e9; scale 1e-30 }"),
                   Expect::Refuse, "beyond the"});
  cases.push_back({"refused_radius_3e19", "refused", object_scene("sphere { radius 3e19 }"), Expect::Refuse, "beyond the"});
  return cases;
}

}  // namespace sdfc::extremes
