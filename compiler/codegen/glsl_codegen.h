// Verified IR → one GLSL 450 compute shader specialized to the scene.
#pragma once
#include <string>
#include <vector>

#include "diag/source.h"
#include "codegen/scene_grid.h"
#include "codegen/scene_table.h"
#include "ir/ir.h"

namespace sdfc::codegen {

// What the shader's entry point does.
enum class Kernel {
  Render,      // sphere-trace and shade an image (march.glsl)
  FieldProbe,  // the distance, material and normal at given points (probe.glsl): no lights, no march
};

struct GlslOptions {
  const SourceSet* source = nullptr;  // for "line N" comments; optional
  bool instrument_evaluations = false; // count primitive evaluations (benchmarks)
  bool early_outs = false;             // bounding-sphere early-outs in unions (-O)
  TableWalk scene_tables = TableWalk::Preorder;  // with early_outs: large unions as a scene table
  GridChoice scene_grids = GridChoice::Auto;     // with scene tables: the largest unions as grids
  // The camera is known to be outside every solid (driver/view_checks.h):
  // the march then needs no code for rays that start inside or on a surface.
  bool camera_outside = false;
  // The shader takes the camera a viewer pushes (interface.h's live camera)
  // instead of the baked one. Off, the camera stays constants the compiler
  // folds into the march.
  bool live_camera = false;
  Kernel kernel = Kernel::Render;
};

struct GlslShader {
  std::string text;
  // Non-empty when large unions became a scene table (scene_table.h): the
  // contents of the storage buffer the shader reads at kSceneBinding.
  std::vector<float> scene_table;
  GridSummary grids;  // the grids' cells, lists, memory and build time, when there are grids
  // Non-empty when a setting could not be honoured as asked (a warning's text).
  std::string note;
  // Non-empty when the scene cannot be generated as asked (an error's text); the rest is then empty.
  std::string error;
};

// Throws std::logic_error when the module fails the verifier: back ends accept
// only verified IR.
GlslShader generate_shader(const ir::Module& module, const GlslOptions& options);
// generate_shader(...).text
std::string generate_glsl(const ir::Module& module, const GlslOptions& options);

}  // namespace sdfc::codegen
