// Diagnostics as data: severity, span, message. Rendering is separate so tests
// can assert on both the data and the exact clang-style text.
#pragma once
#include <string>
#include <vector>

#include "diag/source.h"

namespace sdfc {

enum class Severity { Error, Warning, Note };

struct Diagnostic {
  Severity severity = Severity::Error;
  Span span;
  std::string message;
};

class Diagnostics {
 public:
  void error(Span span, std::string message) { add(Severity::Error, span, std::move(message)); }
  void warning(Span span, std::string message) { add(Severity::Warning, span, std::move(message)); }
  void note(Span span, std::string message) { add(Severity::Note, span, std::move(message)); }
  void add(Severity severity, Span span, std::string message);

  // A file of garbage makes an error a token: past this many, errors are
  // counted but no longer kept (render_all shows far fewer anyway).
  static constexpr std::size_t kKeptErrors = 1000;

  bool has_errors() const { return error_count_ > 0; }
  std::size_t error_count() const { return error_count_; }
  const std::vector<Diagnostic>& all() const { return list_; }

 private:
  std::vector<Diagnostic> list_;
  std::size_t error_count_ = 0;
};

// clang's default -ferror-limit: errors shown before rendering stops.
inline constexpr std::size_t kDefaultErrorLimit = 20;
// Source lines longer than this are shown as a window around the caret.
inline constexpr std::size_t kShownLineWidth = 160;

// "file:line:col: error: message", the source line, and a caret under the
// span; in an included file, clang's "In file included from" lines before it.
std::string render(const Diagnostic& diagnostic, const SourceSet& sources);
// In source order; after `error_limit` errors (0: no limit) the rest are only counted.
std::string render_all(const Diagnostics& diagnostics, const SourceSet& sources, std::size_t error_limit = kDefaultErrorLimit);
// The same for a compilation of one file.
std::string render(const Diagnostic& diagnostic, const SourceFile& file);
std::string render_all(const Diagnostics& diagnostics, const SourceFile& file, std::size_t error_limit = kDefaultErrorLimit);

}  // namespace sdfc
