#include "backend/unique_debug_names.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <unordered_set>

#include "backend/spirv_instructions.h"

namespace sdfc::backend {

namespace {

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
  std::unordered_set<std::string> used;  // lookups only: the output does not depend on its order
  std::vector<std::uint32_t> out(words.begin(), words.begin() + std::min(words.size(), kSpirvHeaderWords));
  out.reserve(words.size());
  std::size_t renamed = 0;
  const bool ok = for_each_instruction(words, [&](std::uint32_t opcode, std::span<const std::uint32_t> inst) {
    if (opcode != kOpName || inst.size() < 3) {
      out.insert(out.end(), inst.begin(), inst.end());
      return;
    }
    const std::uint32_t target = inst[1];
    const char* chars = reinterpret_cast<const char*>(&inst[2]);
    std::string name(chars, strnlen(chars, (inst.size() - 2) * 4));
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
  });
  if (!ok) return 0;  // not a module, or malformed: left to the validator, unchanged
  words = std::move(out);
  return renamed;
}

}  // namespace sdfc::backend
