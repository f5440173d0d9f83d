// GLSL → SPIR-V through glslang's C++ API, then SPIRV-Tools optimize and validate.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sdfc::backend {

struct SpirvOptions {
  bool optimize = true;  // run spirv-opt (function-local passes, spirv_backend.cpp)
};

struct SpirvResult {
  std::vector<std::uint32_t> words;  // empty when `error` is set
  std::string error;                 // glslang / spirv-opt / spirv-val message
  double glslang_ms = 0;
  double optimize_ms = 0;
  double validate_ms = 0;
  bool ok() const { return error.empty(); }
};

// Compiles one GLSL 450 compute shader for Vulkan 1.1 (SPIR-V 1.3).
// The result always passed spirv-val when ok().
SpirvResult glsl_to_spirv(std::string_view glsl, const SpirvOptions& options);

// spirv-val on a module; empty string when valid.
std::string validate_spirv(std::span<const std::uint32_t> words);

// Human-readable SPIR-V assembly (spirv-dis).
std::string disassemble(std::span<const std::uint32_t> words);

}  // namespace sdfc::backend
