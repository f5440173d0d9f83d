// The library API (<sdfc/sdfc.h>) as an embedder uses it, and its reflection
// held against the SPIR-V itself: the bindings, workgroup size and push
// constant offsets that SPIRV-Tools' parser reads from the module.
#include <sdfc/sdfc.h>

#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <spirv-tools/libspirv.h>

#include "scene_helpers.h"

namespace sdfc {
namespace {

using nlohmann::json;

// What the module declares, read instruction by instruction.
struct ModuleFacts {
  std::uint32_t version = 0;
  std::set<std::pair<std::uint32_t, std::uint32_t>> bindings;  // (set, binding) of every resource
  std::vector<std::uint32_t> local_size;
  std::vector<std::uint32_t> push_offsets;  // the push-constant block's member offsets, in member order
};

ModuleFacts parse(const std::vector<std::uint32_t>& words) {
  struct State {
    ModuleFacts facts;
    std::map<std::uint32_t, std::uint32_t> set_of, binding_of;           // variable → decoration
    std::map<std::uint32_t, std::map<std::uint32_t, std::uint32_t>> offsets;  // struct → member → offset
    std::map<std::uint32_t, std::uint32_t> pointee;                      // pointer type → pointee
    std::map<std::uint32_t, std::uint32_t> constant;                     // OpConstant result → value
    std::vector<std::uint32_t> local_size_ids;
    std::uint32_t push_pointer = 0;
  } state;
  auto on_header = [](void* user, spv_endianness_t, std::uint32_t, std::uint32_t version, std::uint32_t, std::uint32_t,
                      std::uint32_t) -> spv_result_t {
    static_cast<State*>(user)->facts.version = version;
    return SPV_SUCCESS;
  };
  auto on_instruction = [](void* user, const spv_parsed_instruction_t* in) -> spv_result_t {
    State& s = *static_cast<State*>(user);
    const std::uint32_t* w = in->words;
    switch (in->opcode) {
      case 71:  // OpDecorate target decoration value
        if (w[2] == 34) s.set_of[w[1]] = w[3];       // DescriptorSet
        if (w[2] == 33) s.binding_of[w[1]] = w[3];   // Binding
        break;
      case 72:  // OpMemberDecorate struct member decoration value
        if (w[3] == 35) s.offsets[w[1]][w[2]] = w[4];  // Offset
        break;
      case 16:  // OpExecutionMode entry mode ...
        if (w[2] == 17) s.facts.local_size = {w[3], w[4], w[5]};  // LocalSize
        break;
      case 331:  // OpExecutionModeId: SPIR-V 1.6 gives the size as constants
        if (w[2] == 38) s.local_size_ids = {w[3], w[4], w[5]};  // LocalSizeId
        break;
      case 43:  // OpConstant type result value
        if (in->num_words == 4) s.constant[w[2]] = w[3];
        break;
      case 32:  // OpTypePointer result storage-class pointee
        s.pointee[w[1]] = w[3];
        break;
      case 59:  // OpVariable type result storage-class
        if (w[3] == 9) s.push_pointer = w[1];  // PushConstant
        break;
    }
    return SPV_SUCCESS;
  };
  spv_context context = spvContextCreate(SPV_ENV_VULKAN_1_3);
  spv_diagnostic diagnostic = nullptr;
  EXPECT_EQ(spvBinaryParse(context, &state, words.data(), words.size(), on_header, on_instruction, &diagnostic), SPV_SUCCESS);
  spvDiagnosticDestroy(diagnostic);
  spvContextDestroy(context);
  for (std::uint32_t id : state.local_size_ids) state.facts.local_size.push_back(state.constant.at(id));
  for (const auto& [variable, binding] : state.binding_of) state.facts.bindings.insert({state.set_of[variable], binding});
  if (state.push_pointer)
    for (const auto& [member, offset] : state.offsets[state.pointee[state.push_pointer]]) state.facts.push_offsets.push_back(offset);
  return state.facts;
}

void expect_reflection_matches_module(const api::Result& r, const std::string& what) {
  ASSERT_TRUE(r.ok) << what << "\n" << r.diagnostics_text;
  json doc = json::parse(r.reflection);
  ModuleFacts facts = parse(r.spirv);
  std::set<std::pair<std::uint32_t, std::uint32_t>> reflected;
  for (const json& b : doc["bindings"]) reflected.insert({b["set"].get<std::uint32_t>(), b["binding"].get<std::uint32_t>()});
  EXPECT_EQ(reflected, facts.bindings) << what;
  EXPECT_EQ(doc["workgroup_size"].get<std::vector<std::uint32_t>>(), facts.local_size) << what;
  std::vector<std::uint32_t> offsets;
  for (const json& m : doc["push_constants"]["members"]) offsets.push_back(m["offset"].get<std::uint32_t>());
  EXPECT_EQ(offsets, facts.push_offsets) << what;
  const std::string version = fmt::format("{}.{}", facts.version >> 16, (facts.version >> 8) & 0xff);
  EXPECT_EQ(doc["shader"]["spirv_version"], version) << what;
  EXPECT_EQ(doc["shader"]["bytes"], r.spirv.size() * 4) << what;
  for (const json& b : doc["bindings"])
    if (b["binding"] == 1) {
      EXPECT_EQ(b["bytes"], r.scene_buffer.size()) << what;
    }
}

// A union big enough for a scene grid: the shader then reads binding 1.
std::string many_spheres(int n) {
  std::string s = "camera { position 0 4 -30; target 0 0 0 }\n";
  for (int i = 0; i < n; ++i) s += fmt::format("sphere {{ radius 0.4; position {} 0 {} }}\n", i % 10 * 1.5 - 7, i / 10 * 1.5 - 4);
  return s;
}

TEST(Api, CompilesFromAStringWithoutThrowing) {
  api::Result r = api::compile_source("sphere { radius 1 }\n", "ball.sdf");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  ASSERT_GE(r.spirv.size(), 5u);
  EXPECT_EQ(r.spirv[0], 0x07230203u);
  EXPECT_NE(r.glsl.find("void main"), std::string::npos);
  EXPECT_TRUE(r.diagnostics.empty());
  EXPECT_EQ(api::exit_status(r), 0);
}

TEST(Api, ErrorsComeBackAsDataWithCodesAndPlaces) {
  api::Result r = api::compile_source("sphere {\n  radiu 1\n}\n", "bad.sdf");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(api::exit_status(r), 1);
  ASSERT_EQ(r.diagnostics.size(), 1u) << r.diagnostics_text;
  const api::Diagnostic& d = r.diagnostics[0];
  EXPECT_EQ(d.severity, api::Severity::Error);
  EXPECT_EQ(d.file, "bad.sdf");
  EXPECT_EQ(d.line, 2u);
  EXPECT_EQ(d.column, 3u);
  EXPECT_EQ(d.end_column, 8u);  // past "radiu"
  EXPECT_NE(d.code, "E000");
  EXPECT_NE(r.diagnostics_text.find("bad.sdf:2:3: error: "), std::string::npos);
  EXPECT_TRUE(r.spirv.empty());
}

TEST(Api, AnUnreadableFileIsAnIoErrorNotTheScenes) {
  api::Result r = api::compile_file("/nonexistent/scene.sdf");
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.unreadable_input);
  EXPECT_EQ(api::exit_status(r), 2);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_TRUE(r.diagnostics[0].file.empty());
}

TEST(Api, ABadQualityKnobIsReportedNotThrown) {
  api::Options options;
  options.quality = {{"epsilon", "-1"}};
  api::Result r = api::compile_source("sphere { radius 1 }\n", "ball.sdf", options);
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_FALSE(api::check_quality_knob("epsilon", "-1").empty());
  EXPECT_TRUE(api::check_quality_knob("epsilon", "0.01").empty());
}

TEST(Api, ReflectionMatchesTheModulesBindingsAndPushConstants) {
  const std::string with_params = test::read_file(std::string(SDFC_SOURCE_DIR) + "/examples/showcase.sdf");
  for (api::TargetEnv env : {api::TargetEnv::Vulkan1_0, api::TargetEnv::Vulkan1_1, api::TargetEnv::Vulkan1_2, api::TargetEnv::Vulkan1_3}) {
    api::Options options;
    options.target_env = env;
    expect_reflection_matches_module(api::compile_source(with_params, "showcase.sdf", options),
                                     fmt::format("showcase, env {}", static_cast<int>(env)));
  }
  api::Options grid;
  grid.scene_grids = api::SceneGrids::Always;
  grid.shader_file = "grid.spv";
  api::Result g = api::compile_source(many_spheres(40), "grid.sdf", grid);
  ASSERT_FALSE(g.scene_buffer.empty()) << "the grid's words travel in binding 1";
  expect_reflection_matches_module(g, "grid");
  EXPECT_EQ(json::parse(g.reflection)["bindings"][1]["file"], "grid.spv.scene");
  api::Options interpret;
  interpret.backend = api::Backend::Interpret;
  expect_reflection_matches_module(api::compile_source(with_params, "showcase.sdf", interpret), "interpreter");
  api::Result plain = api::compile_source("sphere { radius 1 }\n", "ball.sdf");
  expect_reflection_matches_module(plain, "one sphere");
  EXPECT_EQ(json::parse(plain.reflection)["bindings"].size(), 1u) << "no scene buffer, no binding 1";
}

TEST(Api, ReflectionListsTheParametersMaterialsCameraAndBounds) {
  api::Result r = api::compile_source(
      "param size { default 1; min 0.5; max 2 }\nparam lift { default 0; min -1; max 1 }\n"
      "material red { diffuse 1 0 0 }\ncamera { position 0 0 -9; target 0 0 0; fov 50 }\n"
      "sphere { radius size; position 3 lift 0; material red }\n",
      "p.sdf");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  json doc = json::parse(r.reflection);
  ASSERT_EQ(doc["parameters"].size(), 2u);
  EXPECT_EQ(doc["parameters"][0]["name"], "size");
  EXPECT_EQ(doc["parameters"][0]["min"], 0.5);
  EXPECT_EQ(doc["parameters"][1]["slot"], 1);
  // params[] is at offset 16 of the block: slot 1 at 20.
  EXPECT_EQ(doc["parameters"][1]["offset"], 20);
  bool red = false;
  for (const json& m : doc["materials"]) red |= m["name"] == "red" && m["diffuse"] == json::array({1.0, 0.0, 0.0});
  EXPECT_TRUE(red);
  EXPECT_EQ(doc["camera"]["position"], json::array({0.0, 0.0, -9.0})) << "world coordinates, whatever the shader's origin";
  EXPECT_EQ(doc["camera"]["fov_degrees"], 50.0);
  ASSERT_TRUE(doc["bounds"]["bounded"].get<bool>());
  // The sphere at x = 3 with radius up to 2 (the parameter's max) lies in the bounds.
  EXPECT_LE(doc["bounds"]["box_min"][0].get<double>(), 1.0 + 1e-9);
  EXPECT_GE(doc["bounds"]["box_max"][0].get<double>(), 5.0 - 1e-9);
}

// `animation { }` makes `time` and `frame` live values the host pushes: the
// reflection and Result::animation say where, and parameters_at_frame /
// parameters_at_time fill them in.
TEST(Api, AnAnimationsClockIsTwoParametersTheHostSteps) {
  api::Result r = api::compile_source(
      "param size { default 1; min 0.5; max 2 }\nanimation { duration 2; fps 15 }\n"
      "sphere { radius size; position 0 abs(sin(time * pi)) 0 }\nbox { position 3 0 mod(frame, 4) }\n",
      "a.sdf");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  json doc = json::parse(r.reflection);
  ASSERT_EQ(doc["parameters"].size(), 3u);
  EXPECT_EQ(doc["parameters"][0]["role"], "time");
  EXPECT_EQ(doc["parameters"][0]["max"], 2.0);
  EXPECT_EQ(doc["parameters"][1]["role"], "frame");
  EXPECT_EQ(doc["parameters"][1]["max"], 29.0) << "a loop of 2 s at 15 fps: frames 0 to 29 (the 30th is the first again)";
  EXPECT_EQ(doc["parameters"][2]["role"], "user");
  EXPECT_EQ(doc["animation"]["frames"], 30);
  EXPECT_TRUE(doc["animation"]["loop"].get<bool>());
  ASSERT_EQ(r.animation.frames, 30u);
  EXPECT_EQ(r.animation.time_slot, 0);
  EXPECT_EQ(r.animation.frame_slot, 1);
  EXPECT_NE(r.glsl.find("pc.params[0]"), std::string::npos) << "time stays live in the shader";

  const std::vector<float> at7 = api::parameters_at_frame(r.animation, r.parameter_values, 7);
  EXPECT_FLOAT_EQ(at7[0], 7.0f / 15);
  EXPECT_FLOAT_EQ(at7[1], 7);
  EXPECT_FLOAT_EQ(at7[2], 1) << "a user parameter keeps its value";
  const std::vector<float> late = api::parameters_at_frame(r.animation, r.parameter_values, 99);
  EXPECT_FLOAT_EQ(late[1], 29) << "clamped to the last frame";
  const std::vector<float> at_1_2 = api::parameters_at_time(r.animation, r.parameter_values, 1.2);
  EXPECT_FLOAT_EQ(at_1_2[0], 1.2f);
  EXPECT_FLOAT_EQ(at_1_2[1], 18) << "1.2 s at 15 fps falls in frame 18, not 17";

  // Played once, the last instant is a frame of its own.
  api::Result once = api::compile_source("animation { duration 2; fps 15; loop off }\nsphere { position time 0 0 }\n", "b.sdf");
  ASSERT_TRUE(once.ok) << once.diagnostics_text;
  EXPECT_EQ(once.animation.frames, 31u);
  EXPECT_FLOAT_EQ(api::parameters_at_frame(once.animation, once.parameter_values, 30)[0], 2.0f);

  // The clock is not a --param.
  api::Options options;
  options.parameters = {"time=1"};
  api::Result refused = api::compile_source("animation { duration 2 }\nsphere { position time 0 0 }\n", "c.sdf", options);
  EXPECT_FALSE(refused.ok);
  EXPECT_NE(refused.diagnostics_text.find("give the instant with --time"), std::string::npos) << refused.diagnostics_text;

  api::Result still = api::compile_source("sphere { }\n", "d.sdf");
  EXPECT_EQ(still.animation.frames, 0u);
  EXPECT_TRUE(json::parse(still.reflection)["animation"].is_null());
}

TEST(Api, ReflectionFramesTheObjectsOnAGroundPlane) {
  api::Result r = api::compile_source("camera { position 1003 2 -10; target 1003 1 0 }\nplane { normal 0 1 0 }\nsphere { radius 1; position 1003 1 0 }\n", "floor.sdf");
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  const json bounds = json::parse(r.reflection)["bounds"];
  EXPECT_FALSE(bounds["bounded"].get<bool>()) << "the plane is infinite";
  ASSERT_TRUE(bounds.contains("framing"));
  // In world coordinates: around the sphere at x = 1003, not the shader's shifted origin.
  EXPECT_NEAR(bounds["framing"]["center"][0].get<double>(), 1003.0, 1e-6);
  EXPECT_NEAR(bounds["framing"]["center"][1].get<double>(), 1.0, 1e-6);
  EXPECT_GE(bounds["framing"]["radius"].get<double>(), 1.0 - 1e-9);
  EXPECT_LE(bounds["framing"]["radius"].get<double>(), 2.0);
}

TEST(Api, SpirvAsNumbersAndCInitializerReadBackToTheSameWords) {
  api::Result r = api::compile_source("sphere { radius 1 }\n", "ball.sdf");
  ASSERT_TRUE(r.ok);
  for (const char* format : {"num", "c"}) {
    std::string text = api::format_spirv(r.spirv, format);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.front() == '{', std::string(format) == "c");
    std::vector<std::uint32_t> back;
    for (std::size_t at = text.find("0x"); at != std::string::npos; at = text.find("0x", at + 2))
      back.push_back(static_cast<std::uint32_t>(std::stoul(text.substr(at, 10), nullptr, 16)));
    EXPECT_EQ(back, r.spirv) << format;
  }
  EXPECT_EQ(api::format_spirv(r.spirv, "bin").size(), r.spirv.size() * 4);
  EXPECT_TRUE(api::format_spirv(r.spirv, "hex").empty());
}

TEST(Api, DiagnosticsAsJsonAndSarifCarryEveryDiagnostic) {
  api::Result r = api::compile_source("sphere { radiu 1 }\nbox { size 1 1 }\nfrob { }\n", "bad.sdf");
  ASSERT_FALSE(r.ok);
  ASSERT_GE(r.diagnostics.size(), 3u) << r.diagnostics_text;
  json doc = json::parse(api::diagnostics_json(r));
  std::size_t entries = 0;
  for (const json& d : doc["diagnostics"]) entries += 1 + d["children"].size();
  EXPECT_EQ(entries, r.diagnostics.size());
  EXPECT_EQ(doc["errors"].get<std::size_t>(), std::count_if(r.diagnostics.begin(), r.diagnostics.end(),
                                                            [](const api::Diagnostic& d) { return d.severity == api::Severity::Error; }));
  EXPECT_EQ(doc["diagnostics"][0]["line"], 1);
  json sarif = json::parse(api::diagnostics_sarif(r));
  EXPECT_EQ(sarif["version"], "2.1.0");
  const json& run = sarif["runs"][0];
  EXPECT_EQ(run["results"].size(), doc["diagnostics"].size());
  for (const json& result : run["results"]) {
    // Each result names a rule of the run by id and by index.
    const json& rule = run["tool"]["driver"]["rules"][result["ruleIndex"].get<std::size_t>()];
    EXPECT_EQ(rule["id"], result["ruleId"]);
    EXPECT_EQ(result["locations"][0]["physicalLocation"]["artifactLocation"]["uri"], "bad.sdf");
  }
}

TEST(Api, ThePassListIsThePipelines) {
  std::vector<api::PassInfo> list = api::passes();
  ASSERT_FALSE(list.empty());
  std::set<std::string> names;
  for (const api::PassInfo& p : list) EXPECT_TRUE(names.insert(p.name).second) << p.name;
}

// What a host needs to load what sdfc wrote, through the public API alone (sdfr does).
TEST(Api, AHostLoadsAShaderAndItsSidecar) {
  api::Options options;
  options.backend = api::Backend::Interpret;
  options.parameters = {"r=1.5"};
  api::Result r = api::compile_source("param r { default 1; min 0.5; max 2 }\nsphere { radius r }", "ball.sdf", options);
  ASSERT_TRUE(r.ok) << r.diagnostics_text;
  EXPECT_NE(r.quality_summary.find("balanced: epsilon"), std::string::npos) << r.quality_summary;
  ASSERT_EQ(r.parameter_values.size(), 1u);
  EXPECT_EQ(r.parameter_values[0], 1.5f);
  EXPECT_EQ(api::validate_spirv(r.spirv), "");
  EXPECT_TRUE(api::is_sdfc_shader(r.spirv));
  EXPECT_TRUE(api::reads_scene_buffer(r.spirv));
  api::SidecarContents read = api::read_sidecar(std::as_bytes(std::span(r.sidecar)), r.spirv, true, "ball.spv.scene", "ball.spv");
  EXPECT_EQ(read.error, "");
  EXPECT_EQ(read.scene_buffer, r.scene_buffer);
  // Another compile's sidecar, or a damaged one, is refused with a reason.
  std::vector<char> damaged = r.sidecar;
  damaged.back() ^= 1;
  EXPECT_NE(api::read_sidecar(std::as_bytes(std::span(damaged)), r.spirv, true, "ball.spv.scene", "ball.spv").error, "");
  EXPECT_NE(api::validate_spirv(std::vector<std::uint32_t>{1, 2, 3}), "");
  EXPECT_FALSE(api::reads_scene_buffer(api::compile_source("sphere { }", "s.sdf").spirv));
}

}  // namespace
}  // namespace sdfc
