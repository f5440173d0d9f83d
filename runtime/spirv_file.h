// Reading a precompiled SPIR-V module (e.g. from glslangValidator or sdfc) from disk.
#pragma once
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace sdfc::rt {

struct SpirvFile {
  std::vector<std::uint32_t> words;  // empty when `error` is set
  std::string error;                 // unreadable file, bad size or magic number
  bool ok() const { return error.empty(); }
};

// Checks only the container (size a non-zero multiple of 4, the little-endian
// magic number 0x07230203); the driver judges the module itself.
SpirvFile load_spirv_file(const std::filesystem::path& path);

// SPIR-V's Float16 capability: the module computes in half precision.
constexpr std::uint32_t kCapabilityFloat16 = 9;
// Whether the module declares `capability` (its OpCapability instructions,
// which lead the instruction stream).
bool declares_capability(std::span<const std::uint32_t> spirv, std::uint32_t capability);

}  // namespace sdfc::rt
