// A source file held in memory, and byte spans into it.
#pragma once
#include <cstdint>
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

}  // namespace sdfc
