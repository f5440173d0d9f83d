#include "render_comparison.h"

#include "image_output.h"
#include "interface.h"

namespace sdfc::accuracy {

namespace {

std::vector<std::array<std::uint8_t, 3>> srgb_of(const rt::Frame& shaded) {
  rt::Rgba8Image rgba = rt::to_rgba8(shaded, iface::kViewShaded);
  std::vector<std::array<std::uint8_t, 3>> out(rgba.pixels.size() / 4);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {rgba.pixels[4 * i], rgba.pixels[4 * i + 1], rgba.pixels[4 * i + 2]};
  return out;
}

}  // namespace

Image from_frames(const rt::Frame& shaded, const rt::Frame* normals) {
  Image image;
  image.width = shaded.width, image.height = shaded.height;
  const std::size_t pixels = shaded.pixels.size() / 4;
  image.depth.resize(pixels);
  for (std::size_t i = 0; i < pixels; ++i) image.depth[i] = shaded.pixels[4 * i + 3];
  if (normals && normals->pixels.size() == shaded.pixels.size()) {
    image.normal.resize(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
      const float* rgb = &normals->pixels[4 * i];  // 0.5 n + 0.5 (interface.h, kViewNormal)
      image.normal[i] = {2.0 * rgb[0] - 1, 2.0 * rgb[1] - 1, 2.0 * rgb[2] - 1};
    }
  }
  image.srgb = srgb_of(shaded);
  return image;
}

Image from_reference(const reference::ShadedImage& reference) {
  const reference::TraceImage& trace = reference.trace;
  Image image;
  image.width = trace.width, image.height = trace.height;
  image.depth = trace.depth;
  image.normal = trace.normal;
  rt::Frame frame;
  frame.width = trace.width, frame.height = trace.height;
  frame.pixels.resize(4 * trace.depth.size());
  for (std::size_t i = 0; i < trace.depth.size(); ++i) {
    const ir::Vec3& c = reference.color[i];
    frame.pixels[4 * i] = float(c.x), frame.pixels[4 * i + 1] = float(c.y), frame.pixels[4 * i + 2] = float(c.z);
    frame.pixels[4 * i + 3] = float(trace.depth[i]);
  }
  image.srgb = srgb_of(frame);
  return image;
}

}  // namespace sdfc::accuracy
