// The front end alone (lex, parse, check, lower): fast enough for millions of
// runs. Any input either lowers to IR the verifier accepts or is an error
// with a bounded, clang-style report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "diag/diagnostics.h"
#include "fuzz_oracle.h"
#include "ir/printer.h"
#include "ir/verifier.h"
#include "lower/lower.h"
#include "syntax/parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sdfc;
  const SourceFile file{"fuzz.sdf", std::string(reinterpret_cast<const char*>(data), size)};
  Diagnostics diagnostics;
  const ast::File tree = parse(file, diagnostics);
  const std::optional<ir::Module> module = lower(tree, diagnostics);
  fuzz::check_diagnostics(render_all(diagnostics, file), module.has_value());
  if (module) {
    if (diagnostics.has_errors()) fuzz::fail("no IR comes out of a file with errors");
    if (const auto broken = ir::verify(*module); !broken.empty()) fuzz::fail("lowering makes verified IR", broken.front());
    if (ir::print(*module).empty()) fuzz::fail("verified IR prints");
  } else if (!diagnostics.has_errors()) {
    fuzz::fail("a file that does not lower has an error");
  }
  return 0;
}
