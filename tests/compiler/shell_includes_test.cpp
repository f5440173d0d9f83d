// Shells over the public API: a program includes the public header
// (<sdfc/sdfc.h>), the shells' shared helpers (shell/) and its own folder's
// files, never the compiler's insides: sdfr (runtime/), sdfview (viewer/),
// which sees a compiled scene through its reflection (viewer/scene_facts.h),
// and sdfc-bench (bench/), whose sweep takes the CPU reference's picture of
// the file from accuracy/scene_reference.h (the oracle, which reads the IR).
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <gtest/gtest.h>

namespace sdfc {
namespace {

namespace fs = std::filesystem;

// The compiler's folders (compiler/*), as include paths name them.
std::vector<std::string> compiler_folders() {
  std::vector<std::string> out;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(SDFC_SOURCE_DIR) / "compiler"))
    if (e.is_directory()) out.push_back(e.path().filename().string());
  return out;
}

// Every include in `folder` that names one of the compiler's folders.
void expect_no_compiler_includes(const std::string& folder, std::size_t at_least) {
  const std::vector<std::string> folders = compiler_folders();
  ASSERT_FALSE(folders.empty());
  const std::regex include(R"(^\s*#\s*include\s*"([^"/]+)/)");
  std::size_t files = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(SDFC_SOURCE_DIR) / folder)) {
    if (e.path().extension() != ".cpp" && e.path().extension() != ".h") continue;
    ++files;
    std::ifstream in(e.path());
    std::size_t number = 0;
    for (std::string line; std::getline(in, line);) {
      ++number;
      std::smatch m;
      if (std::regex_search(line, m, include))
        EXPECT_EQ(std::find(folders.begin(), folders.end(), m[1].str()), folders.end())
            << folder << "/" << e.path().filename().string() << ":" << number << " includes the compiler's " << m[1]
            << "/: " << line;
    }
  }
  EXPECT_GE(files, at_least) << folder;
}

TEST(ShellIncludes, SdfrUsesOnlyThePublicApi) { expect_no_compiler_includes("runtime", 6); }
TEST(ShellIncludes, SdfviewUsesOnlyThePublicApi) { expect_no_compiler_includes("viewer", 10); }
TEST(ShellIncludes, SdfcBenchUsesOnlyThePublicApi) { expect_no_compiler_includes("bench", 10); }

}  // namespace
}  // namespace sdfc
