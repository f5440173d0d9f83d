// Reading a precompiled SPIR-V module (e.g. from glslangValidator or sdfc) from disk.
#pragma once
#include <cstdint>
#include <filesystem>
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

// Whether the module decorates some variable with Binding `binding` (sdfc's
// shaders: kSceneBinding means it reads a scene buffer, which must be bound).
bool declares_binding(const std::vector<std::uint32_t>& words, std::uint32_t binding);

}  // namespace sdfc::rt
