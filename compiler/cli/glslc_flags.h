// glslc's one-dash flags with a value after '=', which CLI11 cannot spell:
// -mfmt=bin|c|num (how SPIR-V is written). Taken out of argv before CLI11
// parses the rest, like -ferror-limit= and the depfile flags.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace sdfc::cli {

struct OutputFormatFlag {
  std::string format;  // "" when not given
  std::vector<char*> rest;
};

inline OutputFormatFlag take_output_format(const std::vector<char*>& args) {
  constexpr std::string_view kFlag = "-mfmt=";
  OutputFormatFlag out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string_view arg = args[i];
    if (i > 0 && arg.starts_with(kFlag)) out.format = std::string(arg.substr(kFlag.size()));
    else out.rest.push_back(args[i]);
  }
  return out;
}

}  // namespace sdfc::cli
