// Walking a SPIR-V module's instructions, for the few places that read or
// rewrite a module word by word (debug names, bindings).
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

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

// Whether the module is shaped as sdfc's shaders are: a GLCompute entry point
// and a buffer at kOutputBinding (interface.h). A foreign shader is refused
// rather than dispatched over buffers it does not expect.
bool has_sdfc_interface(std::span<const std::uint32_t> words);

// The module with `OpSourceExtension "text"` added among its debug
// instructions (it changes nothing the driver runs: a tag, e.g. which scene
// sidecar belongs to it).
std::vector<std::uint32_t> with_source_extension(std::span<const std::uint32_t> words, std::string_view text);
// The text of the first OpSourceExtension starting with `prefix`, without it; nullopt when none.
std::optional<std::string> source_extension(std::span<const std::uint32_t> words, std::string_view prefix);

}  // namespace sdfc::backend
