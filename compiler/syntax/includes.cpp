#include "syntax/includes.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

namespace sdfc {

namespace fs = std::filesystem;

std::string read_at_most(std::istream& in, std::size_t limit) {
  std::string text;
  char chunk[64 * 1024];
  while (text.size() <= limit && in.read(chunk, sizeof chunk).gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (!in) break;
  }
  if (text.size() > limit + 1) text.resize(limit + 1);
  return text;
}

Includes::Includes(SourceSet& sources, std::size_t max_bytes, bool enabled)
    : sources_(sources), max_bytes_(max_bytes), enabled_(enabled) {}

std::optional<std::size_t> Includes::open(std::string_view path, Span at, std::size_t from, Diagnostics& diags) {
  if (!enabled_) {
    diags.error(DiagnosticCode::IncludeUnavailable, at, "'include' needs the scene to be a file (this one was compiled from memory)");
    return std::nullopt;
  }
  if (path.empty()) {
    diags.error(DiagnosticCode::IncludeNotFound, at, "'include' needs a file name");
    return std::nullopt;
  }
  // Relative to the including file, as C's #include "..." and glslc's are.
  fs::path target = fs::path(path).is_absolute() ? fs::path(path) : fs::path(sources_.file(from).path()).parent_path() / path;
  target = target.lexically_normal();
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(target, ec);
  if (ec) canonical = target;
  // A cycle: this file is the main file or already on the chain of open includes.
  auto same_file = [&](std::size_t i) {
    std::error_code e;
    return fs::equivalent(sources_.file(i).path(), canonical, e);
  };
  std::vector<std::size_t> chain{0};
  chain.insert(chain.end(), open_.begin(), open_.end());
  for (std::size_t i : chain)
    if (same_file(i)) {
      diags.error(DiagnosticCode::IncludeCycle, at, fmt::format("'{}' includes itself (an include cycle)", target.string()));
      for (auto it = chain.rbegin(); it != chain.rend(); ++it)
        if (auto where = sources_.included_at(*it)) diags.note(*where, fmt::format("'{}' was included here", sources_.file(*it).path()));
      return std::nullopt;
    }
  if (static_cast<int>(open_.size()) >= kMaxIncludeDepth) {
    diags.error(DiagnosticCode::IncludeTooDeep, at, fmt::format("includes nest more than {} deep", kMaxIncludeDepth));
    return std::nullopt;
  }
  if (fs::is_directory(target, ec)) {
    diags.error(DiagnosticCode::IncludeNotFound, at, fmt::format("'{}' is a directory, not a scene file", target.string()));
    return std::nullopt;
  }
  std::ifstream in(target, std::ios::binary);
  if (!in) {
    diags.error(DiagnosticCode::IncludeNotFound, at, fmt::format("cannot open included file '{}'", target.string()));
    return std::nullopt;
  }
  std::string text = read_at_most(in, max_bytes_);
  if (text.size() > max_bytes_) {
    diags.error(DiagnosticCode::IncludeTooLarge, at, fmt::format("'{}' is larger than {} MiB, the limit for a scene file", target.string(), max_bytes_ >> 20));
    return std::nullopt;
  }
  std::size_t index = sources_.add(SourceFile(target.string(), std::move(text)), at);
  if (std::find(dependencies_.begin(), dependencies_.end(), target.string()) == dependencies_.end())
    dependencies_.push_back(target.string());
  open_.push_back(index);
  return index;
}

}  // namespace sdfc
