// Comma-separated flag values (--sizes, --scenes, a sweep's knob values).
#pragma once
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

namespace sdfc::bench {

// The non-empty parts of `text` between separators.
inline std::vector<std::string> split(std::string_view text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(separator, start), text.size());
    if (end > start) parts.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

}  // namespace sdfc::bench
