#include "backend/unique_debug_names.h"

#include <cstring>
#include <string>
#include <unordered_set>

namespace sdfc::backend {

namespace {

constexpr std::uint32_t kMagic = 0x07230203;
constexpr std::size_t kHeaderWords = 5;
constexpr std::uint32_t kOpName = 5;

// A nul-terminated string packed into words, as SPIR-V literals are.
void append_literal(std::vector<std::uint32_t>& out, const std::string& text) {
  const std::size_t words = text.size() / 4 + 1;  // always room for the nul
  const std::size_t at = out.size();
  out.resize(at + words, 0);
  std::memcpy(out.data() + at, text.data(), text.size());
}

}  // namespace

std::size_t make_debug_names_unique(std::vector<std::uint32_t>& words) {
  if (words.size() < kHeaderWords || words[0] != kMagic) return 0;
  std::unordered_set<std::string> used;  // lookups only: the output does not depend on its order
  std::vector<std::uint32_t> out(words.begin(), words.begin() + kHeaderWords);
  out.reserve(words.size());
  std::size_t renamed = 0;
  for (std::size_t i = kHeaderWords; i < words.size();) {
    const std::uint32_t count = words[i] >> 16, opcode = words[i] & 0xffff;
    if (count == 0 || i + count > words.size()) return 0;  // malformed: leave it to the validator
    if (opcode == kOpName && count >= 3) {
      const std::uint32_t target = words[i + 1];
      const char* chars = reinterpret_cast<const char*>(&words[i + 2]);
      std::string name(chars, strnlen(chars, (count - 2) * 4));
      if (!used.insert(name).second) {
        name += "_" + std::to_string(target);  // ids are unique, so this is too (barring a user's own "x_7")
        used.insert(name);
        ++renamed;
      }
      const std::size_t at = out.size();
      out.push_back(0);
      out.push_back(target);
      append_literal(out, name);
      out[at] = static_cast<std::uint32_t>((out.size() - at) << 16) | kOpName;
    } else {
      out.insert(out.end(), words.begin() + i, words.begin() + i + count);
    }
    i += count;
  }
  words = std::move(out);
  return renamed;
}

}  // namespace sdfc::backend
