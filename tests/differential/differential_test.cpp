// A bounded differential pass for CI: generated scenes (scene_generator.h),
// seeds [0, SDFC_DIFFERENTIAL_SEEDS) (default 48), each in every form against
// the reference (differential.h); then a share of deliberately invalid
// scenes, which must get a diagnostic and never an internal error. A failing
// scene is written to differential-failures/ in the working directory with
// its seed and bindings; `sdfc-difftest --seed N --reduce` shrinks it.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "differential.h"
#include "driver/compile.h"
#include "scene_generator.h"

namespace sdfc::differential {
namespace {

std::uint64_t seed_count() {
  const char* text = std::getenv("SDFC_DIFFERENTIAL_SEEDS");
  return text ? std::strtoull(text, nullptr, 10) : 48;
}

void save_failure(const GeneratedScene& scene, const Outcome& outcome) {
  std::filesystem::create_directories("differential-failures");
  std::ofstream file(fmt::format("differential-failures/seed-{}.sdf", scene.seed));
  file << "# sdfc-difftest --seed " << scene.seed;
  for (const std::string& b : parameter_bindings(scene)) file << " --param " << b;
  file << "\n";
  for (const std::string& f : outcome.failures) file << "# " << f << "\n";
  file << scene.source;
}

TEST(Differential, GeneratedScenesAgreeInEveryForm) {
  const std::uint64_t seeds = seed_count();
  std::size_t failed = 0;
  for (std::uint64_t seed = 0; seed < seeds; ++seed) {
    const GeneratedScene scene = generate_scene(seed);
    const Outcome outcome = run_scene(scene.source, parameter_bindings(scene));
    SCOPED_TRACE(fmt::format("seed {}:\n{}", seed, scene.source));
    EXPECT_TRUE(outcome.compiled) << outcome.compile_error;
    for (const std::string& f : outcome.failures) ADD_FAILURE() << f;
    if (!outcome.ok()) {
      ++failed;
      save_failure(scene, outcome);
    }
    for (const FormReport& r : outcome.forms)
      std::printf("seed %llu %-9s max |d - ref| %.3g, beyond the neighbourhood %.3g (%.3g of tolerance), %zu/%zu normals, "
                  "%zu/%zu materials off, image %.2f %% off\n",
                  static_cast<unsigned long long>(seed), r.form.c_str(), r.max_difference, r.max_field_error, r.max_field_error_scaled,
                  r.normal_failures, r.normals_checked, r.material_failures, r.materials_checked, 100 * r.image_off_fraction);
  }
  std::printf("%llu scenes, %zu failed\n", static_cast<unsigned long long>(seeds), failed);
}

// Every scene the tester found and the reducer shrank (found/*.sdf, each
// naming the bug it showed) stays fixed: its first line carries the
// bindings, as sdfc-difftest wrote them.
TEST(Differential, FoundScenesStayFixed) {
  std::size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SDFC_FOUND_DIR)) {
    if (entry.path().extension() != ".sdf") continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string source = text.str();
    std::vector<std::string> params;
    std::istringstream first(source.substr(0, source.find('\n')));
    for (std::string word; first >> word;)
      if (word == "--param" && first >> word) params.push_back(word);
    const Outcome outcome = run_scene(source, params);
    EXPECT_TRUE(outcome.compiled) << entry.path() << ": " << outcome.compile_error;
    for (const std::string& f : outcome.failures) ADD_FAILURE() << entry.path() << ": " << f;
    ++count;
  }
  std::printf("%zu found scenes\n", count);
}

TEST(Differential, InvalidScenesGetADiagnosticNeverAnInternalError) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const GeneratedScene scene = generate_scene(seed, {.invalid_share = 1});
    CompileOptions options;
    options.includes = false;
    options.stop_after_glsl = true;
    const CompileOutput out = compile_source("invalid.sdf", scene.source, options);
    EXPECT_FALSE(out.internal_error) << "seed " << seed << ": " << out.diagnostics << "\n" << scene.source;
    if (!scene.meant_valid) {
      EXPECT_FALSE(out.ok) << "seed " << seed << " (" << scene.invalid_reason << ") compiled:\n" << scene.source;
      EXPECT_NE(out.diagnostics.find("error:"), std::string::npos) << scene.source;
    }
  }
}

}  // namespace
}  // namespace sdfc::differential
