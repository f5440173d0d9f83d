// A source file held in memory, and byte spans into it.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sdfc {

// Half-open byte range [begin, end) in one SourceFile.
struct Span {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  static Span cover(Span a, Span b) { return {a.begin < b.begin ? a.begin : b.begin, a.end > b.end ? a.end : b.end}; }
};

struct LineCol {
  std::uint32_t line = 1;    // 1-based
  std::uint32_t column = 1;  // 1-based, in bytes
};

class SourceFile {
 public:
  SourceFile(std::string path, std::string text);

  const std::string& path() const { return path_; }
  std::string_view text() const { return text_; }
  LineCol line_col(std::uint32_t offset) const;
  std::string_view line_text(std::uint32_t line) const;  // without the newline

 private:
  std::string path_;
  std::string text_;
  std::vector<std::uint32_t> line_starts_;
};

// The files of one compilation: the scene and every file it includes. Each
// file's offsets start at its base, so one Span names a place in any of them
// (the main file's base is 0: a single-file compilation's spans are plain offsets).
class SourceSet {
 public:
  SourceSet() = default;
  explicit SourceSet(SourceFile main);
  // Returns its index. `included_at`: the `include` that brought it in.
  std::size_t add(SourceFile file, std::optional<Span> included_at = std::nullopt);
  std::size_t size() const { return files_.size(); }
  const SourceFile& file(std::size_t i) const { return *files_[i]; }
  std::uint32_t base(std::size_t i) const { return bases_[i]; }
  std::optional<Span> included_at(std::size_t i) const { return included_at_[i]; }
  // The file holding `offset` (the last file when past them all).
  std::size_t file_at(std::uint32_t offset) const;
  // The include chain down to `offset`, outermost first, each a (global) offset:
  // diagnostics sort by it, so an included file's come where it was included.
  std::vector<std::uint32_t> order_key(std::uint32_t offset) const;

 private:
  std::vector<std::unique_ptr<SourceFile>> files_;  // stable: tokens view their text
  std::vector<std::uint32_t> bases_;
  std::vector<std::optional<Span>> included_at_;
};

}  // namespace sdfc
