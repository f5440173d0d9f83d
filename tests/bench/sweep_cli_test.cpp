// The quality tools end to end on lavapipe with the validation layer:
// `sdfc-bench sweep` writes a JSON row per combination with the statistics and
// errors the README promises, and `sdfr --stats` prints the per-pixel costs.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_command.h"

namespace sdfc {
namespace {

namespace fs = std::filesystem;

using test::Finished;
Finished run(const std::string& command) { return test::run_command(command); }

const std::string kScene = std::string(SDFC_SOURCE_DIR) + "/examples/phong_shadows.sdf";

TEST(SweepCli, WritesARowPerCombinationWithStatisticsAndErrors) {
  const fs::path out = fs::temp_directory_path() / "sdfc-sweep-cli-test";
  fs::remove_all(out);
  Finished r = run(std::string(SDFC_BENCH) + " sweep " + kScene + " --device cpu --validation --size 64x48 --frames 1 --warmup 0" +
              " --omega 1,1.5 --normals central,tetrahedral --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("[4/4] omega=1.5 normals=tetrahedral"), std::string::npos) << r.output;  // progress
  std::ifstream in(out / "sweep.json");
  nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["rows"].size(), 4u);
  ASSERT_EQ(j["references"].size(), 1u);  // one look, one reference
  EXPECT_EQ(j["references"][0]["exhausted"], 0);
  for (const auto& row : j["rows"]) {
    EXPECT_FALSE(row.contains("error")) << row.dump();
    EXPECT_GT(row["steps_mean"].get<double>(), 1);
    EXPECT_GT(row["evaluations_mean"].get<double>(), row["steps_mean"].get<double>());
    EXPECT_GE(row["depth_error_p99_px"].get<double>(), 0);
    EXPECT_LT(row["visible_percent"].get<double>(), 5);
  }
  // The last axis varies fastest; omega 1.5 marches fewer steps than omega 1.
  EXPECT_EQ(j["rows"][1]["knobs"], "omega=1 normals=tetrahedral");
  EXPECT_LT(j["rows"][2]["steps_mean"].get<double>(), j["rows"][0]["steps_mean"].get<double>());
  bool any_pareto = false;
  for (const auto& row : j["rows"]) any_pareto |= row["pareto"].get<bool>();
  EXPECT_TRUE(any_pareto);
  EXPECT_TRUE(fs::exists(out / "sweep.csv"));
  EXPECT_TRUE(fs::exists(out / "images" / "003.png"));
  EXPECT_TRUE(fs::exists(out / "images" / "reference-0.png"));
}

TEST(SweepCli, ABadKnobValueIsAnErrorBeforeAnythingRuns) {
  Finished r = run(std::string(SDFC_BENCH) + " sweep " + kScene + " --device cpu --omega 1,7 --out " +
              (fs::temp_directory_path() / "sdfc-sweep-bad").string());
  EXPECT_EQ(r.status, 2);  // a usage error
  EXPECT_NE(r.output.find("'omega' must be in [1, 2] (got 7)"), std::string::npos) << r.output;
}

TEST(SdfrStats, PrintsThePerPixelCosts) {
  const fs::path png = fs::temp_directory_path() / "sdfc-stats-test.png";
  Finished r = run(std::string(SDFR) + " " + kScene + " -o " + png.string() + " --device cpu --validation --size 64x48 --stats");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("rays: 3072 pixels, "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("march steps per pixel: mean "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("primitive evaluations per pixel: mean "), std::string::npos) << r.output;
  // The preset's epsilon fitted to the scene's view (passes/fit_to_view.h).
  EXPECT_NE(r.output.find("quality balanced: epsilon 0.00"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(", 512/512 steps"), std::string::npos) << r.output;
}

TEST(SdfrQualityFlags, ABadValueIsAUsageError) {
  Finished r = run(std::string(SDFR) + " " + kScene + " -o /dev/null --omega 9");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("'omega' must be in [1, 2] (got 9)"), std::string::npos) << r.output;
}

// sdfr refuses to draw over its input before rendering anything.
TEST(SdfrOutputs, APictureOverTheSceneIsRefused) {
  const fs::path scene = fs::temp_directory_path() / "sdfr-output-test.sdf";
  std::ofstream(scene) << "sphere { radius 1 }\n";
  Finished r = run(std::string(SDFR) + " " + scene.string() + " -o " + scene.string() + " --device cpu");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("is the input"), std::string::npos) << r.output;
  std::ifstream in(scene);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "sphere { radius 1 }\n");
  r = run(std::string(SDFR) + " " + scene.string() + " -o /dev/null --device cpu --size 16x16");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  fs::remove(scene);
}

TEST(SdfrQualityFlags, ACompiledShaderHasItsSettingsBakedIn) {
  const fs::path spv = fs::temp_directory_path() / "sdfc-quality-flags-test.spv";
  ASSERT_EQ(run(std::string(SDFC) + " " + kScene + " -o " + spv.string()).status, 0);
  Finished r = run(std::string(SDFR) + " " + spv.string() + " -o /dev/null --device cpu --omega 1.5");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("error: quality flags (omega=1.5) need the scene (.sdf)"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace sdfc
