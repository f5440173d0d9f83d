// Includes and depfiles: files found relative to the including file,
// diagnostics that point into them with the include chain, cycles and missing
// files as errors, and `sdfc -M` / `-MD` rules listing every file read.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "driver/compile.h"
#include "scene_helpers.h"

namespace sdfc {
namespace {

namespace fs = std::filesystem;
using test::has;

class Includes : public test::ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    fs::create_directories(dir_ / "lib");
  }
  CompileOutput compile(const std::string& name) const {
    CompileOptions options;
    options.stop_after_glsl = true;
    return compile_file(path(name), options);
  }
  int sdfc(const std::string& args) const {
    const std::string cmd = "cd " + dir_.string() + " && " + SDFC_BINARY + " " + args + " >stdout 2>stderr";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

TEST_F(Includes, SharedMaterialsAndShapesFromAnotherFile) {
  write("lib/materials.sdf", "material red { diffuse 1 0 0 }\nlet size = 0.5\ninclude \"shapes.sdf\"\n");
  write("lib/shapes.sdf", "shape ball { sphere { radius size; material red } }\n");
  write("scene.sdf", "include \"lib/materials.sdf\"\nball { position 1 0 0 }\n");
  const CompileOutput out = compile("scene.sdf");
  ASSERT_TRUE(out.ok) << out.diagnostics;
  ASSERT_EQ(out.dependencies.size(), 2u);
  EXPECT_EQ(out.dependencies[0], path("lib/materials.sdf"));
  EXPECT_EQ(out.dependencies[1], path("lib/shapes.sdf")) << "relative to the including file, not the scene";
  ASSERT_TRUE(out.module);
  EXPECT_EQ(out.module->materials.at(0).name, "red");
}

TEST_F(Includes, AnErrorInAnIncludedFileShowsTheChain) {
  write("lib/a.sdf", "include \"b.sdf\"\n");
  write("lib/b.sdf", "\nmaterial m { diffuse -1 0 0 }\n");
  write("scene.sdf", "sphere { }\ninclude \"lib/a.sdf\"\n");
  const CompileOutput out = compile("scene.sdf");
  EXPECT_FALSE(out.ok);
  const std::string expected = "In file included from " + path("scene.sdf") + ":2:\n" + "In file included from " + path("lib/a.sdf") +
                               ":1:\n" + path("lib/b.sdf") + ":2:22: error: 'diffuse' must not be negative (got -1)\n";
  EXPECT_TRUE(has(out.diagnostics, expected)) << out.diagnostics;
}

TEST_F(Includes, ErrorsComeWhereTheFileWasIncluded) {
  write("inc.sdf", "sphere { radius -1 }\n");
  write("scene.sdf", "box { size 0 }\ninclude \"inc.sdf\"\ntorus { tube -1 }\n");
  const std::string text = compile("scene.sdf").diagnostics;
  const auto first = text.find("scene.sdf:1:"), second = text.find("inc.sdf:1:"), third = text.find("scene.sdf:3:");
  ASSERT_NE(second, std::string::npos) << text;
  EXPECT_LT(first, second);
  EXPECT_LT(second, third) << text;
}

TEST_F(Includes, CyclesAndMissingFilesAreErrors) {
  write("a.sdf", "include \"b.sdf\"\n");
  write("b.sdf", "include \"a.sdf\"\n");
  write("scene.sdf", "include \"a.sdf\"\ninclude \"missing.sdf\"\ninclude \"lib\"\nsphere { }\n");
  const std::string text = compile("scene.sdf").diagnostics;
  EXPECT_TRUE(has(text, "b.sdf:1:1: error: '" + path("a.sdf") + "' includes itself (an include cycle)")) << text;
  EXPECT_TRUE(has(text, "note: '" + path("a.sdf") + "' was included here")) << text;
  EXPECT_TRUE(has(text, "scene.sdf:2:1: error: cannot open included file '" + path("missing.sdf") + "'")) << text;
  EXPECT_TRUE(has(text, "is a directory, not a scene file")) << text;
}

TEST_F(Includes, AFileIncludingItselfIsACycle) {
  write("scene.sdf", "sphere { }\ninclude \"scene.sdf\"\n");
  EXPECT_TRUE(has(compile("scene.sdf").diagnostics, "includes itself (an include cycle)"));
}

TEST_F(Includes, OnlyAtTheTopLevel) {
  write("m.sdf", "material red { }\n");
  write("scene.sdf", "group { include \"m.sdf\"\n sphere { } }\n");
  EXPECT_TRUE(has(compile("scene.sdf").diagnostics, "'include' is allowed only at the top level of a file"));
}

TEST_F(Includes, DepfileFlagsWriteTheRule) {
  write("lib/m.sdf", "material red { diffuse 1 0 0 }\n");
  write("my scene.sdf", "include \"lib/m.sdf\"\nsphere { material red }\n");
  // -M: the rule alone, on stdout; the target defaults to the output.
  ASSERT_EQ(sdfc("'my scene.sdf' -M -o out.spv"), 0) << test::read_file(path("stderr"));
  EXPECT_EQ(test::read_file(path("stdout")), "out.spv: my\\ scene.sdf \\\n  lib/m.sdf\n");
  EXPECT_FALSE(fs::exists(path("out.spv"))) << "-M compiles nothing";
  // -MD: the shader and out.spv.d; -MF and -MT choose the file and target.
  ASSERT_EQ(sdfc("'my scene.sdf' -MD -o out.spv"), 0) << test::read_file(path("stderr"));
  EXPECT_TRUE(fs::exists(path("out.spv")));
  EXPECT_EQ(test::read_file(path("out.spv.d")), "out.spv: my\\ scene.sdf \\\n  lib/m.sdf\n");
  ASSERT_EQ(sdfc("'my scene.sdf' -MD -MF deps/x.d -MT build/x.spv -o out.spv"), 2) << "no such directory: a usage error";
  fs::create_directories(path("deps"));
  ASSERT_EQ(sdfc("'my scene.sdf' -MD -MF deps/x.d -MT build/x.spv -o out.spv"), 0) << test::read_file(path("stderr"));
  EXPECT_EQ(test::read_file(path("deps/x.d")), "build/x.spv: my\\ scene.sdf \\\n  lib/m.sdf\n");
  // A scene with errors writes no depfile, as it writes no shader.
  write("bad.sdf", "include \"lib/m.sdf\"\nsphere { radius -1 }\n");
  EXPECT_EQ(sdfc("bad.sdf -MD -o bad.spv"), 1);
  EXPECT_FALSE(fs::exists(path("bad.spv.d")));
  EXPECT_EQ(sdfc("bad.sdf -MF"), 2) << "-MF needs a value";
}

}  // namespace
}  // namespace sdfc
