#include "backend/spirv_instructions.h"

#include "interface.h"

namespace sdfc::backend {

bool declares_binding(std::span<const std::uint32_t> words, std::uint32_t binding) {
  constexpr std::uint32_t kOpDecorate = 71, kDecorationBinding = 33;
  bool found = false;
  for_each_instruction(words, [&](std::uint32_t opcode, std::span<const std::uint32_t> inst) {
    found = found || (opcode == kOpDecorate && inst.size() == 4 && inst[2] == kDecorationBinding && inst[3] == binding);
  });
  return found;
}

namespace {

constexpr std::uint32_t kOpSourceExtension = 4, kOpEntryPoint = 15, kOpExecutionMode = 16, kOpMemoryModel = 14,
                        kOpCapability = 17, kOpExtension = 10, kOpExtInstImport = 11, kOpExecutionModeId = 331;

// A SPIR-V literal string: UTF-8, nul-terminated, padded to whole words.
std::string literal_string(std::span<const std::uint32_t> words) {
  std::string text;
  for (std::uint32_t w : words)
    for (int b = 0; b < 4; ++b) {
      char c = static_cast<char>((w >> (8 * b)) & 0xff);
      if (c == '\0') return text;
      text += c;
    }
  return text;
}

}  // namespace

bool has_sdfc_interface(std::span<const std::uint32_t> words) {
  constexpr std::uint32_t kGLCompute = 5;
  bool compute = false;
  for_each_instruction(words, [&](std::uint32_t opcode, std::span<const std::uint32_t> inst) {
    compute = compute || (opcode == kOpEntryPoint && inst.size() >= 2 && inst[1] == kGLCompute);
  });
  return compute && declares_binding(words, iface::kOutputBinding);
}

std::vector<std::uint32_t> with_source_extension(std::span<const std::uint32_t> words, std::string_view text) {
  // After the module's preamble (capabilities ... execution modes), where the debug section starts.
  std::size_t at = kSpirvHeaderWords, i = kSpirvHeaderWords;
  for_each_instruction(words, [&](std::uint32_t opcode, std::span<const std::uint32_t> inst) {
    bool preamble = opcode == kOpCapability || opcode == kOpExtension || opcode == kOpExtInstImport || opcode == kOpMemoryModel ||
                    opcode == kOpEntryPoint || opcode == kOpExecutionMode || opcode == kOpExecutionModeId;
    i += inst.size();
    if (preamble) at = i;
  });
  std::vector<std::uint32_t> string_words((text.size() + 4) / 4, 0u);
  for (std::size_t c = 0; c < text.size(); ++c)
    string_words[c / 4] |= std::uint32_t(static_cast<unsigned char>(text[c])) << (8 * (c % 4));
  std::vector<std::uint32_t> out(words.begin(), words.begin() + static_cast<std::ptrdiff_t>(at));
  out.push_back(static_cast<std::uint32_t>((1 + string_words.size()) << 16) | kOpSourceExtension);
  out.insert(out.end(), string_words.begin(), string_words.end());
  out.insert(out.end(), words.begin() + static_cast<std::ptrdiff_t>(at), words.end());
  return out;
}

std::optional<std::string> source_extension(std::span<const std::uint32_t> words, std::string_view prefix) {
  std::optional<std::string> found;
  for_each_instruction(words, [&](std::uint32_t opcode, std::span<const std::uint32_t> inst) {
    if (found || opcode != kOpSourceExtension) return;
    std::string text = literal_string(inst.subspan(1));
    if (text.starts_with(prefix)) found = text.substr(prefix.size());
  });
  return found;
}

}  // namespace sdfc::backend
