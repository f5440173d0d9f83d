// Shared by the compiler tests: scene text → tokens, AST, IR, diagnostics.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "diag/diagnostics.h"
#include "ir/ir.h"
#include "syntax/ast.h"
#include "syntax/token.h"

namespace sdfc::test {

struct Lowered {
  std::optional<ir::Module> module;
  std::string diagnostics;  // rendered
};

Lowered lower_text(const std::string& source, const std::string& path = "test.sdf");
// Lowers and asserts success (fails the test with the diagnostics otherwise).
// `path`: where the scene is, for its includes and its diagnostics.
ir::Module module_from(const std::string& source, const std::string& path = "test.sdf");
// The rendered diagnostics of a full compile to GLSL.
std::string errors_of(const std::string& source, const std::string& path = "test.sdf");

// The generated GLSL of a scene (asserting it compiles).
std::string glsl_of(const std::string& source, bool optimize = true);
bool has(const std::string& text, const std::string& what);

std::string read_file(const std::string& path);
std::vector<std::string> example_names();  // examples/*.sdf stems, sorted

// A fixture with a fresh directory of its own per test (removed after it),
// for tests that write scenes and run the compiler on files.
class ScratchDirTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const;
  std::filesystem::path dir_;
};

}  // namespace sdfc::test
