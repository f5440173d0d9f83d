// The whole compile to GLSL, both back ends: passes, range checks, view
// checks, code generation and the interpreter's scene encoding. Anything
// wrong with the input is an error at the source, never an internal one.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "driver/compile.h"
#include "fuzz_oracle.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sdfc;
  const std::string_view source(reinterpret_cast<const char*>(data), size);
  for (const Backend backend : {Backend::Specialized, Backend::Interpret}) {
    CompileOptions options;
    options.backend = backend;
    options.stop_after_glsl = true;
    options.includes = false;  // never read the machine's files
    const CompileOutput out = compile_source("fuzz.sdf", source, options);
    if (out.internal_error) fuzz::fail("bad input is the user's error, never an internal compiler error", out.diagnostics);
    fuzz::check_diagnostics(out.diagnostics, out.ok);
    if (!out.ok) return 0;  // the front end's errors are the same for both
    if (out.glsl.empty()) fuzz::fail("a successful compile has a shader");
  }
  return 0;
}
