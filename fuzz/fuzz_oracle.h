// What every fuzz target checks beyond "no crash": the compiler's promises to
// a user, turned into aborts that libFuzzer reports with the input.
#pragma once
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace sdfc::fuzz {

[[noreturn]] inline void fail(std::string_view promise, std::string_view detail = {}) {
  std::fprintf(stderr, "sdfc fuzz: broken promise: %.*s\n%.*s\n", static_cast<int>(promise.size()), promise.data(),
               static_cast<int>(detail.size()), detail.data());
  std::abort();
}

// Diagnostics stay readable whatever the input: -ferror-limit keeps 20
// errors, each line is cut to a window around the caret.
inline constexpr std::size_t kMaxDiagnosticBytes = 64 * 1024;

inline void check_diagnostics(std::string_view diagnostics, bool ok) {
  if (diagnostics.size() > kMaxDiagnosticBytes) fail("diagnostics are bounded", diagnostics.substr(0, 4096));
  if (!ok && diagnostics.find("error") == std::string_view::npos) fail("a failed compile says why");
}

}  // namespace sdfc::fuzz
