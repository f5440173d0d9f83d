// Writes an output file so that readers never see a half-written one:
// the bytes go to a temporary beside it, which is then renamed over it.
#pragma once
#include <span>
#include <string>

namespace sdfc {

// Returns an error message, or empty on success. Leaves no temporary behind.
std::string write_file_atomically(const std::string& path, std::span<const char> bytes);

}  // namespace sdfc
