#include "diag/codes.h"

#include <array>

namespace sdfc {

namespace {
constexpr DiagnosticCodeInfo kCodes[] = {
#define SDFC_CODE_INFO(name, code, summary) {DiagnosticCode::name, code, #name, summary},
    SDFC_DIAGNOSTIC_CODES(SDFC_CODE_INFO)
#undef SDFC_CODE_INFO
};
}  // namespace

std::span<const DiagnosticCodeInfo> all_diagnostic_codes() { return kCodes; }

const DiagnosticCodeInfo& info(DiagnosticCode code) { return kCodes[static_cast<std::size_t>(code)]; }

std::optional<DiagnosticCode> diagnostic_code_from_id(std::string_view id) {
  for (const DiagnosticCodeInfo& c : kCodes)
    if (c.id == id) return c.code;
  return std::nullopt;
}

}  // namespace sdfc
