// Gives every OpName in a SPIR-V module a distinct string.
//
// glslang names each by-value argument copy "param" (thousands in a large
// scene), and SPIRV-Tools' FriendlyNameMapper, built by every validation,
// resolves a repeated name by trying "param_0", "param_1", ... in turn:
// quadratic in the repeats (grid1024: 62 % of the whole compile). A repeated
// name becomes "<name>_<id>", unique at once and still readable.
#pragma once
#include <cstdint>
#include <vector>

namespace sdfc::backend {

// Returns how many names were changed. `words` must be a SPIR-V module
// (header included); anything else is left as it is.
std::size_t make_debug_names_unique(std::vector<std::uint32_t>& words);

}  // namespace sdfc::backend
