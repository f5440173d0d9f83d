// From what the renderers produce to accuracy::Image: a GPU frame (its
// shaded view, and a normal-view frame for normals) and the CPU reference's
// shaded picture, both through the same 8-bit sRGB encoding (rt::to_rgba8).
#pragma once
#include "error_metrics.h"
#include "renderer.h"
#include "shading.h"

namespace sdfc::accuracy {

// `shaded`: a kViewShaded frame; `normals`: a kViewNormal frame of the same
// shader, or null for no normals.
Image from_frames(const rt::Frame& shaded, const rt::Frame* normals);

Image from_reference(const reference::ShadedImage& reference);

}  // namespace sdfc::accuracy
