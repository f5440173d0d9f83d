// glslc's -mfmt: SPIR-V as binary, or as text a C/C++ file can #include —
// `num`, the words as comma-separated hex numbers, and `c`, the same in braces
// (an initializer list: `const uint32_t shader[] =` + #include + `;`). Laid
// out as glslc does: 0x%08x, four words a line.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace sdfc {

enum class SpirvFormat { Binary, Numbers, CInitializer };
std::optional<SpirvFormat> spirv_format_from_name(std::string_view name);  // "bin", "num", "c"

// The bytes of the output file (Binary: the words in the host's order, as glslc writes them).
std::string format_spirv(std::span<const std::uint32_t> words, SpirvFormat format);

}  // namespace sdfc
