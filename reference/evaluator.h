// Double-precision evaluation of the IR's signed distance, the reference the
// GPU's single-precision shader is checked against.
#pragma once
#include <cstdint>

#include "ir/ir.h"

namespace sdfc::reference {

struct Sample {
  double distance = 0;
  ir::Vec3 gradient;           // exact (automatic differentiation); a branch's at creases
  std::uint32_t material = 0;  // index into Module::materials, by the GPU's selection rules
  // The material as shaded: smooth operators blend it with the distances' weight.
  ir::Material blended;
};

// The scene (module.root) at world point p.
Sample evaluate(const ir::Module& module, ir::Vec3 p);

// Distance only: the same evaluation in plain doubles.
double distance(const ir::Module& module, ir::Vec3 p);

// The distance of the subtree at `node` alone (a union operand, for the
// compiler's grid build), in plain doubles. Its values must be constants: a
// live value is evaluated as its factor alone.
double distance_of(const ir::Module& module, ir::NodeId node, ir::Vec3 p);

}  // namespace sdfc::reference
