// Diagnostics for tools: --diagnostics-format=json (schemas/diagnostics.schema.json)
// and SARIF 2.1.0, which editors and CI annotate from. The clang-style text of
// diagnostics.h stays the default; these carry the same diagnostics, with codes.
#pragma once
#include <span>
#include <string>
#include <string_view>

#include "diag/diagnostics.h"

namespace sdfc {

// One object: {"version": 1, "diagnostics": [...], "errors": N, "warnings": N};
// a note is a child of the diagnostic before it, as in GCC's JSON format.
std::string diagnostics_json(std::span<const LocatedDiagnostic> diagnostics);

// A SARIF log with one run: the tool and every code as a rule, each diagnostic
// a result at its physical location (notes as related locations).
std::string diagnostics_sarif(std::span<const LocatedDiagnostic> diagnostics, std::string_view tool_version);

}  // namespace sdfc
