// The files a scene includes: found relative to the including file, read
// with the scene size limit, at most kMaxIncludeDepth deep, and never one
// that is already open (a cycle). Every file read is a dependency (depfiles).
#pragma once
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "diag/diagnostics.h"
#include "diag/source.h"

namespace sdfc {

inline constexpr int kMaxIncludeDepth = 32;

// Up to `limit` + 1 bytes of the stream, read in chunks: a larger file shows
// as more than the limit, an endless pipe costs nothing past it, and a small
// file costs no limit-sized buffer.
std::string read_at_most(std::istream& in, std::size_t limit);

class Includes {
 public:
  // `enabled` false: every include is an error (a scene compiled from memory
  // with no directory of its own, as the fuzzers do).
  Includes(SourceSet& sources, std::size_t max_bytes, bool enabled = true);

  // The index in the set of `path` included at `at` by file `from`, opened;
  // nullopt after reporting why not, with the chain of includes.
  std::optional<std::size_t> open(std::string_view path, Span at, std::size_t from, Diagnostics& diagnostics);
  void close() { open_.pop_back(); }
  // The included files in the order they were first read (the main file is not one).
  const std::vector<std::string>& dependencies() const { return dependencies_; }

 private:
  SourceSet& sources_;
  std::size_t max_bytes_;
  bool enabled_;
  std::vector<std::size_t> open_;  // the chain from the main file, which is not on it
  std::vector<std::string> dependencies_;
};

}  // namespace sdfc
