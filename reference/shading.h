// The shaded picture in double precision: the shading model of the generated
// shader (glsl_codegen.cpp's shade(): ambient × occlusion + Phong per light,
// hard or soft shadows) evaluated at the reference tracer's hits, normals
// and blended materials, with every shadow and occlusion march converged.
// The sweep's "image error" is against this.
#pragma once
#include <cstdint>
#include <vector>

#include "ir/ir.h"
#include "tracer.h"

namespace sdfc::reference {

struct ShadedImage {
  TraceImage trace;             // the primary rays
  std::vector<ir::Vec3> color;  // linear RGB per pixel, row-major; the background on a miss
  std::size_t shadow_exhausted = 0;
};

// `options`: the primary and shadow rays' step cap and epsilon (use
// TraceOptions::exact for a reference).
ShadedImage shade(const ir::Module& module, std::uint32_t width, std::uint32_t height, unsigned threads = 0,
                  TraceOptions options = TraceOptions::converged());

}  // namespace sdfc::reference
