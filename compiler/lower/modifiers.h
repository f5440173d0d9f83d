// An object's modifiers: how it blends into the shape before it, and the
// alterations, distortions and repetition applied to it (with its children).
#pragma once
#include <vector>

#include "diag/diagnostics.h"
#include "ir/ir.h"
#include "lower/property_reader.h"

namespace sdfc {

struct Blend {
  enum class Kind { None, Smooth, Chamfer, Stairs } kind = Kind::None;
  Scalar radius;      // smooth: may be live (k >= 0 over its range); chamfer, stairs: a constant
  double steps = 0;  // stairs only
  Span span;
};

// A unary IR node waiting for its operand, and where it was written.
struct Modifier {
  ir::Node node;
  Span span;
};

struct Modifiers {
  Blend blend;
  std::vector<Modifier> wrap;  // innermost first
};

// Reads blend, elongate, round, onion, bend, twist, displace, repeat,
// repeat_count and mirror. Reports bad values through the reader.
Modifiers read_modifiers(PropertyReader& reader, Diagnostics& diagnostics);

// A property every object has (its transform, material, blend and the
// modifiers above), which a shape's argument therefore cannot be named.
bool is_object_property(std::string_view name);

// Wraps `shape` in the modifiers, innermost first.
ir::NodeId apply_modifiers(ir::Module& module, ir::NodeId shape, const Modifiers& modifiers);

}  // namespace sdfc
