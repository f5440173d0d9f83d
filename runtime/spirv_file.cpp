#include "spirv_file.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>

#include <fmt/format.h>

namespace sdfc::rt {
namespace {
constexpr std::uint32_t kSpirvMagic = 0x07230203;
}

SpirvFile load_spirv_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return {{}, fmt::format("'{}' is a directory", path.string())};
  std::ifstream in(path, std::ios::binary);
  if (!in) return {{}, fmt::format("cannot open '{}'", path.string())};
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return {{}, fmt::format("cannot read '{}'", path.string())};
  if (bytes.empty() || bytes.size() % sizeof(std::uint32_t) != 0)
    return {{}, fmt::format("'{}' is not a SPIR-V binary: size {} bytes is not a non-zero multiple of 4",
                            path.string(), bytes.size())};

  SpirvFile file;
  file.words.resize(bytes.size() / sizeof(std::uint32_t));
  std::memcpy(file.words.data(), bytes.data(), bytes.size());
  if (file.words[0] != kSpirvMagic)
    return {{}, fmt::format("'{}' is not a SPIR-V binary: magic number {:#010x}, expected {:#010x}",
                            path.string(), file.words[0], kSpirvMagic)};
  return file;
}

bool declares_capability(std::span<const std::uint32_t> spirv, std::uint32_t capability) {
  constexpr std::uint32_t kOpCapability = 17;
  for (std::size_t i = 5; i + 1 < spirv.size();) {  // after the 5-word header
    std::uint32_t words = spirv[i] >> 16, opcode = spirv[i] & 0xffffu;
    if (opcode != kOpCapability || words < 2) break;
    if (spirv[i + 1] == capability) return true;
    i += words;
  }
  return false;
}

}  // namespace sdfc::rt
