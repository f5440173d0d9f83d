#include "diag/diagnostics_json.h"

#include <nlohmann/json.hpp>

namespace sdfc {

namespace {

using nlohmann::json;

json location_json(const LocatedDiagnostic& d) {
  json out = json::object();
  if (d.file.empty()) return out;
  out["file"] = d.file;
  if (d.line == 0) return out;  // the whole file (e.g. too large to read)
  out["line"] = d.line;
  out["column"] = d.column;
  out["end_line"] = d.end_line;
  out["end_column"] = d.end_column;
  json chain = json::array();
  for (const IncludedFrom& at : d.included_from) chain.push_back({{"file", at.file}, {"line", at.line}});
  out["included_from"] = std::move(chain);
  return out;
}

json diagnostic_json(const LocatedDiagnostic& d) {
  json out = {{"severity", severity_name(d.severity)},
              {"code", info(d.code).id},
              {"name", info(d.code).name},
              {"message", d.message}};
  out.update(location_json(d));
  return out;
}

// Diagnostics with their notes: the JSON's and SARIF's shape.
template <typename Fn>
void for_each_with_notes(std::span<const LocatedDiagnostic> all, Fn&& fn) {
  for (std::size_t i = 0; i < all.size();) {
    std::size_t end = i + 1;
    while (end < all.size() && all[end].severity == Severity::Note) ++end;
    fn(all[i], all.subspan(i + 1, end - i - 1));
    i = end;
  }
}

json sarif_location(const LocatedDiagnostic& d) {
  json physical = {{"artifactLocation", {{"uri", d.file}}}};
  if (d.line > 0)
    physical["region"] = {{"startLine", d.line}, {"startColumn", d.column}, {"endLine", d.end_line}, {"endColumn", d.end_column}};
  return {{"physicalLocation", std::move(physical)}, {"message", {{"text", d.message}}}};
}

}  // namespace

std::string diagnostics_json(std::span<const LocatedDiagnostic> diagnostics) {
  json list = json::array();
  std::size_t errors = 0, warnings = 0;
  for_each_with_notes(diagnostics, [&](const LocatedDiagnostic& d, std::span<const LocatedDiagnostic> notes) {
    json entry = diagnostic_json(d);
    json children = json::array();
    for (const LocatedDiagnostic& n : notes) children.push_back(diagnostic_json(n));
    entry["children"] = std::move(children);
    list.push_back(std::move(entry));
    errors += d.severity == Severity::Error;
    warnings += d.severity == Severity::Warning;
  });
  json out = {{"version", 1}, {"diagnostics", std::move(list)}, {"errors", errors}, {"warnings", warnings}};
  return out.dump(2) + "\n";
}

std::string diagnostics_sarif(std::span<const LocatedDiagnostic> diagnostics, std::string_view tool_version) {
  json rules = json::array();
  for (const DiagnosticCodeInfo& code : all_diagnostic_codes())
    rules.push_back({{"id", code.id}, {"name", code.name}, {"shortDescription", {{"text", code.summary}}}});
  json results = json::array();
  for_each_with_notes(diagnostics, [&](const LocatedDiagnostic& d, std::span<const LocatedDiagnostic> notes) {
    json result = {{"ruleId", info(d.code).id},
                   {"ruleIndex", static_cast<std::size_t>(d.code)},
                   {"level", severity_name(d.severity)},  // SARIF's levels have the same names
                   {"message", {{"text", d.message}}}};
    if (!d.file.empty()) result["locations"] = json::array({sarif_location(d)});
    json related = json::array();
    for (const LocatedDiagnostic& n : notes)
      if (!n.file.empty()) related.push_back(sarif_location(n));
    if (!related.empty()) result["relatedLocations"] = std::move(related);
    results.push_back(std::move(result));
  });
  json log = {
      {"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
      {"version", "2.1.0"},
      {"runs", json::array({{{"tool", {{"driver", {{"name", "sdfc"},
                                                   {"version", tool_version},
                                                   {"rules", std::move(rules)}}}}},
                             {"results", std::move(results)}}})}};
  return log.dump(2) + "\n";
}

}  // namespace sdfc
