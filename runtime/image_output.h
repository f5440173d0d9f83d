// Turning a rendered Frame into something to look at: 8-bit RGBA pixels and a
// PNG file, plus a check for non-finite values in the raw output.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "renderer.h"

namespace sdfc::rt {

struct Rgba8Image {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> pixels;  // 4 bytes per pixel, row-major, top row first
};

// `view_mode` is the one the frame was rendered with (iface::kViewShaded or
// iface::kViewDistance); throws std::invalid_argument for any other value
// or when pixels does not hold width * height * 4 floats.
//  - shaded: linear rgb, clamped to [0,1], sRGB-encoded;
//  - distance: grey by march distance t, normalized over the frame's hits
//    (nearest hit 1.0, farthest 0.15, linear in t); misses black.
// Alpha is always 255.
Rgba8Image to_rgba8(const Frame& frame, std::uint32_t view_mode);

// Writes `path` + ".tmp" and renames it over `path`, so a crash or a failed
// write never leaves a half-written PNG behind. Returns "" on success, else a
// message (and no file is left at either name).
std::string write_png(const std::filesystem::path& path, const Rgba8Image& image);

// How many of the frame's floats are NaN or infinite (0 for a sound shader).
std::size_t count_non_finite(const Frame& frame);

}  // namespace sdfc::rt
