// The interpreter's scene buffer: its layout (as C++ and as the GPU's std430
// reads it), the program it holds, determinism, the stack limits, and the CLIs.
#include <sys/wait.h>
#include <unistd.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <sstream>
#include <map>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "backend/interpreter/interpreter_shader.h"
#include "backend/interpreter/scene_encoding.h"
#include "backend/spirv_backend.h"
#include "driver/scene_sidecar.h"
#include "compute_pipeline.h"
#include "embedded_files.h"
#include "interface.h"
#include "interpreter_layout.h"
#include "interpreter_support.h"
#include "ir/camera_rays.h"
#include "render_support.h"

namespace sdfc {
namespace {

using namespace test;
using interp::SceneHeader;
using interp::uvec4;
using interp::vec4;

SceneHeader header_of(const std::vector<std::byte>& bytes) {
  SceneHeader h{};
  EXPECT_GE(bytes.size(), sizeof h);
  if (bytes.size() >= sizeof h) std::memcpy(&h, bytes.data(), sizeof h);
  return h;
}

uvec4 word_at(const std::vector<std::byte>& bytes, std::size_t index) {
  uvec4 w{};
  std::memcpy(&w, bytes.data() + sizeof(SceneHeader) + index * sizeof(uvec4), sizeof w);
  return w;
}

vec4 float_word_at(const std::vector<std::byte>& bytes, std::size_t index) {
  vec4 v{};
  std::memcpy(&v, bytes.data() + sizeof(SceneHeader) + index * sizeof(vec4), sizeof v);
  return v;
}

// std430 places each 16-byte member at the next multiple of 16: the C++
// struct must have no padding of its own.
static_assert(offsetof(SceneHeader, format) == 0);
static_assert(offsetof(SceneHeader, counts) == 16);
static_assert(offsetof(SceneHeader, sections) == 32);
static_assert(offsetof(SceneHeader, camera_position) == 48);
static_assert(offsetof(SceneHeader, march) == 112);
static_assert(offsetof(SceneHeader, ambient) == 144);
static_assert(offsetof(SceneHeader, quality) == 160);
static_assert(offsetof(SceneHeader, options) == 176);
static_assert(sizeof(SceneHeader) == 192 && sizeof(uvec4) == 16 && sizeof(vec4) == 16);

const char* kSmallScene =
    "camera { position 0 2 -6; target 0 0.5 0; fov 50 }\n"
    "render { max_steps 77; epsilon 0.002; max_distance 40; background 0.1 0.2 0.3 }\n"
    "ambient 0.3 0.2 0.1\n"
    "directional_light { direction 0 -2 0; color 1 0.5 0.25; intensity 2; shadows on }\n"
    "point_light { position 1 4 -1; shadows off }\n"
    "material red { diffuse 0.9 0.1 0.1; specular 0.6; shininess 64 }\n"
    "box { size 2; material red\n"
    "  subtract sphere { radius 1.3 } }\n"
    "union torus { radius 1.3; tube 0.25; position 0 1 0 }\n";

TEST(SceneEncoding, HeaderMaterialsAndLightsHoldTheScene) {
  CompileOutput out = compile_interpreted(kSmallScene, false, false, /*camera_relative=*/false);
  ASSERT_TRUE(out.ok && out.module);
  const std::vector<std::byte>& b = out.scene_buffer;
  EXPECT_EQ(interp::check_scene_buffer(b), "");
  SceneHeader h = header_of(b);
  EXPECT_EQ(h.format.x, interp::kSceneMagic);
  EXPECT_EQ(h.format.y, interp::kSceneVersion);
  EXPECT_EQ(b.size(), sizeof(SceneHeader) + std::size_t{h.format.z} * 16);
  EXPECT_EQ(h.counts.x, 77u);
  EXPECT_EQ(h.counts.y, 2u);  // default + red
  EXPECT_EQ(h.counts.z, 2u);
  EXPECT_EQ(h.sections.x, 0u);
  EXPECT_EQ(h.sections.y, 2 * interp::kMaterialWords);
  EXPECT_EQ(h.sections.z, h.sections.y + 2 * interp::kLightWords);
  EXPECT_EQ(h.sections.z + h.sections.w, h.format.z);

  ir::CameraBasis cam = ir::camera_basis(out.module->camera);
  EXPECT_EQ(h.camera_position.x, float(cam.position.x));
  EXPECT_EQ(h.camera_position.y, float(cam.position.y));
  EXPECT_EQ(h.camera_position.w, float(cam.tan_half_fov));
  EXPECT_EQ(h.camera_forward.z, float(cam.forward.z));
  EXPECT_EQ(h.camera_right.x, float(cam.right.x));
  EXPECT_EQ(h.camera_up.y, float(cam.up.y));
  EXPECT_EQ(h.march.x, 0.002f);
  EXPECT_EQ(h.march.y, 40.0f);
  EXPECT_EQ(h.march.z, 0.002f);  // the smallest normal delta: epsilon (tolerances.glsl raises it)
  EXPECT_EQ(h.march.w, float(out.module->settings.step_scale));
  EXPECT_EQ(h.background.z, 0.3f);
  EXPECT_EQ(h.ambient.x, 0.3f);

  // Materials in the module's order: #1 is red.
  std::uint32_t red = 0;
  for (std::uint32_t i = 0; i < out.module->materials.size(); ++i)
    if (out.module->materials[i].name == "red") red = i;
  vec4 red0 = float_word_at(b, h.sections.x + red * interp::kMaterialWords);
  EXPECT_EQ(red0.x, 0.9f);
  EXPECT_EQ(red0.w, 0.6f);
  EXPECT_EQ(float_word_at(b, h.sections.x + red * interp::kMaterialWords + 1).x, 64.0f);

  // Directional: the unit vector towards the light, radiance = colour × intensity.
  uvec4 sun = word_at(b, h.sections.y);
  EXPECT_EQ(sun.x, interp::kLightDirectional);
  EXPECT_EQ(sun.y, 1u);
  EXPECT_EQ(float_word_at(b, h.sections.y + 1).y, 1.0f);
  vec4 radiance = float_word_at(b, h.sections.y + 2);
  EXPECT_EQ(radiance.x, 2.0f);
  EXPECT_EQ(radiance.z, 0.5f);
  uvec4 lamp = word_at(b, h.sections.y + interp::kLightWords);
  EXPECT_EQ(lamp.x, interp::kLightPoint);
  EXPECT_EQ(lamp.y, 0u);
  EXPECT_EQ(float_word_at(b, h.sections.y + interp::kLightWords + 1).y, 4.0f);
}

// Every constant the specialized shader bakes in (`const float kEpsilon =
// 0.002;`) the interpreter reads from a header slot (`#define kEpsilon
// (scene.header.march.x)`), and the encoder wrote the same value there:
// read from the two shaders' text and the buffer, not from the table that
// generates all three (codegen/scene_constants.h).
TEST(SceneEncoding, TheHeaderHoldsEveryConstantTheSpecializedShaderBakesIn) {
  std::string scene = kSmallScene;
  scene.replace(scene.find("render { "), 9, "render { shadows soft; softness 7; ambient_occlusion 3; omega 1.25; ");
  CompileOutput specialized = test::compile(scene);
  CompileOutput interpreted = compile_interpreted(scene, false, false);
  ASSERT_TRUE(specialized.ok && interpreted.ok) << specialized.diagnostics << interpreted.diagnostics;
  const SceneHeader h = header_of(interpreted.scene_buffer);
  const std::string interpreter = interp::interpreter_glsl(false);
  auto slot = [&](const std::string& field, char c) -> std::pair<const float*, const std::uint32_t*> {
    const std::map<std::string, const vec4*> floats = {{"camera_position", &h.camera_position}, {"camera_forward", &h.camera_forward},
                                                        {"camera_right", &h.camera_right}, {"camera_up", &h.camera_up},
                                                        {"march", &h.march}, {"background", &h.background},
                                                        {"ambient", &h.ambient}, {"quality", &h.quality}};
    const std::map<std::string, const uvec4*> uints = {{"counts", &h.counts}, {"options", &h.options}};
    const int i = c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : 3;
    if (auto f = floats.find(field); f != floats.end()) return {&f->second->x + i, nullptr};
    if (auto u = uints.find(field); u != uints.end()) return {nullptr, &u->second->x + i};
    return {nullptr, nullptr};
  };
  std::size_t checked = 0;
  const std::size_t section = specialized.glsl.find("// Scene constants, baked in.\n");
  ASSERT_NE(section, std::string::npos);
  std::istringstream lines(specialized.glsl.substr(section, specialized.glsl.find("\n\n", section) - section));
  for (std::string line; std::getline(lines, line);) {
    char type[16], name[64], value[256];
    if (std::sscanf(line.c_str(), "const %15s %63s = %255[^;];", type, name, value) != 3) continue;
    const std::string define = fmt::format("#define {} (scene.header.", name);
    const std::size_t at = interpreter.find(define);
    if (std::string(type) == "bool") continue;  // what the specialized shader may fold away
    ASSERT_NE(at, std::string::npos) << name << " is baked in but the interpreter does not read it from the header";
    const std::size_t dot = interpreter.find('.', at + define.size());
    const std::string field = interpreter.substr(at + define.size(), dot - at - define.size());
    const std::string component = interpreter.substr(dot + 1, interpreter.find(')', dot) - dot - 1);
    std::vector<double> baked;
    if (std::string(type) == "vec3") {
      double x, y, z;
      ASSERT_EQ(std::sscanf(value, "vec3(%lf, %lf, %lf)", &x, &y, &z), 3) << line;
      baked = {x, y, z};
    } else {
      baked = {std::strtod(value, nullptr)};
    }
    for (std::size_t k = 0; k < baked.size(); ++k) {
      const auto [f, u] = slot(field, component[k]);
      ASSERT_TRUE(f || u) << name << ": no header slot " << field << "." << component;
      if (f) { EXPECT_EQ(*f, float(baked[k])) << name << " (" << field << "." << component[k] << ")"; }
      if (u) { EXPECT_EQ(*u, std::uint32_t(baked[k])) << name << " (" << field << "." << component[k] << ")"; }
    }
    ++checked;
  }
  EXPECT_GE(checked, 18u);  // every row, soft shadows and occlusion included
}

TEST(SceneEncoding, ProgramIsThePostOrderOfTheSdf) {
  CompileOutput out = compile_interpreted(kSmallScene, false, false, /*camera_relative=*/false);
  // union(subtract(box, sphere), translated torus); the torus' transform fused into its instruction.
  EXPECT_EQ(program_opcodes(out.scene_buffer),
            (std::vector<std::string>{"box", "sphere", "subtract", "torus:translated", "union"}));
  const std::vector<std::byte>& b = out.scene_buffer;
  SceneHeader h = header_of(b);
  EXPECT_EQ(h.counts.w, 5u);
  std::size_t pc = h.sections.z;
  uvec4 box = word_at(b, pc);
  EXPECT_EQ(box.x, interp::kOpBox);
  EXPECT_EQ(box.y, 1u);  // one parameter word: the half size
  EXPECT_EQ(out.module->materials[box.z].name, "red");
  EXPECT_EQ(box.w, interp::kTransformNone);
  EXPECT_EQ(float_word_at(b, pc + 1).x, 1.0f);
  pc += 2 + 2 + 1;  // box, sphere, subtract
  uvec4 torus = word_at(b, pc);
  EXPECT_EQ(torus.x, interp::kOpTorus);
  EXPECT_EQ(torus.w, interp::kTransformTranslate);
  EXPECT_EQ(torus.y, 2u);
  vec4 move = float_word_at(b, pc + 1);  // q = p + offset, distance scale 1
  EXPECT_EQ(move.y, -1.0f);
  EXPECT_EQ(move.w, 1.0f);
  vec4 size = float_word_at(b, pc + 2);
  EXPECT_EQ(size.x, 1.3f);
  EXPECT_EQ(size.y, 0.25f);
  EXPECT_EQ(word_at(b, pc + 3).x, interp::kOpUnion);
  EXPECT_EQ(word_at(b, pc + 3).y, 0u);
}

TEST(SceneEncoding, EarlyOutsSkipToAnInstructionAfterTheOperand) {
  const char* scene =
      "sphere { position -3 0 0 }\nsphere { position 3 0 0 }\ngroup { position 0 0 4\n box { }\n torus { } }\n"
      "group { position 0 3 0\n box { }\n sphere { radius 0.5; position 0.5 0 0 } }\n";
  CompileOutput o0 = compile_interpreted(scene, false);
  CompileOutput o1 = compile_interpreted(scene, true);
  auto count = [](const std::vector<std::string>& ops, const char* name) { return std::count(ops.begin(), ops.end(), name); };
  EXPECT_EQ(count(program_opcodes(o0.scene_buffer), "skip_unless_closer"), 0);
  EXPECT_GT(count(program_opcodes(o1.scene_buffer), "skip_unless_closer"), 0);
  EXPECT_EQ(interp::check_scene_buffer(o1.scene_buffer), "");  // every skip lands on an instruction
}

// An operand whose value may be less than its sphere's distance (a
// non-uniform scale keeps its smallest factor) carries its value floor in a
// second word; a rigid one has the plain test (analysis::sphere_value_floors).
TEST(SceneEncoding, ASkipOverAShrunkValueCarriesItsFloor) {
  CompileOutput rigid = compile_interpreted("sphere { position -3 0 0 }\nbox { position 3 0 0; rotate 0 30 0 }\n", true);
  CompileOutput squashed = compile_interpreted("sphere { position -3 0 0 }\nbox { position 3 0 0; scale 1 0.5 2 }\n", true);
  auto skip_words = [](const CompileOutput& o) {
    const std::string text = interp::disassemble_scene(o.scene_buffer);
    const std::size_t at = text.find("skip_unless_closer");
    EXPECT_NE(at, std::string::npos) << text;
    const std::string line = text.substr(at, text.find('\n', at) - at);
    return std::count(line.begin(), line.end(), '(');
  };
  EXPECT_EQ(skip_words(rigid), 1);
  EXPECT_EQ(skip_words(squashed), 2);
  EXPECT_EQ(interp::check_scene_buffer(squashed.scene_buffer), "");
}

// The interpreter has one normal estimator: it says so for 'normals analytic'.
TEST(SceneEncoding, AnalyticNormalsWarnThatTheInterpreterDifferences) {
  CompileOutput o = compile_interpreted("render { normals analytic }\nsphere { }\n", true);
  EXPECT_TRUE(o.ok) << o.diagnostics;
  EXPECT_NE(o.diagnostics.find("warning: the interpreter backend estimates normals by central differences"), std::string::npos)
      << o.diagnostics;
  EXPECT_EQ(compile_interpreted("sphere { }\n", true).diagnostics.find("normals by central differences"), std::string::npos);
}

// As fidget's shader_has_all_ops: every opcode of the layout's tables (the
// primitives, ir::Op's, and SDFC_INTERPRETER_OPERATORS) has its case in the
// generic shader, and a name in the disassembly.
TEST(SceneEncoding, TheShaderHandlesEveryOpcode) {
  struct Opcode {
    const char* name;
    interp::uint value;
  };
  const Opcode opcodes[] = {
#define SDFC_PRIMITIVE_OPCODE(op, ...) {"kOp" #op, static_cast<interp::uint>(ir::Op::op)},
      SDFC_PRIMITIVE_OPS(SDFC_PRIMITIVE_OPCODE)
#undef SDFC_PRIMITIVE_OPCODE
#define SDFC_OPERATOR_OPCODE(name, opcode, text) {"kOp" #name, opcode},
      SDFC_INTERPRETER_OPERATORS(SDFC_OPERATOR_OPCODE)
#undef SDFC_OPERATOR_OPCODE
  };
  ASSERT_EQ(std::size(opcodes), interp::kOpCount);
  const std::string shader = interp::interpreter_glsl(false);  // interpreter.glsl and its program loop
  for (std::size_t i = 0; i < std::size(opcodes); ++i) {
    EXPECT_EQ(opcodes[i].value, i) << opcodes[i].name;
    EXPECT_NE(shader.find(fmt::format("case {}:", opcodes[i].name)), std::string::npos)
        << "the interpreter's shader has no case for " << opcodes[i].name;
    EXPECT_STRNE(interp::opcode_name(opcodes[i].value), "?") << opcodes[i].name;
  }
  EXPECT_STREQ(interp::opcode_name(interp::kOpCount), "?");
}

TEST(SceneEncoding, IsDeterministic) {
  for (const std::string& name : examples()) {
    std::string source = read(std::string(SDFC_SOURCE_DIR) + "/examples/" + name + ".sdf");
    CompileOutput a = compile_interpreted(source), b = compile_interpreted(source);
    EXPECT_EQ(a.scene_buffer, b.scene_buffer) << name;
    EXPECT_EQ(interp::check_scene_buffer(a.scene_buffer), "") << name;
    Diagnostics d1, d2;
    interp::EncodedScene e1 = interp::encode_scene(*a.module, {.early_outs = true}, d1);
    interp::EncodedScene e2 = interp::encode_scene(*a.module, {.early_outs = true}, d2);
    EXPECT_EQ(e1.bytes, e2.bytes) << name;
    EXPECT_EQ(e1.bytes, a.scene_buffer) << name;
    EXPECT_LE(e1.value_stack_depth, interp::kValueStackSize);
    EXPECT_LE(e1.point_stack_depth, interp::kPointStackSize);
  }
}

// `n` objects, each the child of the one before, each intersecting its
// parent: intersect(s1, intersect(s2, ...)), which holds n values at once.
std::string nested_intersections(int n) {
  std::string s = "sphere { radius 1\n";
  for (int i = 1; i < n; ++i) s += "intersect sphere { radius 1; position 0.05 0 0\n";
  for (int i = 0; i < n; ++i) s += "}\n";
  return s;
}

// `n` nested groups, each moved (at -O0 nothing fuses them): n saved points.
std::string nested_groups(int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += "group { position 0 0.01 0\n";
  s += "sphere { }\nsphere { position 0.5 0 0 }\n";
  for (int i = 0; i < n; ++i) s += "}\n";
  return s;
}

TEST(SceneEncoding, ScenesWithinTheStacksEncode) {
  CompileOutput values = compile_interpreted(nested_intersections(interp::kValueStackSize), false);
  EXPECT_TRUE(values.ok) << values.diagnostics;
  Diagnostics d;
  EXPECT_EQ(interp::encode_scene(*values.module, {}, d).value_stack_depth, interp::kValueStackSize);
  CompileOutput points = compile_interpreted(nested_groups(interp::kPointStackSize), false);
  EXPECT_TRUE(points.ok) << points.diagnostics;
  EXPECT_EQ(interp::encode_scene(*points.module, {}, d).point_stack_depth, interp::kPointStackSize);
  // The shader's stacks hold them: the renders match the specialized shader's.
  expect_frames_agree("full value stack", render_interpreted(values, iface::kViewShaded, 32, 32),
                      render(compile(nested_intersections(interp::kValueStackSize), false), iface::kViewShaded, 32, 32));
  expect_frames_agree("full point stack", render_interpreted(points, iface::kViewShaded, 32, 32),
                      render(compile(nested_groups(interp::kPointStackSize), false), iface::kViewShaded, 32, 32));
  EXPECT_TRUE(context().validation_messages().empty());
}

TEST(SceneEncoding, ScenesDeeperThanTheStacksAreCompileErrors) {
  CompileOptions options;
  options.backend = Backend::Interpret;
  options.optimize = false;
  CompileOutput values = compile_source("deep.sdf", nested_intersections(interp::kValueStackSize + 1), options);
  EXPECT_FALSE(values.ok);
  EXPECT_TRUE(values.scene_buffer.empty() && values.spirv.empty());
  // At the object that overflows: the 17th sphere, on line 17.
  EXPECT_NE(values.diagnostics.find("deep.sdf:17:1: error: this object is nested too deeply for the interpreter: evaluating it "
                                    "needs more than the 16 values its stack holds"),
            std::string::npos)
      << values.diagnostics;
  CompileOutput points = compile_source("deep.sdf", nested_groups(interp::kPointStackSize + 1), options);
  EXPECT_FALSE(points.ok);
  EXPECT_NE(points.diagnostics.find("error: this object is nested too deeply for the interpreter: it needs more than the 16 "
                                    "nested coordinate frames its point stack holds"),
            std::string::npos)
      << points.diagnostics;
  // The specialized backend has no such limit.
  options.backend = Backend::Specialized;
  options.stop_after_glsl = true;
  EXPECT_TRUE(compile_source("deep.sdf", nested_intersections(interp::kValueStackSize + 1), options).ok);
}

// The GPU reads the buffer as std430 with interpreter_layout.h's structs: a
// shader that copies every header member and word, as 16-bit halves (exact in
// floats), reproduces the bytes.
TEST(SceneEncoding, TheShaderReadsTheLayoutTheEncoderWrites) {
  const std::string glsl = "#version 450\n" + std::string(embedded::file("interface.h")) +
                           std::string(embedded::file("interpreter_layout.h")) + R"(
layout(local_size_x = kWorkgroupSizeX, local_size_y = kWorkgroupSizeY) in;
layout(std430, binding = kSceneBinding) readonly buffer Scene { SceneHeader header; uvec4 words[]; } scene;

uvec4 member(uint i) {
  if (i == 0u) return scene.header.format;
  if (i == 1u) return scene.header.counts;
  if (i == 2u) return scene.header.sections;
  if (i == 3u) return floatBitsToUint(scene.header.camera_position);
  if (i == 4u) return floatBitsToUint(scene.header.camera_forward);
  if (i == 5u) return floatBitsToUint(scene.header.camera_right);
  if (i == 6u) return floatBitsToUint(scene.header.camera_up);
  if (i == 7u) return floatBitsToUint(scene.header.march);
  if (i == 8u) return floatBitsToUint(scene.header.background);
  if (i == 9u) return floatBitsToUint(scene.header.ambient);
  if (i == 10u) return floatBitsToUint(scene.header.quality);
  if (i == 11u) return scene.header.options;
  return scene.words[i - 12u];
}

void main() {
  uvec2 p = gl_GlobalInvocationID.xy;
  if (p.x >= pc.width || p.y >= pc.height) return;
  uint i = p.y * pc.width + p.x;
  uvec4 w = member(i / 2u);
  out_image.pixels[i] = vec4((i % 2u) == 0u ? (w & 0xFFFFu) : (w >> 16u));
}
)";
  backend::SpirvResult spirv = backend::glsl_to_spirv(glsl, {.optimize = true});
  ASSERT_TRUE(spirv.ok()) << spirv.error;
  CompileOutput out = compile_interpreted(read(std::string(SDFC_SOURCE_DIR) + "/examples/showcase.sdf"));
  const std::size_t members = out.scene_buffer.size() / 16;
  {
    rt::ComputePipeline pipeline(context(), spirv.words, rt::PipelineBindings::OutputAndScene);
    rt::Renderer renderer(context(), pipeline, out.scene_buffer);
    rt::Frame f = renderer.render(static_cast<std::uint32_t>(2 * members), 1, iface::kViewShaded);
    std::vector<std::byte> read_back(out.scene_buffer.size());
    for (std::size_t m = 0; m < members; ++m)
      for (int c = 0; c < 4; ++c) {
        auto low = static_cast<std::uint32_t>(f.pixels[4 * (2 * m) + c]);
        auto high = static_cast<std::uint32_t>(f.pixels[4 * (2 * m + 1) + c]);
        std::uint32_t value = low | high << 16;
        std::memcpy(read_back.data() + 16 * m + 4 * c, &value, 4);
      }
    EXPECT_EQ(read_back, out.scene_buffer);
  }
  EXPECT_TRUE(context().validation_messages().empty());
}

// ---- The command lines.

namespace fs = std::filesystem;

class InterpretCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sdfc_interp_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(path("s.sdf")) << kSmallScene;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  int run(const std::string& binary, const std::string& args) const {
    std::string cmd = binary + " " + args + " >" + path("stdout") + " 2>" + path("stderr");
    int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string err() const { return read(path("stderr")); }
  std::string out() const { return read(path("stdout")); }
  fs::path dir_;
};

TEST_F(InterpretCli, SdfcWritesTheGenericShaderAndTheSceneBesideIt) {
  ASSERT_EQ(run(SDFC_BINARY, "--backend interpret " + path("s.sdf") + " -o " + path("x.spv")), 0) << err();
  CompileOutput expected = compile_interpreted(kSmallScene);
  std::string spv = read(path("x.spv")), scene = read(path("x.spv.scene"));
  // The files are the compile's shader and scene, paired (driver/scene_sidecar.h): tagged and with a header.
  PairedOutputs paired = pair_with_sidecar(expected.spirv, expected.scene_buffer);
  ASSERT_EQ(spv.size(), paired.spirv.size() * 4);
  EXPECT_EQ(std::memcmp(spv.data(), paired.spirv.data(), spv.size()), 0);
  ASSERT_EQ(scene.size(), paired.sidecar.size());
  EXPECT_EQ(std::memcmp(scene.data(), paired.sidecar.data(), scene.size()), 0);

  EXPECT_EQ(run(SDFC_BINARY, "--backend interpret --emit scene " + path("s.sdf")), 0) << err();
  EXPECT_EQ(out().rfind("; sdfc scene buffer v3:", 0), 0u) << out();
  EXPECT_NE(out().find(": torus material #"), std::string::npos) << out();
  EXPECT_NE(out().find(" translated ("), std::string::npos) << out();

  EXPECT_EQ(run(SDFC_BINARY, "--backend interpret " + path("s.sdf") + " -o -"), 2);  // a usage error
  EXPECT_NE(err().find("give -o FILE"), std::string::npos) << err();
  EXPECT_EQ(run(SDFC_BINARY, "--emit scene " + path("s.sdf")), 2);
  EXPECT_NE(err().find("--emit scene needs --backend interpret"), std::string::npos) << err();
}

TEST_F(InterpretCli, SdfrRendersWithTheInterpreterFromASceneOrACompiledPair) {
  ASSERT_EQ(run(SDFR_BINARY, "--backend interpret --validation --size 24x16 " + path("s.sdf") + " -o " + path("a.png")), 0)
      << err() << out();
  EXPECT_TRUE(fs::exists(path("a.png")));
  ASSERT_EQ(run(SDFC_BINARY, "--backend interpret " + path("s.sdf") + " -o " + path("x.spv")), 0) << err();
  ASSERT_EQ(run(SDFR_BINARY, "--backend interpret --validation --size 24x16 " + path("x.spv") + " -o " + path("b.png")), 0)
      << err() << out();
  EXPECT_EQ(read(path("a.png")), read(path("b.png")));
  // Without its scene buffer the generic shader cannot render.
  fs::remove(path("x.spv.scene"));
  EXPECT_EQ(run(SDFR_BINARY, "--backend interpret --size 24x16 " + path("x.spv") + " -o " + path("c.png")), 1);
  EXPECT_NE(err().find("x.spv.scene"), std::string::npos) << err();
}

}  // namespace
}  // namespace sdfc

namespace sdfc {
namespace {

constexpr const char* kParameterScene =
    "camera { position 0 0 -4; target 0 0 0 }\nparam r { default 0.4; min 0.2; max 1.2 }\nsphere { radius r }\n";

// sdfr --param: the value reaches the picture on both back ends, and a bad
// assignment is a clear error before anything is rendered.
TEST_F(InterpretCli, SdfrParamSetsALiveParameterForTheRender) {
  std::ofstream(path("p.sdf")) << kParameterScene;
  for (const char* backend : {"specialized", "interpret"}) {
    const std::string common = std::string("--validation --size 32x32 --backend ") + backend + " " + path("p.sdf");
    ASSERT_EQ(run(SDFR_BINARY, common + " -o " + path("default.png")), 0) << err();
    ASSERT_EQ(run(SDFR_BINARY, common + " --param r=0.4 -o " + path("same.png")), 0) << err();
    ASSERT_EQ(run(SDFR_BINARY, common + " --param r=1.1 -o " + path("large.png")), 0) << err();
    EXPECT_EQ(read(path("default.png")), read(path("same.png"))) << backend << ": r=0.4 is the default";
    EXPECT_NE(read(path("default.png")), read(path("large.png"))) << backend << ": a larger sphere";
  }
  struct Bad {
    const char* assignment;
    const char* message;
  };
  for (const Bad& bad : {Bad{"r=2", "--param r: 2 is outside its declared range [0.2, 1.2]"},
                         Bad{"radius=1", "--param 'radius': no such parameter"}, Bad{"rr=1", "did you mean 'r'?"},
                         Bad{"r=big", "--param r: 'big' is not a number"}, Bad{"r", "expected NAME=VALUE"},
                         Bad{"r=0.5 --param r=0.6", "--param r is given more than once"}}) {
    EXPECT_EQ(run(SDFR_BINARY, "--size 8x8 " + path("p.sdf") + " --param " + bad.assignment + " -o " + path("bad.png")), 1)
        << bad.assignment;
    EXPECT_NE(err().find(bad.message), std::string::npos) << err();
    EXPECT_FALSE(fs::exists(path("bad.png")));
  }
  ASSERT_EQ(run(SDFC_BINARY, path("p.sdf") + " -o " + path("p.spv")), 0) << err();
  EXPECT_EQ(run(SDFR_BINARY, "--size 8x8 " + path("p.spv") + " --param r=1 -o " + path("bad.png")), 1);
  EXPECT_NE(err().find("--param needs the scene (.sdf)"), std::string::npos) << err();
}

}  // namespace
}  // namespace sdfc

namespace sdfc {
namespace {

// A specialized shader with a scene table (large unions as data) is a pair
// too: sdfc writes the table beside the .spv and sdfr reads it from there.
TEST_F(InterpretCli, SpecializedSceneTableTravelsBesideTheShader) {
  std::string scene = "camera { position 9 14 -12; target 9 0 9 }\nplane { }\n";
  for (int i = 0; i < 150; ++i)
    scene += "sphere { radius 0.7; position " + std::to_string(2 * (i % 10)) + " 0.7 " + std::to_string(2 * (i / 10)) + " }\n";
  std::ofstream(path("big.sdf")) << scene;
  ASSERT_EQ(run(SDFC_BINARY, path("big.sdf") + " -o " + path("big.spv")), 0) << err();
  ASSERT_TRUE(fs::exists(path("big.spv.scene")));
  EXPECT_GT(fs::file_size(path("big.spv.scene")), 150u * 8 * sizeof(float));
  ASSERT_EQ(run(SDFR_BINARY, "--validation --size 32x24 " + path("big.sdf") + " -o " + path("a.png")), 0) << err();
  ASSERT_EQ(run(SDFR_BINARY, "--validation --size 32x24 " + path("big.spv") + " -o " + path("b.png")), 0) << err();
  EXPECT_EQ(read(path("a.png")), read(path("b.png")));
  // Without its table the shader cannot render: a clear error, no picture.
  fs::remove(path("big.spv.scene"));
  EXPECT_EQ(run(SDFR_BINARY, "--size 8x8 " + path("big.spv") + " -o " + path("c.png")), 1);
  EXPECT_NE(err().find("reads a scene table"), std::string::npos) << err();
  EXPECT_FALSE(fs::exists(path("c.png")));
  // A small scene has no table.
  ASSERT_EQ(run(SDFC_BINARY, path("s.sdf") + " -o " + path("small.spv")), 0) << err();
  EXPECT_FALSE(fs::exists(path("small.spv.scene")));
}

}  // namespace
}  // namespace sdfc

namespace sdfc {
namespace {

// Rays that run out of steps are counted by both back ends' shaders, reported
// by sdfr (a warning above 0.1 %), and shown in magenta by --view exhausted.
TEST_F(InterpretCli, SdfrReportsRaysThatRunOutOfSteps) {
  const std::string scene = "camera { position 0 1 -4; target 0 0 0 }\nplane { position 0 -1 0 }\nsphere { }\n";
  std::ofstream(path("short.sdf")) << "render { max_steps 6 }\n" << scene;
  std::ofstream(path("enough.sdf")) << scene;
  for (const char* backend : {"specialized", "interpret"}) {
    const std::string common = std::string("--validation --size 32x32 --backend ") + backend + " ";
    ASSERT_EQ(run(SDFR_BINARY, common + path("short.sdf") + " -o " + path("short.png")), 0) << err();
    EXPECT_NE(out().find("exhausted rays: "), std::string::npos) << out();
    EXPECT_EQ(out().find("exhausted rays: 0 primary"), std::string::npos) << backend << ": 6 steps cannot reach the floor\n" << out();
    EXPECT_NE(err().find("of primary rays ran out of march steps"), std::string::npos) << err();
    ASSERT_EQ(run(SDFR_BINARY, common + "--view exhausted " + path("short.sdf") + " -o " + path("magenta.png")), 0) << err();
    EXPECT_NE(read(path("short.png")), read(path("magenta.png"))) << backend;
    ASSERT_EQ(run(SDFR_BINARY, common + path("enough.sdf") + " -o " + path("enough.png")), 0) << err();
    EXPECT_NE(out().find("exhausted rays: 0 primary (0.000 %)"), std::string::npos) << backend << "\n" << out();
    EXPECT_EQ(err().find("ran out of march steps"), std::string::npos) << err();
    ASSERT_EQ(run(SDFR_BINARY, common + "--view normal " + path("enough.sdf") + " -o " + path("normal.png")), 0) << err();
  }
}

}  // namespace
}  // namespace sdfc
