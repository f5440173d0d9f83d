// An object's modifiers: how it blends into the shape before it, and the
// alterations, distortions and repetition applied to it (with its children).
#pragma once
#include <vector>

#include "diag/diagnostics.h"
#include "ir/ir.h"
#include "lower/property_reader.h"

namespace sdfc {

struct Blend {
  enum class Kind { None, Smooth, Chamfer, Stairs, Columns, Groove, Tongue } kind = Kind::None;
  Scalar radius;      // smooth: may be live (> 0 over its range); the others: a constant (groove, tongue: the depth, height)
  double steps = 0;   // stairs and columns: how many
  double width = 0;   // groove and tongue: the full width
  Span span;
};

// The blend's DSL name, for messages.
const char* blend_name(Blend::Kind kind);

// A unary IR node waiting for its operand, and where it was written.
struct Modifier {
  ir::Node node;
  Span span;
};

struct Modifiers {
  Blend blend;
  std::vector<Modifier> wrap;    // innermost first, inside the object's transform
  std::vector<Modifier> around;  // outside it, in the parent's frame: repeat_polar
};

// Reads blend, elongate, round, onion, bend, twist, displace, repeat,
// repeat_count, mirror and repeat_polar. Reports bad values through the reader.
Modifiers read_modifiers(PropertyReader& reader, Diagnostics& diagnostics);

// A property every object has (its transform, material, blend and the
// modifiers above), which a shape's argument therefore cannot be named.
bool is_object_property(std::string_view name);

// Wraps `shape` in the modifiers that act in the object's own frame, innermost first.
ir::NodeId apply_modifiers(ir::Module& module, ir::NodeId shape, const Modifiers& modifiers);
// Wraps the placed object in those that act in its parent's frame.
ir::NodeId apply_surrounding_modifiers(ir::Module& module, ir::NodeId placed, const Modifiers& modifiers);

}  // namespace sdfc
