// GLSL → SPIR-V through glslang's C++ API, then SPIRV-Tools optimize and validate.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sdfc::backend {

// glslc's --target-env: the Vulkan version the module is for, which fixes the
// SPIR-V version (1.0, 1.3, 1.5, 1.6). sdfc's runtime needs only Vulkan 1.1.
enum class TargetEnv { Vulkan1_0, Vulkan1_1, Vulkan1_2, Vulkan1_3 };
inline constexpr TargetEnv kDefaultTargetEnv = TargetEnv::Vulkan1_1;
const char* name_of(TargetEnv env);  // "vulkan1.1"
// SPIR-V's version word for the environment: 0x00010300 for Vulkan 1.1.
std::uint32_t spirv_version(TargetEnv env);

struct SpirvOptions {
  bool optimize = true;  // run spirv-opt (function-local passes, spirv_backend.cpp)
  TargetEnv target_env = kDefaultTargetEnv;
};

struct SpirvResult {
  std::vector<std::uint32_t> words;  // empty when `error` is set
  std::string error;                 // glslang / spirv-opt / spirv-val message
  double glslang_ms = 0;
  double optimize_ms = 0;
  double validate_ms = 0;
  bool ok() const { return error.empty(); }
};

// Compiles one GLSL 450 compute shader for the target environment (Vulkan 1.1,
// SPIR-V 1.3, unless told). The result always passed spirv-val when ok().
SpirvResult glsl_to_spirv(std::string_view glsl, const SpirvOptions& options);

// spirv-val on a module; empty string when valid.
std::string validate_spirv(std::span<const std::uint32_t> words, TargetEnv env = kDefaultTargetEnv);

// Human-readable SPIR-V assembly (spirv-dis).
std::string disassemble(std::span<const std::uint32_t> words);

}  // namespace sdfc::backend
