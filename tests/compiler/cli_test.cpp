// The sdfc command line, run as a user would run it.
#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scene_helpers.h"

namespace sdfc {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code;
  std::string out, err;
};

class Cli : public test::ScratchDirTest {
 protected:
  CliRun sdfc(const std::string& args) const {
    std::string cmd = std::string(SDFC_BINARY) + " " + args + " >" + path("stdout") + " 2>" + path("stderr");
    int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::read_file(path("stdout")), test::read_file(path("stderr"))};
  }
};

TEST_F(Cli, CompilesToValidatedSpirv) {
  write("s.sdf", "sphere { radius 1 }\n");
  CliRun r = sdfc(path("s.sdf") + " -o " + path("s.spv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string bytes = test::read_file(path("s.spv"));
  ASSERT_GE(bytes.size(), 20u);
  EXPECT_EQ(static_cast<unsigned char>(bytes[0]), 0x03);  // 0x07230203 little-endian
  EXPECT_EQ(static_cast<unsigned char>(bytes[3]), 0x07);
  for (const auto& entry : fs::directory_iterator(dir_))  // no temporary left behind
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

// Output onto the input, by its name or another: refused, the scene intact.
TEST_F(Cli, AnOutputThatIsTheInputIsRefused) {
  write("s.sdf", "sphere { radius 1 }\n");
  fs::create_symlink(path("s.sdf"), path("link.spv"));
  for (const char* output : {"s.sdf", "link.spv"}) {
    CliRun r = sdfc(path("s.sdf") + " -o " + path(output));
    EXPECT_EQ(r.exit_code, 2) << output;  // an I/O error
    EXPECT_NE(r.err.find("is the input"), std::string::npos) << r.err;
    EXPECT_EQ(test::read_file(path("s.sdf")), "sphere { radius 1 }\n");
  }
  fs::create_directories(path("out.spv"));
  CliRun r = sdfc(path("s.sdf") + " -o " + path("out.spv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
}

// The shader and its sidecar are replaced together: when the sidecar cannot
// be written, the old shader stays.
TEST_F(Cli, ShaderAndSidecarAreReplacedTogetherOrNotAtAll) {
  write("s.sdf", "sphere { radius 1 }\n");
  write("out.spv", "old shader");
  fs::create_directories(path("out.spv.scene"));  // where the sidecar must go
  CliRun r = sdfc(path("s.sdf") + " --backend interpret -o " + path("out.spv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::read_file(path("out.spv")), "old shader");
  fs::remove(path("out.spv.scene"));
  r = sdfc(path("s.sdf") + " --backend interpret -o " + path("out.spv"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(test::read_file(path("out.spv")), "old shader");
  EXPECT_TRUE(fs::is_regular_file(path("out.spv.scene")));
}

// A character device is written in place, never replaced by a rename.
TEST_F(Cli, ADeviceOutputIsWrittenNotReplaced) {
  write("s.sdf", "sphere { radius 1 }\n");
  CliRun r = sdfc(path("s.sdf") + " -o /dev/null");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

// Nothing goes beside a device: -o /dev/null (here through a link to it, so
// that a wrong sidecar lands in the scratch directory) writes no scene
// buffer and no default depfile.
TEST_F(Cli, NoSidecarOrDepfileBesideADevice) {
  write("s.sdf", "sphere { radius 1 }\n");
  fs::create_symlink("/dev/null", path("null"));
  CliRun r = sdfc(path("s.sdf") + " --backend interpret -MD -o " + path("null"));
  EXPECT_EQ(r.exit_code, 2) << "-MD beside a device needs -MF: " << r.err;
  EXPECT_NE(r.err.find("-MD with -o " + path("null") + " needs -MF FILE"), std::string::npos) << r.err;
  r = sdfc(path("s.sdf") + " --backend interpret -o " + path("null"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(path("null.scene")));
  EXPECT_FALSE(fs::exists(path("null.d")));
  EXPECT_TRUE(fs::is_character_file(path("null")));
}

TEST_F(Cli, ErrorsExitNonZeroAndWriteNothing) {
  write("bad.sdf", "sphere {\n  radius -1\n}\n");
  CliRun r = sdfc(path("bad.sdf") + " -o " + path("bad.spv"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.sdf:2:10: error: 'radius' must be greater than 0 (got -1)\n  radius -1\n         ^~\n"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(path("bad.spv")));
  EXPECT_FALSE(fs::exists(path("bad.spv.tmp")));
}

TEST_F(Cli, FailedCompileLeavesAnExistingOutputUntouched) {
  write("bad.sdf", "sphere { radius 0 }");
  write("out.spv", "previous");
  EXPECT_EQ(sdfc(path("bad.sdf") + " -o " + path("out.spv")).exit_code, 1);
  EXPECT_EQ(test::read_file(path("out.spv")), "previous");
}

// Exit statuses (shell/exit_codes.h): 1 for the scene's errors, 2 for usage and I/O.
TEST_F(Cli, MissingInputAndUnwritableOutputAreErrors) {
  CliRun missing = sdfc(path("nope.sdf"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("cannot open"), std::string::npos) << missing.err;
  write("s.sdf", "sphere { }");
  CliRun unwritable = sdfc(path("s.sdf") + " -o " + path("no/such/dir/s.spv"));
  EXPECT_EQ(unwritable.exit_code, 2);
  EXPECT_NE(unwritable.err.find("cannot write"), std::string::npos) << unwritable.err;
  EXPECT_EQ(sdfc(path("s.sdf") + " --no-such-flag").exit_code, 2);
  EXPECT_EQ(sdfc(path("s.sdf") + " -ferror-limit=x").exit_code, 2);
  EXPECT_EQ(sdfc(dir_.string()).exit_code, 2);  // a directory
}

TEST_F(Cli, EmitsTextForms) {
  write("s.sdf", "sphere { }\n");
  CliRun ir = sdfc(path("s.sdf") + " --emit ir");
  ASSERT_EQ(ir.exit_code, 0) << ir.err;
  EXPECT_NE(ir.out.find("%0 = sphere radius 1 material #0"), std::string::npos) << ir.out;
  CliRun glsl = sdfc(path("s.sdf") + " --emit glsl");
  EXPECT_EQ(glsl.out.rfind("#version 450", 0), 0u);
  CliRun asm_text = sdfc(path("s.sdf") + " --emit spvasm -O0");
  EXPECT_NE(asm_text.out.find("OpEntryPoint GLCompute"), std::string::npos);
  CliRun bad_emit = sdfc(path("s.sdf") + " --emit png");
  EXPECT_NE(bad_emit.exit_code, 0);
}

// --emit grid describes each scene grid; --scene-grids picks tables or grids.
TEST_F(Cli, EmitsTheSceneGrids) {
  std::string scene = "camera { position 0 10 -20 }\n";
  for (int i = 0; i < 200; ++i) scene += "sphere { radius 0.4; position " + std::to_string(i % 20) + " 0 " + std::to_string(i / 20) + " }\n";
  write("big.sdf", scene);
  CliRun grid = sdfc(path("big.sdf") + " --emit grid --scene-grids always");
  ASSERT_EQ(grid.exit_code, 0) << grid.err;
  EXPECT_NE(grid.out.find("grid 0: 200 operands in the grid, 0 kept inline"), std::string::npos) << grid.out;
  EXPECT_NE(grid.out.find("lists of operands: mean"), std::string::npos) << grid.out;
  EXPECT_NE(grid.out.find("bytes ("), std::string::npos) << grid.out;
  CliRun off = sdfc(path("big.sdf") + " --emit grid --scene-grids off");
  ASSERT_EQ(off.exit_code, 0) << off.err;
  EXPECT_NE(off.out.find("no scene grid"), std::string::npos) << off.out;
  CliRun glsl = sdfc(path("big.sdf") + " --emit glsl --scene-grids off");
  EXPECT_NE(glsl.out.find("table_union("), std::string::npos);
  EXPECT_NE(sdfc(path("big.sdf") + " --scene-grids sometimes").exit_code, 0);
  // The shader and its buffer: the grid's words travel in the sidecar.
  CliRun spv = sdfc(path("big.sdf") + " -o " + path("big.spv"));
  ASSERT_EQ(spv.exit_code, 0) << spv.err;
  EXPECT_GT(test::read_file(path("big.spv.scene")).size(), 1000u);
}

TEST_F(Cli, PrintsIrAfterPasses) {
  write("s.sdf", "group { position 1 0 0\n sphere { } }\n");
  CliRun r = sdfc(path("s.sdf") + " --emit ir --print-ir-after=fuse-transforms -o " + path("ir.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("; IR after fuse-transforms\n"), std::string::npos) << r.err;
  CliRun all = sdfc(path("s.sdf") + " --print-ir-after-all -o " + path("x.spv"));
  EXPECT_NE(all.err.find("; IR after lower\n"), std::string::npos) << all.err;
  CliRun unknown = sdfc(path("s.sdf") + " --print-ir-after=nonsense");
  EXPECT_EQ(unknown.exit_code, 1);
}

TEST_F(Cli, VersionAndHelp) {
  CliRun v = sdfc("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.out.find("sdfc 0.1.0"), std::string::npos);
  CliRun h = sdfc("--help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("--emit"), std::string::npos);
}

TEST_F(Cli, OptimizationLevels) {
  write("s.sdf", "sphere { }\nunion box { position 2 0 0 }\n");
  ASSERT_EQ(sdfc(path("s.sdf") + " -O0 -o " + path("o0.spv")).exit_code, 0);
  ASSERT_EQ(sdfc(path("s.sdf") + " -O -o " + path("o1.spv")).exit_code, 0);
  EXPECT_NE(test::read_file(path("o0.spv")), test::read_file(path("o1.spv")));
}

// The camera-relative shift is on by default and visible in the IR;
// --absolute-coordinates keeps world coordinates.
TEST_F(Cli, AbsoluteCoordinatesTurnsOffTheCameraRelativeShift) {
  write("s.sdf", "camera { position 1000000 2 0; target 1000000 0 5 }\nsphere { position 1000000 0 5 }\n");
  CliRun relative = sdfc(path("s.sdf") + " --emit ir");
  ASSERT_EQ(relative.exit_code, 0) << relative.err;
  EXPECT_NE(relative.out.find("camera position 0 0 0 "), std::string::npos) << relative.out;
  EXPECT_NE(relative.out.find("world_origin 1000000 2 0\n"), std::string::npos) << relative.out;
  EXPECT_NE(relative.out.find("offset 0 2 -5 "), std::string::npos) << relative.out;
  CliRun absolute = sdfc(path("s.sdf") + " --emit ir --absolute-coordinates");
  ASSERT_EQ(absolute.exit_code, 0) << absolute.err;
  EXPECT_NE(absolute.out.find("camera position 1000000 2 0 "), std::string::npos) << absolute.out;
  EXPECT_EQ(absolute.out.find("world_origin"), std::string::npos);
  EXPECT_NE(absolute.out.find("offset -1000000 0 -5 "), std::string::npos) << absolute.out;
}

}  // namespace
}  // namespace sdfc

namespace sdfc {
namespace {

TEST_F(Cli, SelectsAndListsPasses) {
  CliRun list = sdfc("--list-passes");
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_NE(list.out.find("union-bvh"), std::string::npos) << list.out;
  EXPECT_NE(list.out.find("step-scale"), std::string::npos);
  // The camera at the origin: the camera-relative shift adds no transform.
  write("s.sdf", "camera { position 0 0 0; target 0 0 1 }\ngroup { position 1 0 0\n sphere { position -1 0 0 } }\n");
  CliRun only_bvh = sdfc(path("s.sdf") + " --emit ir --passes=union-bvh");
  ASSERT_EQ(only_bvh.exit_code, 0) << only_bvh.err;
  EXPECT_NE(only_bvh.out.find("= transform"), std::string::npos) << "fuse-transforms did not run, so transforms remain";
  CliRun all = sdfc(path("s.sdf") + " --emit ir");
  EXPECT_EQ(all.out.find("= transform"), std::string::npos) << all.out;
  EXPECT_EQ(sdfc(path("s.sdf") + " --passes=nope").exit_code, 1);
}

// glslc's spellings: -E is --emit glsl; -mfmt=c and num are the words as text
// (the same words as the binary); a bad -mfmt is a usage error (2).
TEST_F(Cli, SpeaksGlslcsOutputFlags) {
  write("s.sdf", "sphere { radius 1 }\n");
  CliRun glsl = sdfc(path("s.sdf") + " --emit glsl");
  CliRun e = sdfc(path("s.sdf") + " -E");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_EQ(e.out, glsl.out);
  EXPECT_NE(e.out.find("#version 450"), std::string::npos);
  ASSERT_EQ(sdfc(path("s.sdf") + " -o " + path("s.spv")).exit_code, 0);
  const std::string binary = test::read_file(path("s.spv"));
  for (const char* format : {"c", "num"}) {
    CliRun r = sdfc(path("s.sdf") + " -mfmt=" + format + " -o -");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.front() == '{', std::string(format) == "c") << r.out.substr(0, 40);
    std::string words;
    for (std::size_t at = r.out.find("0x"); at != std::string::npos; at = r.out.find("0x", at + 2)) {
      std::uint32_t w = static_cast<std::uint32_t>(std::stoul(r.out.substr(at, 10), nullptr, 16));
      words.append(reinterpret_cast<const char*>(&w), 4);
    }
    EXPECT_EQ(words, binary) << format;
  }
  CliRun bad = sdfc(path("s.sdf") + " -mfmt=hex");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("-mfmt=hex"), std::string::npos) << bad.err;
  EXPECT_EQ(sdfc(path("s.sdf") + " -mfmt=c --emit glsl").exit_code, 2) << "-mfmt formats SPIR-V only";
}

// --target-env picks the SPIR-V version glslc would: 1.0, 1.3, 1.5, 1.6.
TEST_F(Cli, TargetEnvSetsTheSpirvVersion) {
  write("s.sdf", "sphere { radius 1 }\n");
  const std::pair<const char*, std::uint32_t> envs[] = {
      {"vulkan", 0x00010000},    {"vulkan1.0", 0x00010000}, {"vulkan1.1", 0x00010300},
      {"vulkan1.2", 0x00010500}, {"vulkan1.3", 0x00010600}};
  for (const auto& [env, version] : envs) {
    CliRun r = sdfc(path("s.sdf") + " --target-env=" + env + " -o " + path("s.spv"));
    ASSERT_EQ(r.exit_code, 0) << env << r.err;
    std::string bytes = test::read_file(path("s.spv"));
    std::uint32_t word = 0;
    std::memcpy(&word, bytes.data() + 4, 4);
    EXPECT_EQ(word, version) << env;
  }
  EXPECT_EQ(sdfc(path("s.sdf") + " --target-env=vulkan9").exit_code, 2);
}

// Reflection: --emit reflection, a .json output name, or --reflection FILE
// beside the shader (written with it, or not at all).
TEST_F(Cli, WritesReflectionBesideTheShader) {
  write("s.sdf", "param r { default 1; min 0.5; max 2 }\nsphere { radius r }\n");
  CliRun emitted = sdfc(path("s.sdf") + " --emit reflection");
  ASSERT_EQ(emitted.exit_code, 0) << emitted.err;
  EXPECT_EQ(nlohmann::json::parse(emitted.out)["parameters"][0]["name"], "r");
  ASSERT_EQ(sdfc(path("s.sdf") + " -o " + path("s.json")).exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(test::read_file(path("s.json")))["version"], 1);
  CliRun both = sdfc(path("s.sdf") + " -o " + path("s.spv") + " --reflection " + path("s.spv.json"));
  ASSERT_EQ(both.exit_code, 0) << both.err;
  nlohmann::json doc = nlohmann::json::parse(test::read_file(path("s.spv.json")));
  EXPECT_EQ(doc["shader"]["file"], path("s.spv"));
  EXPECT_EQ(doc["shader"]["bytes"], test::read_file(path("s.spv")).size());
  // An unwritable reflection leaves the old shader in place.
  CliRun blocked = sdfc(path("s.sdf") + " -o " + path("new.spv") + " --reflection " + path("no/such/dir/s.json"));
  EXPECT_EQ(blocked.exit_code, 2);
  EXPECT_FALSE(fs::exists(path("new.spv")));
}

// --diagnostics-format: JSON or SARIF on stderr, the exit status unchanged;
// text stays the default. The exit statuses: 0, 1 (the scene's errors), 2
// (usage, unreadable input).
TEST_F(Cli, DiagnosticsAsJsonAndSarifWithTheSameExitStatus) {
  write("bad.sdf", "sphere { radiu 1 }\n");
  CliRun text = sdfc(path("bad.sdf"));
  EXPECT_EQ(text.exit_code, 1);
  EXPECT_NE(text.err.find("bad.sdf:1:10: error:"), std::string::npos) << text.err;
  CliRun json = sdfc(path("bad.sdf") + " --diagnostics-format=json");
  EXPECT_EQ(json.exit_code, 1);
  nlohmann::json doc = nlohmann::json::parse(json.err);
  ASSERT_EQ(doc["diagnostics"].size(), 1u);
  EXPECT_EQ(doc["diagnostics"][0]["line"], 1);
  EXPECT_EQ(doc["diagnostics"][0]["column"], 10);
  EXPECT_EQ(doc["errors"], 1);
  CliRun sarif = sdfc(path("bad.sdf") + " --diagnostics-format=sarif");
  EXPECT_EQ(sarif.exit_code, 1);
  EXPECT_EQ(nlohmann::json::parse(sarif.err)["runs"][0]["results"][0]["level"], "error");
  CliRun missing = sdfc(path("missing.sdf") + " --diagnostics-format=json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(nlohmann::json::parse(missing.err)["diagnostics"][0]["code"], "E701");
  EXPECT_EQ(sdfc(path("bad.sdf") + " --diagnostics-format=xml").exit_code, 2);
}

}  // namespace
}  // namespace sdfc
