// glslc's (and gcc's) depfile flags, which CLI11 cannot spell (one dash, many
// letters): -M (the rule only, to stdout or -MF), -MD (compile and write it),
// -MF FILE (where; default <output>.d), -MT TARGET (the rule's target; default
// the output). Taken out of argv before CLI11 parses the rest.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace sdfc::cli {

struct DepfileFlags {
  bool only_rule = false;  // -M / -MM
  bool with_compile = false;  // -MD / -MMD
  std::string file;    // -MF
  std::string target;  // -MT
  std::vector<char*> rest;
  std::string error;
  bool wanted() const { return only_rule || with_compile; }
};

inline DepfileFlags take_depfile_flags(std::vector<char*> args) {
  DepfileFlags out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string_view arg = args[i];
    if (i == 0) {
      out.rest.push_back(args[i]);
    } else if (arg == "-M" || arg == "-MM") {
      out.only_rule = true;
    } else if (arg == "-MD" || arg == "-MMD") {
      out.with_compile = true;
    } else if (arg == "-MF" || arg == "-MT") {
      if (i + 1 == args.size()) {
        out.error = std::string(arg) + " needs a value";
        break;
      }
      (arg == "-MF" ? out.file : out.target) = args[++i];
    } else {
      out.rest.push_back(args[i]);
    }
  }
  return out;
}

}  // namespace sdfc::cli
