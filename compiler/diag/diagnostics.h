// Diagnostics as data: severity, span, message. Rendering is separate so tests
// can assert on both the data and the exact clang-style text.
#pragma once
#include <string>
#include <vector>

#include "diag/codes.h"
#include "diag/source.h"

namespace sdfc {

enum class Severity { Error, Warning, Note };

struct Diagnostic {
  Severity severity = Severity::Error;
  Span span;
  std::string message;
  DiagnosticCode code = DiagnosticCode::Unclassified;
};

class Diagnostics {
 public:
  void error(DiagnosticCode code, Span span, std::string message) { add(Severity::Error, code, span, std::move(message)); }
  void warning(DiagnosticCode code, Span span, std::string message) { add(Severity::Warning, code, span, std::move(message)); }
  // A note explains the diagnostic before it and shares its code.
  void note(Span span, std::string message);
  void add(Severity severity, DiagnosticCode code, Span span, std::string message);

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

// A diagnostic resolved to its file, line and column: what the JSON and SARIF
// formats report (diag/diagnostics_json.h), and what the library API returns.
struct IncludedFrom {
  std::string file;
  std::uint32_t line = 0;
};
struct LocatedDiagnostic {
  Severity severity = Severity::Error;
  DiagnosticCode code = DiagnosticCode::Unclassified;
  std::string message;
  std::string file;  // empty: no place in a file (a command-line or I/O error)
  std::uint32_t line = 0, column = 0;          // 1-based; 0 without a file
  std::uint32_t end_line = 0, end_column = 0;  // one past the span's last byte
  std::vector<IncludedFrom> included_from;     // the include chain, outermost first
};
const char* severity_name(Severity severity);  // "error", "warning", "note"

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
// Every kept diagnostic, in render_all's order (no error limit: tools want them all).
std::vector<LocatedDiagnostic> locate_all(const Diagnostics& diagnostics, const SourceSet& sources);

}  // namespace sdfc
