#include "backend/spirv_instructions.h"

namespace sdfc::backend {

bool declares_binding(std::span<const std::uint32_t> words, std::uint32_t binding) {
  constexpr std::uint32_t kOpDecorate = 71, kDecorationBinding = 33;
  bool found = false;
  for_each_instruction(words, [&](std::uint32_t opcode, std::span<const std::uint32_t> inst) {
    found = found || (opcode == kOpDecorate && inst.size() == 4 && inst[2] == kDecorationBinding && inst[3] == binding);
  });
  return found;
}

}  // namespace sdfc::backend
