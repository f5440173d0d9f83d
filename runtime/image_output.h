// Turning a rendered Frame into something to look at: 8-bit RGBA pixels and a
// PNG file, plus a check for non-finite values in the raw output.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>
#include <string>
#include <vector>

#include "renderer.h"

namespace sdfc::rt {

// "shaded" | "distance" | "exhausted" | "normal" | "steps" | "evaluations"
// (--view of sdfr and sdfview) as an iface::kView*; nullopt otherwise.
std::optional<std::uint32_t> parse_view_mode(std::string_view name);
// The name of an iface::kView* (the inverse of parse_view_mode).
std::string_view view_mode_name(std::uint32_t view_mode);
inline constexpr std::string_view kViewModeNames = "shaded, distance, exhausted, normal, steps or evaluations";

struct ImageSize {
  std::uint32_t width;
  std::uint32_t height;
};
// "WxH" with both positive, e.g. "640x480" (--size of sdfr and sdfview).
std::optional<ImageSize> parse_image_size(std::string_view text);

struct Rgba8Image {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> pixels;  // 4 bytes per pixel, row-major, top row first
};

// `view_mode` is the one the frame was rendered with (an iface::kView*);
// throws std::invalid_argument for any other value or when pixels does not
// hold width * height * 4 floats.
//  - shaded, exhausted: linear rgb, clamped to [0,1], sRGB-encoded;
//  - distance: grey by march distance t, normalized over the frame's hits
//    (nearest hit 1.0, farthest 0.15, linear in t); misses black;
//  - normal: rgb as it is (0.5 n + 0.5);
//  - steps, evaluations: the count in r through heat_colour(), 0 .. the
//    frame's largest count (HeatScale).
// Alpha is always 255.
Rgba8Image to_rgba8(const Frame& frame, std::uint32_t view_mode);

// What a heat-map view's colours mean: its counts run from 0 to `max`
// (the frame's largest), `mean` over all pixels.
struct HeatScale {
  double max = 0;
  double mean = 0;
};
bool is_heat_view(std::uint32_t view_mode);
HeatScale heat_scale(const Frame& frame);
// The heat ramp at `unit` in [0, 1] (black, purple, red, orange, yellow,
// white), as 8-bit sRGB: for the pixels and for a colour bar beside them.
std::array<std::uint8_t, 3> heat_colour(float unit);

// Writes `path` + ".tmp" and renames it over `path`, so a crash or a failed
// write never leaves a half-written PNG behind. Returns "" on success, else a
// message (and no file is left at either name).
std::string write_png(const std::filesystem::path& path, const Rgba8Image& image);

// How many of the frame's floats are NaN or infinite (0 for a sound shader).
std::size_t count_non_finite(const Frame& frame);

}  // namespace sdfc::rt
