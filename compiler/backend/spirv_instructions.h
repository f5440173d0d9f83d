// Walking a SPIR-V module's instructions, for the few places that read or
// rewrite a module word by word (debug names, bindings).
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>

namespace sdfc::backend {

constexpr std::uint32_t kSpirvMagic = 0x07230203;
constexpr std::size_t kSpirvHeaderWords = 5;

// Calls visit(opcode, instruction words) for each instruction after the
// header, in order. Returns false (after visiting what came before) when
// `words` is not a module or an instruction's word count runs past the end.
template <typename Visit>
bool for_each_instruction(std::span<const std::uint32_t> words, Visit visit) {
  if (words.size() < kSpirvHeaderWords || words[0] != kSpirvMagic) return false;
  for (std::size_t i = kSpirvHeaderWords; i < words.size();) {
    const std::uint32_t count = words[i] >> 16;
    if (count == 0 || i + count > words.size()) return false;
    visit(words[i] & 0xffff, words.subspan(i, count));
    i += count;
  }
  return true;
}

// Whether some variable is decorated with Binding `binding` (sdfc's shaders:
// kSceneBinding means the shader reads a scene buffer, which must be bound).
bool declares_binding(std::span<const std::uint32_t> words, std::uint32_t binding);

}  // namespace sdfc::backend
