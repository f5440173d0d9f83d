// The one table describing every IR op: its name, operand count and parameter
// layout. The printer, verifier and passes read it instead of switching on ops.
#pragma once
#include <span>
#include <string_view>

#include "ir/ir.h"

namespace sdfc::ir {

// A run of `width` consecutive params (1, or 3 for a vector) named `name`.
struct ParamField {
  const char* name;
  int width = 1;
  bool positive = false;  // the verifier requires every component > 0
};

struct OpInfo {
  Op op;
  const char* name;  // IR text name; for primitives also the DSL keyword
  int operands;
  std::span<const ParamField> params;
};

const OpInfo& op_info(Op op);
std::span<const OpInfo> all_ops();

}  // namespace sdfc::ir
