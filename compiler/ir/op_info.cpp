#include "ir/op_info.h"

namespace sdfc::ir {

namespace {

constexpr bool table_in_enum_order() {
  for (std::size_t i = 0; i < std::size(kOps); ++i)
    if (static_cast<std::size_t>(kOps[i].op) != i) return false;
  return true;
}
static_assert(table_in_enum_order(), "kOps lists every Op once, in enum order");

constexpr bool fields_fit() {
  for (const OpInfo& info : kOps) {
    int width = 0;
    for (const ParamField& f : info.params) width += f.width;
    if (width > kMaxParams) return false;
  }
  return true;
}
static_assert(fields_fit(), "every op's fields fit Node::params");

}  // namespace

}  // namespace sdfc::ir
