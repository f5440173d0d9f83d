#include "diag/source.h"

#include <algorithm>

namespace sdfc {

SourceFile::SourceFile(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {
  // A lone CR (classic Mac OS files) ends a line as LF does; byte offsets stay.
  for (std::size_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\r' && (i + 1 == text_.size() || text_[i + 1] != '\n')) text_[i] = '\n';
  line_starts_.push_back(0);
  for (std::uint32_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
}

LineCol SourceFile::line_col(std::uint32_t offset) const {
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  auto line = static_cast<std::uint32_t>(it - line_starts_.begin());  // 1-based
  return {line, offset - line_starts_[line - 1] + 1};
}

std::string_view SourceFile::line_text(std::uint32_t line) const {
  if (line == 0 || line > line_starts_.size()) return {};
  std::uint32_t begin = line_starts_[line - 1];
  std::uint32_t end = line < line_starts_.size() ? line_starts_[line] : static_cast<std::uint32_t>(text_.size());
  std::string_view s(text_.data() + begin, end - begin);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

SourceSet::SourceSet(SourceFile main) { add(std::move(main)); }

std::size_t SourceSet::add(SourceFile file, std::optional<Span> included_at) {
  // One past the previous file's end, so its end-of-file position stays its own.
  std::uint32_t base = files_.empty() ? 0 : bases_.back() + static_cast<std::uint32_t>(files_.back()->text().size()) + 1;
  files_.push_back(std::make_unique<SourceFile>(std::move(file)));
  bases_.push_back(base);
  included_at_.push_back(included_at);
  return files_.size() - 1;
}

std::size_t SourceSet::file_at(std::uint32_t offset) const {
  auto it = std::upper_bound(bases_.begin(), bases_.end(), offset);
  return it == bases_.begin() ? 0 : static_cast<std::size_t>(it - bases_.begin()) - 1;
}

std::vector<std::uint32_t> SourceSet::order_key(std::uint32_t offset) const {
  std::vector<std::uint32_t> key{offset};
  for (std::size_t i = file_at(offset); i < included_at_.size() && included_at_[i]; i = file_at(included_at_[i]->begin))
    key.insert(key.begin(), included_at_[i]->begin);
  return key;
}

}  // namespace sdfc
