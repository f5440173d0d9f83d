// sdfc as a library: compile scene text at run time, as an editor or a game
// with user-made levels would, and report errors as data.
#include <sdfc/sdfc.h>

#include <cstdio>

int main() {
  sdfc::api::Result ok = sdfc::api::compile_source("param r { default 1; min 0.5; max 2 }\nsphere { radius r }\n", "ball.sdf");
  if (!ok.ok) {
    std::fputs(ok.diagnostics_text.c_str(), stderr);
    return 1;
  }
  std::printf("ball.sdf: %zu SPIR-V words, %zu bytes of reflection\n", ok.spirv.size(), ok.reflection.size());

  sdfc::api::Result bad = sdfc::api::compile_source("sphere { radius -1 }\n", "bad.sdf");
  for (const sdfc::api::Diagnostic& d : bad.diagnostics)
    std::printf("bad.sdf: %s at %u:%u: %s\n", d.code.c_str(), d.line, d.column, d.message.c_str());
  // The bad scene must fail with its error located; the good one must not.
  return !bad.ok && !bad.diagnostics.empty() && bad.diagnostics[0].line == 1 ? 0 : 1;
}
