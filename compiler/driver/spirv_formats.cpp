#include "driver/spirv_formats.h"

#include <fmt/format.h>

namespace sdfc {

std::optional<SpirvFormat> spirv_format_from_name(std::string_view name) {
  if (name == "bin") return SpirvFormat::Binary;
  if (name == "num") return SpirvFormat::Numbers;
  if (name == "c") return SpirvFormat::CInitializer;
  return std::nullopt;
}

namespace {

std::string comma_separated(std::span<const std::uint32_t> words) {
  std::string out;
  out.reserve(words.size() * 12);
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += i % 4 == 0 ? ",\n" : ",";
    fmt::format_to(std::back_inserter(out), "0x{:08x}", words[i]);
  }
  return out;
}

}  // namespace

std::string format_spirv(std::span<const std::uint32_t> words, SpirvFormat format) {
  switch (format) {
    case SpirvFormat::Binary: return std::string(reinterpret_cast<const char*>(words.data()), words.size_bytes());
    case SpirvFormat::Numbers: return words.empty() ? std::string() : comma_separated(words) + "\n";
    case SpirvFormat::CInitializer: return words.empty() ? std::string() : "{" + comma_separated(words) + "}\n";
  }
  return {};
}

}  // namespace sdfc
