#include "embedded_files.h"

#include <cstdio>
#include <cstdlib>

namespace sdfc::embedded {

std::string_view file(std::string_view path) {
  for (const EmbeddedFile& f : all_files())
    if (f.path == path) return f.contents;
  std::fprintf(stderr, "sdfc: internal error: no embedded shader file '%.*s'\n",
               static_cast<int>(path.size()), path.data());
  std::abort();
}

}  // namespace sdfc::embedded
