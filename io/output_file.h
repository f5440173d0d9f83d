// Writing output files so that nothing is lost: never onto an input, never
// replacing a special file, never half-written (the bytes go to a temporary
// beside the output, then one rename), and several outputs of one run either
// all replaced or none. Used by every program that writes files.
#pragma once
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace sdfc {

// "" when `output` may be written, else why not: it is one of `inputs` (the
// same file by any name: a link, another path), a directory, or a special
// file other than a character device or pipe (/dev/null, /dev/stdout: those
// are written in place, never replaced).
std::string check_output_path(const std::filesystem::path& output, std::span<const std::filesystem::path> inputs);

// A character device or pipe (/dev/null, /dev/stdout): written in place, and
// nothing belongs beside it (no sidecar, no default depfile).
bool is_device_or_pipe(const std::filesystem::path& path);

// Returns an error message, or empty on success. Leaves no temporary behind.
std::string write_file_atomically(const std::filesystem::path& path, std::span<const char> bytes);

// Outputs that belong together (a shader and its scene sidecar): each is
// written to a temporary by add(); commit() renames them all into place once
// every one was written. Destroyed uncommitted, it removes its temporaries and
// every existing output stays as it was.
class OutputFiles {
 public:
  OutputFiles() = default;
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  ~OutputFiles();
  std::string add(const std::filesystem::path& path, std::span<const char> bytes);
  std::string commit();

 private:
  struct Staged {
    std::filesystem::path path, temp;  // temp empty: written in place (a device or pipe)
  };
  std::vector<Staged> staged_;
};

}  // namespace sdfc
