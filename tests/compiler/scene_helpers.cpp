#include "scene_helpers.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "driver/compile.h"
#include "lower/lower.h"
#include "syntax/parser.h"

namespace sdfc::test {

Lowered lower_text(const std::string& source, const std::string& path) {
  SourceSet sources(SourceFile(path, source));
  Includes includes(sources, kMaxSourceBytes);
  Diagnostics diags;
  ast::File tree = parse(sources, diags, &includes);
  Lowered out;
  out.module = lower(tree, diags);
  out.diagnostics = render_all(diags, sources);
  return out;
}

ir::Module module_from(const std::string& source, const std::string& path) {
  Lowered l = lower_text(source, path);
  EXPECT_TRUE(l.module.has_value()) << l.diagnostics;
  if (!l.module) return ir::Module{};
  return std::move(*l.module);
}

std::string errors_of(const std::string& source, const std::string& path) {
  CompileOptions options;
  options.stop_after_glsl = true;
  return compile_source(path, source, options).diagnostics;
}

std::string glsl_of(const std::string& source, bool optimize) {
  CompileOptions options;
  options.optimize = optimize;
  options.stop_after_glsl = true;
  CompileOutput out = compile_source("t.sdf", source, options);
  EXPECT_TRUE(out.ok) << out.diagnostics;
  return out.glsl;
}

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> example_names() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SDFC_SOURCE_DIR) + "/examples"))
    if (e.path().extension() == ".sdf") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

void ScratchDirTest::SetUp() {
  dir_ = std::filesystem::temp_directory_path() /
         ("sdfc_test_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() +
          "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir_);
  std::filesystem::create_directories(dir_);
}

void ScratchDirTest::TearDown() { std::filesystem::remove_all(dir_); }

void ScratchDirTest::write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }

}  // namespace sdfc::test
