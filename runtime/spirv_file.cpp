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

}  // namespace sdfc::rt
