#include "diag/diagnostics.h"

#include <algorithm>

#include <fmt/format.h>

namespace sdfc {

void Diagnostics::add(Severity severity, DiagnosticCode code, Span span, std::string message) {
  if (severity == Severity::Error) ++error_count_;
  if (error_count_ > kKeptErrors) return;  // past the limit nothing is kept, warnings and notes included
  list_.push_back({severity, span, std::move(message), code});
}

void Diagnostics::note(Span span, std::string message) {
  add(Severity::Note, list_.empty() ? DiagnosticCode::Unclassified : list_.back().code, span, std::move(message));
}

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

namespace {

std::string render_in(const Diagnostic& d, const SourceFile& file) {
  LineCol at = file.line_col(d.span.begin);
  std::string out = fmt::format("{}:{}:{}: {}: {}\n", file.path(), at.line, at.column, severity_name(d.severity), d.message);
  std::string_view line = file.line_text(at.line);
  std::uint32_t line_end_offset = d.span.begin - (at.column - 1) + static_cast<std::uint32_t>(line.size());
  std::uint32_t end = std::min(d.span.end, line_end_offset);
  // A long line is cut to a window that starts a third of it before the caret.
  std::size_t first = 0, column = at.column - 1;
  std::string shown_prefix, shown_suffix;
  if (line.size() > kShownLineWidth) {
    first = column > kShownLineWidth / 3 ? column - kShownLineWidth / 3 : 0;
    first = std::min(first, line.size() - kShownLineWidth);
    if (first > 0) shown_prefix = "...";
    if (first + kShownLineWidth < line.size()) shown_suffix = "...";
    line = line.substr(first, kShownLineWidth);
    column -= first;
    end = std::min<std::uint32_t>(end, d.span.begin + static_cast<std::uint32_t>(line.size() - column));
  }
  out += fmt::format("{}{}{}\n", shown_prefix, line, shown_suffix);
  // Tabs are kept in the caret line so the caret stays aligned with the source.
  std::string caret(shown_prefix.size(), ' ');
  for (std::size_t i = 0; i < column && i < line.size(); ++i) caret += line[i] == '\t' ? '\t' : ' ';
  caret += '^';
  for (std::uint32_t i = d.span.begin + 1; i < end; ++i) caret += '~';
  out += caret + "\n";
  return out;
}

// The `include`s that brought file `i` in, outermost first.
std::vector<IncludedFrom> include_chain(const SourceSet& sources, std::size_t i) {
  std::vector<IncludedFrom> chain;
  for (std::size_t f = i; sources.included_at(f);) {
    Span at = *sources.included_at(f);
    f = sources.file_at(at.begin);
    chain.insert(chain.begin(), {sources.file(f).path(), sources.file(f).line_col(at.begin - sources.base(f)).line});
  }
  return chain;
}

// A copy with one file: the single-file overloads' set.
SourceSet single(const SourceFile& file) { return SourceSet(SourceFile(file.path(), std::string(file.text()))); }

}  // namespace

std::string render(const Diagnostic& d, const SourceSet& sources) {
  std::size_t i = sources.file_at(d.span.begin);
  std::string chain;
  for (const IncludedFrom& at : include_chain(sources, i))
    chain += fmt::format("In file included from {}:{}:\n", at.file, at.line);
  Diagnostic local = d;
  local.span = {d.span.begin - sources.base(i), std::max(d.span.end, d.span.begin) - sources.base(i)};
  return chain + render_in(local, sources.file(i));
}

std::string render(const Diagnostic& d, const SourceFile& file) { return render_in(d, file); }

std::string render_all(const Diagnostics& diagnostics, const SourceFile& file, std::size_t error_limit) {
  return render_all(diagnostics, single(file), error_limit);
}

namespace {

// In source order, like a compiler reading top to bottom; a note stays with
// the diagnostic it explains. Stable, so equal positions keep report order.
std::vector<std::vector<const Diagnostic*>> in_source_order(const Diagnostics& diagnostics, const SourceSet& sources) {
  std::vector<std::vector<const Diagnostic*>> groups;
  for (const Diagnostic& d : diagnostics.all()) {
    if (d.severity == Severity::Note && !groups.empty()) groups.back().push_back(&d);
    else groups.push_back({&d});
  }
  std::stable_sort(groups.begin(), groups.end(), [&](const auto& a, const auto& b) {
    return sources.order_key(a[0]->span.begin) < sources.order_key(b[0]->span.begin);
  });
  return groups;
}

LocatedDiagnostic locate(const Diagnostic& d, const SourceSet& sources) {
  LocatedDiagnostic out{d.severity, d.code, d.message};
  std::size_t i = sources.file_at(d.span.begin);
  const SourceFile& file = sources.file(i);
  out.file = file.path();
  LineCol begin = file.line_col(d.span.begin - sources.base(i));
  LineCol end = file.line_col(std::max(d.span.end, d.span.begin) - sources.base(i));
  out.line = begin.line;
  out.column = begin.column;
  out.end_line = end.line;
  out.end_column = end.column;
  out.included_from = include_chain(sources, i);
  return out;
}

}  // namespace

std::vector<LocatedDiagnostic> locate_all(const Diagnostics& diagnostics, const SourceSet& sources) {
  std::vector<LocatedDiagnostic> out;
  for (const auto& group : in_source_order(diagnostics, sources))
    for (const Diagnostic* d : group) out.push_back(locate(*d, sources));
  return out;
}

std::string render_all(const Diagnostics& diagnostics, const SourceSet& sources, std::size_t error_limit) {
  const auto groups = in_source_order(diagnostics, sources);
  std::string out;
  std::size_t shown = 0;
  for (const auto& group : groups) {
    if (error_limit > 0 && shown == error_limit && group[0]->severity == Severity::Error) {
      out += fmt::format("{}: fatal error: too many errors emitted, stopping now [-ferror-limit={}]\n", sources.file(0).path(), error_limit);
      break;
    }
    shown += group[0]->severity == Severity::Error;
    for (const Diagnostic* d : group) out += render(*d, sources);
  }
  if (diagnostics.error_count() > 0)
    out += fmt::format("{} error{} generated.\n", diagnostics.error_count(), diagnostics.error_count() == 1 ? "" : "s");
  return out;
}

}  // namespace sdfc
