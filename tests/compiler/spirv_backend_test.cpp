// The SPIR-V back end: glslang → SPIRV-Tools, and the debug-name fix-up that
// keeps validation linear in the size of large scenes.
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "backend/spirv_backend.h"
#include "backend/spirv_instructions.h"
#include "backend/unique_debug_names.h"

namespace sdfc {
namespace {

// OpName strings of a module, by target id.
std::map<std::uint32_t, std::string> debug_names(const std::vector<std::uint32_t>& words) {
  std::map<std::uint32_t, std::string> names;
  for (std::size_t i = 5; i < words.size(); i += words[i] >> 16)
    if ((words[i] & 0xffff) == 5) names[words[i + 1]] = reinterpret_cast<const char*>(&words[i + 2]);
  return names;
}

// Four calls of one function: glslang names each argument copy "param".
constexpr const char* kRepeatedCalls = R"(#version 450
layout(local_size_x = 1) in;
layout(set = 0, binding = 0) buffer Out { float v[]; } out_buffer;
float f(vec3 p, float r) { return length(p) - r; }
void main() {
  vec3 p = vec3(gl_GlobalInvocationID);
  out_buffer.v[0] = f(p, 1.0) + f(p + 1.0, 2.0) + f(p * 2.0, 3.0) + f(p - 1.0, 4.0);
}
)";

TEST(SpirvBackend, EveryDebugNameIsDistinctAndTheModuleStaysValid) {
  for (bool optimize : {false, true}) {
    backend::SpirvResult result = backend::glsl_to_spirv(kRepeatedCalls, {optimize});
    ASSERT_TRUE(result.ok()) << result.error;
    std::map<std::string, int> uses;
    for (const auto& [id, name] : debug_names(result.words)) ++uses[name];
    for (const auto& [name, count] : uses) EXPECT_EQ(count, 1) << "'" << name << "' names " << count << " ids";
    // The renamed copies keep their name as a prefix ("param_<id>").
    int params = 0;
    for (const auto& [name, count] : uses) params += name.rfind("param", 0) == 0;
    if (!optimize) {
      EXPECT_GE(params, 8) << "glslang made fewer argument copies than expected";
    }
    EXPECT_EQ(backend::validate_spirv(result.words), "");
  }
}

TEST(SpirvBackend, FindsTheBindingsAModuleDeclares) {
  backend::SpirvResult result = backend::glsl_to_spirv(kRepeatedCalls, {true});
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_TRUE(backend::declares_binding(result.words, 0));
  EXPECT_FALSE(backend::declares_binding(result.words, 1));
  EXPECT_FALSE(backend::declares_binding(std::vector<std::uint32_t>{1, 2, 3}, 0));
}

TEST(SpirvBackend, RenamingChangesOnlyRepeatedNames) {
  backend::SpirvResult result = backend::glsl_to_spirv(kRepeatedCalls, {false});
  ASSERT_TRUE(result.ok()) << result.error;
  std::vector<std::uint32_t> again = result.words;
  EXPECT_EQ(backend::make_debug_names_unique(again), 0u) << "already unique after glsl_to_spirv";
  EXPECT_EQ(again, result.words);
  std::vector<std::uint32_t> not_spirv = {1, 2, 3};
  EXPECT_EQ(backend::make_debug_names_unique(not_spirv), 0u);
  EXPECT_EQ(not_spirv, (std::vector<std::uint32_t>{1, 2, 3}));
}

}  // namespace
}  // namespace sdfc
