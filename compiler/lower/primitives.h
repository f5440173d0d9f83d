// DSL properties → IR parameters for each primitive.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ir/ir.h"
#include "lower/property_reader.h"

namespace sdfc {

// Keywords of every primitive, in catalogue order.
const std::vector<std::string>& primitive_keywords();

// Reads the primitive's own properties into `node` (op and params); nullopt
// when `keyword` is not a primitive. Reports bad values through the reader.
std::optional<ir::Op> lower_primitive(std::string_view keyword, PropertyReader& reader, ir::Node& node);

}  // namespace sdfc
