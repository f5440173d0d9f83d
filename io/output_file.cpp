#include "output_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

namespace sdfc {

namespace fs = std::filesystem;

namespace {

// A device or pipe (/dev/null, /dev/stdout) cannot be replaced by a rename.
bool written_in_place(const fs::file_status& status) {
  return fs::is_character_file(status) || fs::is_fifo(status);
}

}  // namespace

bool is_device_or_pipe(const fs::path& path) {
  std::error_code ec;
  return written_in_place(fs::status(path, ec));
}

namespace {

std::string write_bytes(const fs::path& path, std::span<const char> bytes, std::ios::openmode mode) {
  std::ofstream f(path, std::ios::binary | mode);
  if (!f) return fmt::format("cannot write '{}': {}", path.string(), std::strerror(errno));
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  f.close();
  return f ? std::string() : fmt::format("cannot write '{}'", path.string());
}

}  // namespace

std::string check_output_path(const fs::path& output, std::span<const fs::path> inputs) {
  std::error_code ec;
  fs::file_status status = fs::status(output, ec);
  if (!fs::exists(status)) return {};
  for (const fs::path& input : inputs) {
    std::error_code same_error;
    if (fs::equivalent(output, input, same_error))
      return fmt::format("the output '{}' is the input '{}'; choose another output file", output.string(), input.string());
  }
  if (fs::is_directory(status)) return fmt::format("the output '{}' is a directory", output.string());
  if (!fs::is_regular_file(status) && !written_in_place(status))
    return fmt::format("the output '{}' is not a regular file", output.string());
  return {};
}

OutputFiles::~OutputFiles() {
  for (const Staged& s : staged_) {
    std::error_code ignored;
    if (!s.temp.empty()) fs::remove(s.temp, ignored);
  }
}

std::string OutputFiles::add(const fs::path& path, std::span<const char> bytes) {
  std::error_code ec;
  if (written_in_place(fs::status(path, ec))) {
    staged_.push_back({path, {}});
    return write_bytes(path, bytes, std::ios::out);
  }
  // Beside the output (a rename stays on one file system), unique to this process.
  fs::path temp = path;
  temp += fmt::format(".tmp-{}", ::getpid());
  staged_.push_back({path, temp});
  return write_bytes(temp, bytes, std::ios::trunc);
}

std::string OutputFiles::commit() {
  for (Staged& s : staged_) {
    if (s.temp.empty()) continue;
    std::error_code ec;
    fs::rename(s.temp, s.path, ec);
    if (ec) return fmt::format("cannot write '{}': {}", s.path.string(), ec.message());
    s.temp.clear();
  }
  return {};
}

std::string write_file_atomically(const fs::path& path, std::span<const char> bytes) {
  OutputFiles out;
  if (std::string error = out.add(path, bytes); !error.empty()) return error;
  return out.commit();
}

}  // namespace sdfc
