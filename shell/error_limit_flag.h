// clang's `-ferror-limit=N` (0: no limit), which CLI11 cannot spell (one dash,
// many letters): taken out of argv before CLI11 parses the rest. Shared by
// every shell that compiles a scene.
#pragma once
#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace sdfc::cli {

struct ErrorLimitFlag {
  std::vector<char*> rest;  // argv without the flag, for CLI::App::parse
  std::string error;        // a malformed value, for the usage error
};

inline ErrorLimitFlag take_error_limit(int argc, char** argv, std::size_t& limit) {
  constexpr std::string_view kFlag = "-ferror-limit=";
  ErrorLimitFlag out;
  for (int i = 0; i < argc; ++i) {
    std::string_view arg = argv[i];
    if (i == 0 || !arg.starts_with(kFlag)) {
      out.rest.push_back(argv[i]);
      continue;
    }
    std::string_view value = arg.substr(kFlag.size());
    auto [end, failed] = std::from_chars(value.data(), value.data() + value.size(), limit);
    if (failed != std::errc() || end != value.data() + value.size())
      out.error = "-ferror-limit expects a whole number (0: no limit), got '" + std::string(value) + "'";
  }
  return out;
}

}  // namespace sdfc::cli
