// The compile thread against lavapipe with the validation layer: what it
// posts for a first read, a broken save, a fix and a half-written file, and
// that its shader with the live camera at the scene's camera draws what the
// baked shader draws.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "driver/compile.h"
#include "ir/render_quality.h"
#include "live_compiler.h"
#include "orbit_camera.h"
#include "renderer.h"
#include "scratch_dir.h"
#include "test_scene.h"
#include "script.h"
#include "interface.h"
#include "validated_test.h"

namespace sdfc::view {
namespace {

constexpr const char* kScene = test::kSphereOnPlane;

class LiveCompilerTest : public rt::test::ValidatedTest {
 protected:
  void SetUp() override {
    ValidatedTest::SetUp();
    std::ofstream(file_) << kScene;
  }
  // Results until one for `generation` of `kind` (or any failure of it) arrives; 60 s at most.
  std::vector<CompiledScene> wait_for(LiveCompiler& compiler, std::uint64_t generation, ShaderKind kind) {
    std::vector<CompiledScene> all;
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    while (Clock::now() < deadline) {
      for (CompiledScene& r : compiler.take_results()) {
        const bool done = r.generation == generation && (r.kind == kind || !r.ok);
        all.push_back(std::move(r));
        if (done) return all;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ADD_FAILURE() << "no result for version " << generation;
    return all;
  }
  test::ScratchDir dir_{"sdfview-live"};
  std::filesystem::path file_ = dir_ / "scene.sdf";
};

TEST_F(LiveCompilerTest, PreviewThenSpecializedThenErrorsThenRecovery) {
  LiveCompiler compiler(context(), file_);
  std::vector<CompiledScene> first = wait_for(compiler, 1, ShaderKind::Specialized);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].kind, ShaderKind::Interpreter);
  EXPECT_EQ(first[1].kind, ShaderKind::Specialized);
  for (const CompiledScene& r : first) {
    EXPECT_TRUE(r.ok) << r.diagnostics;
    ASSERT_TRUE(r.facts && r.pipeline);
    EXPECT_EQ(r.facts->parameters.size(), 1u);
  }
  EXPECT_FALSE(first[0].scene_buffer.empty()) << "the interpreter reads the scene from a buffer";
  EXPECT_EQ(compiler.compiles_started(), 2u);

  ASSERT_EQ(save_like_an_editor(file_, "plane { }\nsphere { radius -1 }\n"), "");
  std::vector<CompiledScene> broken = wait_for(compiler, 2, ShaderKind::Interpreter);
  ASSERT_FALSE(broken.empty());
  EXPECT_FALSE(broken.back().ok);
  EXPECT_NE(broken.back().diagnostics.find("scene.sdf:2:17: error:"), std::string::npos) << broken.back().diagnostics;
  EXPECT_FALSE(broken.back().pipeline);

  ASSERT_EQ(save_like_an_editor(file_, kScene), "");
  std::vector<CompiledScene> fixed = wait_for(compiler, 3, ShaderKind::Specialized);
  EXPECT_TRUE(fixed.back().ok) << fixed.back().diagnostics;

  // A save caught half-way is one more failed compile, never a crash.
  std::ofstream(file_, std::ios::trunc) << std::string(kScene).substr(0, 70);
  std::vector<CompiledScene> half = wait_for(compiler, 4, ShaderKind::Specialized);
  EXPECT_FALSE(half.back().ok);
  EXPECT_NE(half.back().diagnostics.find("error:"), std::string::npos);
}

// Saving a file the scene includes recompiles the scene, like saving the scene.
TEST_F(LiveCompilerTest, AnEditOfAnIncludedFileRecompiles) {
  std::filesystem::create_directories(dir_ / "lib");
  std::ofstream(dir_ / "lib" / "sizes.sdf") << "let r = 0.5\n";
  std::ofstream(file_) << "include \"lib/sizes.sdf\"\nsphere { radius r }\n";
  LiveCompiler compiler(context(), file_, /*preview=*/false);
  std::vector<CompiledScene> first = wait_for(compiler, 1, ShaderKind::Specialized);
  ASSERT_TRUE(first.back().ok) << first.back().diagnostics;
  ASSERT_EQ(save_like_an_editor(dir_ / "lib" / "sizes.sdf", "let r = -1\n"), "");
  std::vector<CompiledScene> broken = wait_for(compiler, 2, ShaderKind::Specialized);
  ASSERT_FALSE(broken.empty());
  EXPECT_FALSE(broken.back().ok);
  EXPECT_NE(broken.back().diagnostics.find("'radius' must be greater than 0"), std::string::npos) << broken.back().diagnostics;
  ASSERT_EQ(save_like_an_editor(dir_ / "lib" / "sizes.sdf", "let r = 0.7\n"), "");
  EXPECT_TRUE(wait_for(compiler, 3, ShaderKind::Specialized).back().ok);
}

TEST_F(LiveCompilerTest, WithoutPreviewOnlyTheSpecializedShader) {
  LiveCompiler compiler(context(), file_, /*preview=*/false);
  std::vector<CompiledScene> first = wait_for(compiler, 1, ShaderKind::Specialized);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_TRUE(first[0].ok) << first[0].diagnostics;
  EXPECT_EQ(compiler.compiles_started(), 1u);
}

TEST_F(LiveCompilerTest, InstrumentedOnRequest) {
  LiveCompiler compiler(context(), file_, /*preview=*/false);
  wait_for(compiler, 1, ShaderKind::Specialized);
  compiler.request(true);
  std::vector<CompiledScene> again = wait_for(compiler, 2, ShaderKind::Specialized);
  ASSERT_TRUE(again.back().ok) << again.back().diagnostics;
  EXPECT_TRUE(again.back().instrumented);
  rt::Renderer renderer(context(), *again.back().pipeline, again.back().scene_buffer);
  const rt::Frame frame = renderer.render(32, 24, iface::kViewShaded);
  float most = 0;
  for (std::size_t i = 0; i < frame.pixels.size(); i += 4) most = std::max(most, frame.pixels[i]);
  EXPECT_GE(most, 2.0f) << "every pixel that marches counts at least one evaluation per step";
}

TEST_F(LiveCompilerTest, AQualityChoiceRecompilesAndTheCommandLineKnobsStillWin) {
  const QualityKnobs from_command_line = {{"omega", "1.2"}};
  LiveCompiler compiler(context(), file_, /*preview=*/false, /*optimize=*/true, from_command_line);
  std::vector<CompiledScene> first = wait_for(compiler, 1, ShaderKind::Specialized);
  ASSERT_TRUE(first.back().ok && first.back().facts) << first.back().diagnostics;
  EXPECT_EQ(first.back().facts->render["omega"], 1.2);
  EXPECT_EQ(first.back().facts->render["quality"], "balanced");
  QualityKnobs draft = from_command_line;
  draft.emplace_back("quality", "draft");  // after the knob, as the viewer adds it: the preset still comes first
  compiler.set_quality(draft);
  std::vector<CompiledScene> again = wait_for(compiler, 2, ShaderKind::Specialized);
  ASSERT_TRUE(again.back().ok && again.back().facts) << again.back().diagnostics;
  const nlohmann::json& s = again.back().facts->render;
  EXPECT_EQ(s["quality"], "draft");
  EXPECT_EQ(s["max_steps"], ir::preset_knobs(ir::Quality::Draft).max_steps);
  EXPECT_EQ(s["omega"], 1.2) << "the command line's knob over the preset";
}

// The viewer's shader with the live camera placed at the scene's camera draws
// what sdfr's baked shader draws; a turned camera draws something else.
TEST_F(LiveCompilerTest, LiveCameraAtTheSceneCameraMatchesTheBakedCamera) {
  LiveCompiler compiler(context(), file_, /*preview=*/true);
  std::vector<CompiledScene> results = wait_for(compiler, 1, ShaderKind::Specialized);
  CompileOutput baked = compile_source("scene.sdf", kScene, {});
  ASSERT_TRUE(baked.ok) << baked.diagnostics;
  const rt::ComputePipeline baked_pipeline(context(), baked.spirv);
  rt::Renderer baked_renderer(context(), baked_pipeline);
  baked_renderer.set_parameters(std::vector<float>{0.6f});
  const rt::Frame expected = baked_renderer.render(64, 48, iface::kViewShaded);

  for (const CompiledScene& r : results) {
    ASSERT_TRUE(r.ok) << r.diagnostics;
    rt::Renderer renderer(context(), *r.pipeline, r.scene_buffer);
    renderer.set_parameters(std::vector<float>{0.6f});
    const SceneCamera world = r.facts->camera;
    renderer.set_camera(live_camera(world, r.facts->world_origin));
    const rt::Frame live = renderer.render(64, 48, iface::kViewShaded);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < live.pixels.size(); ++i)
      if (std::abs(live.pixels[i] - expected.pixels[i]) > 2e-3f * std::max(1.0f, std::abs(expected.pixels[i]))) ++differ;
    // Tolerance: 0.2 % relative per float; the interpreter evaluates the same
    // formulas in another order, so a few silhouette floats may differ.
    EXPECT_LE(differ, live.pixels.size() / 200) << shader_kind_name(r.kind) << ": " << differ << " floats differ";

    OrbitCamera turned(world);
    turned.orbit(180, 0);
    renderer.set_camera(live_camera(turned.camera(), r.facts->world_origin));
    const rt::Frame other = renderer.render(64, 48, iface::kViewShaded);
    std::size_t changed = 0;
    for (std::size_t i = 0; i < other.pixels.size(); ++i)
      if (std::abs(other.pixels[i] - expected.pixels[i]) > 1e-2f) ++changed;
    EXPECT_GT(changed, other.pixels.size() / 20) << "the pushed camera must move the view";
  }
}

}  // namespace
}  // namespace sdfc::view
