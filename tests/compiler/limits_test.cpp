// The compiler's limits (grammar/reference.md, "Limits"): inputs beyond them
// are clear errors, never a crash or a flood of text.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "codegen/glsl_literals.h"
#include "diag/diagnostics.h"
#include "driver/compile.h"
#include "scene_helpers.h"
#include "syntax/parser.h"

namespace sdfc {
namespace {

using test::errors_of;

std::string nested_groups(int depth) {
  std::string s;
  for (int i = 0; i < depth; ++i) s += "group {\n";
  s += "sphere { }\n";
  for (int i = 0; i < depth; ++i) s += "}\n";
  return s;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// 100 000 levels would overflow the stack of any recursive stage; the parser
// refuses the block past the limit and skips its contents.
TEST(Limits, NestingBeyondTheLimitIsOneErrorNotACrash) {
  std::string errors = errors_of(nested_groups(100000));
  EXPECT_EQ(count(errors, "error:"), 1u) << errors.substr(0, 2000);
  EXPECT_NE(errors.find(fmt::format("test.sdf:{}:1: error: blocks nest more than {} deep", kMaxNesting + 1, kMaxNesting)),
            std::string::npos)
      << errors.substr(0, 2000);
}

TEST(Limits, NestingAtTheLimitCompiles) {
  // kMaxNesting blocks: kMaxNesting - 1 groups and the sphere in them.
  CompileOptions options;
  options.stop_after_glsl = true;
  CompileOutput out = compile_source("deep.sdf", nested_groups(kMaxNesting - 1), options);
  EXPECT_TRUE(out.ok) << out.diagnostics.substr(0, 2000);
}

std::string spheres(std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += fmt::format("sphere {{ position {} 0 0 }}\n", i);
  return s;
}

std::string lights(std::size_t n) {
  std::string s = "sphere { }\n";
  for (std::size_t i = 0; i < n; ++i) s += fmt::format("point_light {{ position {} 5 0; intensity 0.001 }}\n", i);
  return s;
}

// One error, at the first object past the limit, then nothing more about objects.
TEST(Limits, ObjectsBeyondTheLimitAreOneErrorAtTheFirstTooMany) {
  const std::string source = spheres(ir::kMaxObjects + 10);
  std::string errors = errors_of(source);
  EXPECT_EQ(count(errors, "error:"), 1u) << errors.substr(0, 2000);
  EXPECT_NE(errors.find(fmt::format("test.sdf:{}:1: error: a scene can have at most {} objects (groups included)",
                                    ir::kMaxObjects + 1, ir::kMaxObjects)),
            std::string::npos)
      << errors.substr(0, 2000);
}

// Groups count: a group of one sphere is two objects.
TEST(Limits, GroupsCountAsObjects) {
  std::string source;
  for (std::size_t i = 0; i < ir::kMaxObjects / 2 + 1; ++i) source += "group { sphere { } }\n";
  EXPECT_NE(errors_of(source).find("at most 100000 objects"), std::string::npos);
}

TEST(Limits, ObjectsAtTheLimitLowerWithoutError) {
  test::Lowered lowered = test::lower_text(spheres(ir::kMaxObjects));
  EXPECT_TRUE(lowered.module.has_value()) << lowered.diagnostics.substr(0, 2000);
}

// At -O0 a list stays one left-deep chain of unions, 5 000 deep: the emitter
// once recursed down it and crashed.
TEST(Limits, A5000ObjectListAtO0IsEmittedWithoutRecursion) {
  CompileOptions options;
  options.optimize = false;
  options.stop_after_glsl = true;
  CompileOutput out = compile_source("long.sdf", spheres(5000), options);
  EXPECT_TRUE(out.ok) << out.diagnostics.substr(0, 2000);
  EXPECT_EQ(count(out.glsl, "sd_sphere(p"), 5000u);  // one call per sphere
}

TEST(Limits, LightsBeyondTheLimitAreOneError) {
  std::string errors = errors_of(lights(ir::kMaxLights + 5));
  EXPECT_EQ(count(errors, "error:"), 1u) << errors.substr(0, 2000);
  EXPECT_NE(errors.find(fmt::format("test.sdf:{}:1: error: a scene can have at most {} lights", ir::kMaxLights + 2,
                                    ir::kMaxLights)),
            std::string::npos)
      << errors.substr(0, 2000);
  test::Lowered lowered = test::lower_text(lights(ir::kMaxLights));
  ASSERT_TRUE(lowered.module.has_value()) << lowered.diagnostics.substr(0, 2000);
  EXPECT_EQ(lowered.module->lights.size(), ir::kMaxLights);
}

// Refused before lexing, so a huge file costs nothing; a file read from disk
// is read only up to one byte past the limit.
TEST(Limits, AFileLargerThanTheLimitIsRefused) {
  std::string source = "sphere { }\n";
  source.resize(kMaxSourceBytes + 1, '#');
  CompileOutput out = compile_source("big.sdf", source, {});
  EXPECT_FALSE(out.ok);
  EXPECT_EQ(out.diagnostics, "big.sdf: error: the file is larger than 16 MiB, the limit for a scene file\n");

  const std::string path = ::testing::TempDir() + "big.sdf";
  { std::ofstream(path, std::ios::binary) << source; }
  out = compile_file(path, {});
  EXPECT_EQ(out.diagnostics, path + ": error: the file is larger than 16 MiB, the limit for a scene file\n");
  std::remove(path.c_str());
}

TEST(Limits, AFileAtTheLimitIsRead) {
  std::string source = "sphere { }\n";
  source.resize(kMaxSourceBytes, '#');  // the rest is one comment line
  CompileOptions options;
  options.stop_after_glsl = true;
  EXPECT_TRUE(compile_source("big.sdf", source, options).ok);
}

// As clang: 20 errors shown by default, then one line, and the true count.
TEST(Limits, ErrorsStopAfterTheErrorLimit) {
  std::string source;
  for (int i = 0; i < 50; ++i) source += "sphere { radius -1 }\n";
  CompileOptions options;
  CompileOutput out = compile_source("bad.sdf", source, options);
  EXPECT_EQ(count(out.diagnostics, ": error: "), kDefaultErrorLimit);
  EXPECT_NE(out.diagnostics.find("bad.sdf: fatal error: too many errors emitted, stopping now [-ferror-limit=20]\n50 errors generated.\n"),
            std::string::npos)
      << out.diagnostics;
  options.error_limit = 0;
  EXPECT_EQ(count(compile_source("bad.sdf", source, options).diagnostics, ": error: "), 50u);
  options.error_limit = 3;
  EXPECT_EQ(count(compile_source("bad.sdf", source, options).diagnostics, ": error: "), 3u);
}

// A 100 000-character line is shown as a window around the caret, which
// still points at the offending text.
TEST(Limits, LongLinesAreCutAroundTheCaret) {
  std::string line = "sphere { radius 1 }";
  while (line.size() < 100000) line += " sphere { radius 1 }";
  line += " sphere { radus 1 }";
  std::string errors = errors_of(line);
  std::size_t first_newline = errors.find('\n');
  std::size_t second_newline = errors.find('\n', first_newline + 1);
  std::string shown = errors.substr(first_newline + 1, second_newline - first_newline - 1);
  std::string caret = errors.substr(second_newline + 1, errors.find('\n', second_newline + 1) - second_newline - 1);
  EXPECT_LE(shown.size(), kShownLineWidth + 6);
  EXPECT_TRUE(shown.starts_with("..."));
  std::size_t at = caret.find('^');
  ASSERT_NE(at, std::string::npos) << caret;
  EXPECT_EQ(shown.substr(at, 5), "radus") << shown << "\n" << caret;
  EXPECT_EQ(caret.substr(at), "^~~~~");
}

// Colours times light must stay finite in the shader, or pixels come out NaN.
TEST(Ranges, AMaterialShadedBeyondFloatRangeIsAnErrorAtTheMaterial) {
  std::string errors = errors_of("ambient 1e30\nmaterial m { diffuse 1e30 }\nsphere { material m }\n");
  EXPECT_NE(errors.find("test.sdf:2:10: error: material 'm' lit by the scene's light shades to 1e+60"), std::string::npos) << errors;
  errors = errors_of("point_light { intensity 1e15 }\nmaterial m { specular 1e10 }\nsphere { material m }\n");
  EXPECT_NE(errors.find("error: material 'm' lit by the scene's light shades to 1e+25"), std::string::npos) << errors;
  EXPECT_EQ(errors_of("point_light { intensity 1e6 }\nmaterial m { diffuse 1e6 }\nsphere { material m }\n"), "");
}

// The back end's last line of defence: no infinite or NaN literal is ever written.
TEST(Ranges, TheBackEndRefusesANonFiniteLiteral) {
  EXPECT_THROW(codegen::float_literal(1e39), codegen::NonFiniteLiteral);  // finite as a double, infinite as a float
  EXPECT_THROW(codegen::float_literal(std::nan("")), codegen::NonFiniteLiteral);
  EXPECT_EQ(codegen::float_literal(3e38), "3e+38");
}

}  // namespace
}  // namespace sdfc

namespace sdfc {
namespace {

TEST(Limits, ExpressionsNestAndChainOnlySoFar) {
  std::string deep = "sphere { radius ";
  for (int i = 0; i < 100; ++i) deep += "(";
  deep += "1";
  for (int i = 0; i < 100; ++i) deep += ")";
  EXPECT_NE(test::errors_of(deep + " }\n").find("an expression nests more than 64 deep"), std::string::npos);
  std::string chain = "sphere { radius 1";
  for (int i = 0; i < 2000; ++i) chain += " + 1";
  EXPECT_NE(test::errors_of(chain + " }\n").find("an expression has more than 1024 operators"), std::string::npos);
  std::string fine = "sphere { radius 1";
  for (int i = 0; i < 1000; ++i) fine += " + 0.001";
  EXPECT_EQ(test::errors_of(fine + " }\n").find("error"), std::string::npos);
}

}  // namespace
}  // namespace sdfc

namespace sdfc {
namespace {

// Each let squares the one before: written out in full the last would be
// 2^30 operations; the compiler refuses it instead of spelling it out.
TEST(Limits, LiveLetsThatReuseEachOtherAreBounded) {
  std::string scene = "param h { default 1; min 0.9; max 1.1 }\nlet a0 = h\n";
  for (int i = 1; i <= 30; ++i) scene += "let a" + std::to_string(i) + " = a" + std::to_string(i - 1) + " * a" + std::to_string(i - 1) + "\n";
  scene += "sphere { radius a30 }\n";
  const std::string text = test::errors_of(scene);
  EXPECT_NE(text.find("would be more than 4096 operations in the shader"), std::string::npos) << text;
  std::string fine = "param h { default 1; min 0.9; max 1.1 }\nlet a0 = h\n";
  for (int i = 1; i <= 8; ++i) fine += "let a" + std::to_string(i) + " = a" + std::to_string(i - 1) + " * a" + std::to_string(i - 1) + "\n";
  EXPECT_EQ(test::errors_of(fine + "sphere { radius a8 }\n").find("error"), std::string::npos);
}

}  // namespace
}  // namespace sdfc
