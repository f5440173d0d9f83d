// Golden files beside their inputs:
//   examples/NAME.sdf                 → NAME.expected.glsl, NAME.expected.ir
//   tests/compiler/diagnostics/X.sdf  → X.expected.txt (the full error text)
// Regenerate with tools/update-goldens.sh and read the diff before committing.
#include <filesystem>

#include <gtest/gtest.h>

#include "backend/spirv_backend.h"
#include "driver/compile.h"
#include "scene_helpers.h"

namespace sdfc {
namespace {

const std::string kRoot = SDFC_SOURCE_DIR;
constexpr const char* kUpdateHint = "\n(if the change is intended: tools/update-goldens.sh, then review git diff)";

CompileOutput compile_example(const std::string& relative, bool optimize) {
  CompileOptions options;
  options.optimize = optimize;
  return compile_source(relative, test::read_file(kRoot + "/" + relative), options);
}

TEST(Golden, EveryExampleHasGoldenGlslAndIr) {
  auto names = test::example_names();
  ASSERT_GE(names.size(), 6u);
  for (const std::string& name : names) {
    std::string rel = "examples/" + name + ".sdf";
    CompileOutput out = compile_example(rel, true);
    ASSERT_TRUE(out.ok) << rel << "\n" << out.diagnostics;
    EXPECT_EQ(out.glsl, test::read_file(kRoot + "/examples/" + name + ".expected.glsl")) << rel << kUpdateHint;
    EXPECT_EQ(out.ir_text, test::read_file(kRoot + "/examples/" + name + ".expected.ir")) << rel << kUpdateHint;
  }
}

TEST(Golden, EveryExampleSpirvPassesSpirvValAtEveryOptLevel) {
  for (const std::string& name : test::example_names()) {
    for (bool optimize : {false, true}) {
      CompileOutput out = compile_example("examples/" + name + ".sdf", optimize);
      ASSERT_TRUE(out.ok) << name << "\n" << out.diagnostics;
      ASSERT_FALSE(out.spirv.empty());
      EXPECT_EQ(out.spirv[0], 0x07230203u);
      EXPECT_EQ(backend::validate_spirv(out.spirv), "") << name << (optimize ? " -O" : " -O0");
    }
  }
}

TEST(Golden, DiagnosticsMatchTheirExpectedText) {
  std::string dir = kRoot + "/tests/compiler/diagnostics";
  int cases = 0;
  std::vector<std::filesystem::path> inputs;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".sdf") inputs.push_back(e.path());
  std::sort(inputs.begin(), inputs.end());
  for (const auto& path : inputs) {
    std::string rel = "tests/compiler/diagnostics/" + path.filename().string();
    CompileOptions options;
    options.stop_after_glsl = true;
    CompileOutput out = compile_source(rel, test::read_file(path.string()), options);
    std::string expected_path = (path.parent_path() / (path.stem().string() + ".expected.txt")).string();
    EXPECT_EQ(out.diagnostics, test::read_file(expected_path)) << rel << kUpdateHint;
    EXPECT_FALSE(out.ok) << rel << " should fail to compile";
    ++cases;
  }
  EXPECT_GE(cases, 3);
}

}  // namespace
}  // namespace sdfc
