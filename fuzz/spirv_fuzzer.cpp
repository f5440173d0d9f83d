// Through glslang, spirv-opt and spirv-val: whatever the compiler accepts,
// the shader it makes is valid SPIR-V (compile_source validates it and
// reports a rejection as an internal compiler error, which fails here).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "driver/compile.h"
#include "fuzz_oracle.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sdfc;
  CompileOptions options;
  options.includes = false;  // never read the machine's files
  const CompileOutput out = compile_source("fuzz.sdf", std::string_view(reinterpret_cast<const char*>(data), size), options);
  if (out.internal_error) fuzz::fail("bad input is the user's error, never an internal compiler error", out.diagnostics);
  fuzz::check_diagnostics(out.diagnostics, out.ok);
  if (out.ok && out.spirv.empty()) sdfc::fuzz::fail("a successful compile has SPIR-V");
  return 0;
}
