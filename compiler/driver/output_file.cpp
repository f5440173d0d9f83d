#include "driver/output_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

namespace sdfc {

std::string write_file_atomically(const std::string& path, std::span<const char> bytes) {
  // A device or pipe (/dev/null, /dev/stdout) cannot be replaced by a rename: write it directly.
  std::error_code status_error;
  auto status = std::filesystem::status(path, status_error);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    std::ofstream f(path, std::ios::binary);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return f ? std::string() : fmt::format("cannot write '{}'", path);
  }
  std::string temp = path + ".tmp";
  {
    std::ofstream f(temp, std::ios::binary | std::ios::trunc);
    if (!f) return fmt::format("cannot write '{}': {}", path, std::strerror(errno));
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    f.close();
    if (!f) {
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
      return fmt::format("cannot write '{}'", path);
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    return fmt::format("cannot write '{}': {}", path, ec.message());
  }
  return {};
}

}  // namespace sdfc
