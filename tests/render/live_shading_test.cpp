// Live colours and lights on lavapipe: a material or light field driven by a
// param (or by time) renders, at any value pushed, the picture of the same
// scene with that value baked in as a constant. One shader serves every
// value; the baked scenes are compiled separately and share no code path
// for the value with the live one.
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "compute_pipeline.h"
#include "interface.h"
#include "render_support.h"

namespace sdfc {
namespace {

using namespace test;

constexpr std::uint32_t kW = 48, kH = 36;

// The largest difference of any channel of any pixel.
float largest_difference(const rt::Frame& a, const rt::Frame& b) {
  float worst = 0;
  for (std::size_t i = 0; i < a.pixels.size(); i += 4)
    for (std::size_t c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.pixels[i + c] - b.pixels[i + c]));
  return worst;
}

// `scene` with `{}` where the live value goes: as `v` (a param ranging over
// [low, high]) pushed at each value, against `{}` replaced by that number.
void expect_live_is_baked(const std::string& label, const std::string& scene, double low, double high) {
  SCOPED_TRACE(label);
  CompileOutput live = compile(fmt::format("param v {{ default {}; min {}; max {} }}\n", low, low, high) +
                               fmt::format(fmt::runtime(scene), fmt::arg("v", "v")));
  ASSERT_TRUE(live.ok && live.module) << live.diagnostics;
  EXPECT_NE(live.glsl.find("pc.params[0]"), std::string::npos) << "the value stays live";
  rt::ComputePipeline pipeline(context(), live.spirv, rt::bindings_for(live.scene_buffer));
  rt::Renderer renderer(context(), pipeline, live.scene_buffer);
  float first_to_last = 0;
  rt::Frame first;
  for (double t : {0.0, 0.4, 1.0}) {
    const double v = low + (high - low) * t;
    renderer.set_parameters(std::vector<float>{float(v)});
    const rt::Frame got = renderer.render(kW, kH, iface::kViewShaded);
    CompileOutput baked = compile(fmt::format(fmt::runtime(scene), fmt::arg("v", fmt::format("{}", float(v)))));
    ASSERT_TRUE(baked.ok) << baked.diagnostics;
    const rt::Frame want = render(baked, iface::kViewShaded, kW, kH);
    // Float rounding of the folded constants against the shader's arithmetic: far below one 8-bit step.
    EXPECT_LE(largest_difference(got, want), 1e-3f) << "at v = " << v;
    if (t == 0) first = got;
    else first_to_last = largest_difference(first, got);
  }
  EXPECT_GT(first_to_last, 0.05f) << "the value changes the picture";
  EXPECT_TRUE(context().validation_messages().empty());
}

constexpr const char* kStage =
    "camera {{ position 0 1.2 -4; target 0 0.3 0 }}\nambient 0.1 0.1 0.1\nplane {{ }}\n";

TEST(LiveShading, AMaterialsColourSpecularAndShininess) {
  expect_live_is_baked("diffuse", std::string(kStage) +
                                      "directional_light {{ direction -0.4 -1 0.3 }}\n"
                                      "material m {{ diffuse {v} 0.3 1 - {v} }}\nsphere {{ radius 0.8; position 0 0.8 0; material m }}\n",
                       0.1, 0.9);
  expect_live_is_baked("specular and shininess", std::string(kStage) +
                                                     "directional_light {{ direction -0.4 -1 0.3 }}\n"
                                                     "material m {{ specular {v}; shininess 4 + 60 * {v} }}\n"
                                                     "sphere {{ radius 0.8; position 0 0.8 0; material m }}\n",
                       0.05, 1);
}

TEST(LiveShading, ALightsDirectionColourAndIntensity) {
  expect_live_is_baked("direction", std::string(kStage) +
                                        "directional_light {{ direction {v} -1 0.3 }}\nsphere {{ radius 0.8; position 0 0.8 0 }}\n",
                       -1, 1);
  expect_live_is_baked("colour and intensity", std::string(kStage) +
                                                   "directional_light {{ direction -0.4 -1 0.3; color 1 {v} 0.5; intensity 0.5 + {v} }}\n"
                                                   "sphere {{ radius 0.8; position 0 0.8 0 }}\n",
                       0, 1);
  // A point light's position moves through the camera-relative shift too.
  expect_live_is_baked("point position", std::string(kStage) +
                                             "point_light {{ position {v} 2.5 -1; intensity 2 }}\nsphere {{ radius 0.8; position 0 0.8 0 }}\n",
                       -2, 2);
}

TEST(LiveShading, TheAmbientLightAndTheBackground) {
  expect_live_is_baked("ambient", "camera {{ position 0 1.2 -4; target 0 0.3 0 }}\nambient {v} 0.1 0.2\nplane {{ }}\n"
                                  "directional_light {{ direction -0.4 -1 0.3 }}\nsphere {{ radius 0.8; position 0 0.8 0 }}\n",
                       0, 0.6);
  expect_live_is_baked("background", "camera {{ position 0 1.2 -4; target 0 0.3 0 }}\nrender {{ background 0.2 {v} 0.4 }}\n"
                                     "directional_light {{ direction -0.4 -1 0.3 }}\nsphere {{ radius 0.8; position 0 0.8 0 }}\n",
                       0, 1);
}

TEST(LiveShading, ValuesThatCouldGoWrongAreRefusedOverTheirRange) {
  struct Bad {
    const char* source;
    const char* message;
  };
  const Bad cases[] = {
      {"param v { default 0; min -1; max 1 }\nmaterial m { diffuse v 0 0 }\nsphere { material m }\n",
       "which 'diffuse' does not allow"},
      {"param v { default 1; min 0; max 1 }\nmaterial m { shininess v }\nsphere { material m }\n", "which 'shininess' does not allow"},
      {"param v { default 1; min -1; max 1 }\ndirectional_light { direction v 0 v * 2 }\nsphere { }\n",
       "'direction' can reach the zero vector as its parameters vary"},
      {"param v { default 1; min 0; max 1e20 }\ndirectional_light { color v v v; intensity v }\nsphere { }\n",
       "beyond what the GPU's 32-bit floats"},
  };
  for (const Bad& c : cases) {
    CompileOutput out = compile_source("test.sdf", c.source, CompileOptions{});
    EXPECT_FALSE(out.ok) << c.source;
    EXPECT_NE(out.diagnostics.find(c.message), std::string::npos) << c.source << "\n" << out.diagnostics;
  }
}

}  // namespace
}  // namespace sdfc
