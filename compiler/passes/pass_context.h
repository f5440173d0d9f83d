// What a pass may report besides its result.
#pragma once
#include <vector>

#include "diag/diagnostics.h"

namespace sdfc::passes {

struct PassContext {
  Diagnostics diagnostics;  // warnings, with the source span of the node responsible
};

}  // namespace sdfc::passes
