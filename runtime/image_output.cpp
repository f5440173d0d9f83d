#include "image_output.h"

#include "output_file.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#define STB_IMAGE_WRITE_IMPLEMENTATION  // the single definition in the program
#include <stb/stb_image_write.h>

#include "interface.h"

namespace sdfc::rt {
namespace {

constexpr float kFarthestHitBrightness = 0.15f;  // keeps far hits distinguishable from misses

// NaN maps to 0 as well: !(x > 0) is true for it.
std::uint8_t to_unorm8(float unit) {
  const float clamped = unit > 0.0f ? std::min(unit, 1.0f) : 0.0f;
  return static_cast<std::uint8_t>(std::lround(clamped * 255.0f));
}

float srgb_encode(float linear) {
  const float c = linear > 0.0f ? std::min(linear, 1.0f) : 0.0f;
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

bool is_hit(float t) { return std::isfinite(t) && t >= 0.0f; }  // misses store t = -1

// to_unorm8(srgb_encode(linear)) without a pow per channel (the viewer
// converts every frame): the 255 linear values at which the rounded byte
// steps up, found once by bisecting the same formula, then a binary search.
// Equal to the formula wherever it is monotonic, i.e. everywhere.
std::uint8_t srgb8(float linear) {
  static const std::array<float, 255> steps = [] {
    std::array<float, 255> t{};
    for (int k = 0; k < 255; ++k) {
      // The smallest float whose byte is above k.
      float lo = 0.0f, hi = 1.0f;
      while (std::nextafter(lo, 1.0f) < hi) {
        const float mid = lo + (hi - lo) / 2;
        (to_unorm8(srgb_encode(mid)) > k ? hi : lo) = mid;
      }
      t[k] = hi;
    }
    return t;
  }();
  if (!(linear > 0.0f)) return 0;  // NaN too
  return static_cast<std::uint8_t>(std::upper_bound(steps.begin(), steps.end(), linear) - steps.begin());
}

}  // namespace

namespace {
// Indexed by iface::kView*.
constexpr std::string_view kViewNames[] = {"shaded", "distance", "exhausted", "normal", "steps", "evaluations"};
static_assert(std::size(kViewNames) == iface::kViewCount);
}  // namespace

namespace {
std::optional<std::uint32_t> parse_positive(std::string_view text) {
  std::uint32_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value == 0) return std::nullopt;
  return value;
}
}  // namespace

std::optional<ImageSize> parse_image_size(std::string_view text) {
  const auto x = text.find('x');
  if (x == std::string_view::npos) return std::nullopt;
  const auto width = parse_positive(text.substr(0, x));
  const auto height = parse_positive(text.substr(x + 1));
  if (!width || !height) return std::nullopt;
  return ImageSize{*width, *height};
}

std::optional<std::uint32_t> parse_view_mode(std::string_view name) {
  for (std::uint32_t i = 0; i < iface::kViewCount; ++i)
    if (kViewNames[i] == name) return i;
  return std::nullopt;
}

std::string_view view_mode_name(std::uint32_t view_mode) {
  return view_mode < iface::kViewCount ? kViewNames[view_mode] : std::string_view("unknown");
}

bool is_heat_view(std::uint32_t view_mode) {
  return view_mode == iface::kViewSteps || view_mode == iface::kViewEvaluations;
}

HeatScale heat_scale(const Frame& frame) {
  HeatScale scale;
  const std::size_t count = frame.pixels.size() / 4;
  for (std::size_t i = 0; i < count; ++i) {
    const float v = frame.pixels[i * 4];
    if (!std::isfinite(v)) continue;
    scale.max = std::max(scale.max, double(v));
    scale.mean += v;
  }
  if (count > 0) scale.mean /= double(count);
  return scale;
}

std::array<std::uint8_t, 3> heat_colour(float unit) {
  // sRGB stops, evenly spaced; linear between them.
  static constexpr float kStops[][3] = {
      {0, 0, 0}, {80, 18, 123}, {200, 40, 60}, {245, 125, 20}, {250, 220, 40}, {255, 255, 255}};
  constexpr int kLast = int(std::size(kStops)) - 1;
  const float at = (unit > 0.0f ? std::min(unit, 1.0f) : 0.0f) * kLast;
  const int i = std::min(int(at), kLast - 1);
  const float f = at - float(i);
  std::array<std::uint8_t, 3> rgb{};
  for (int c = 0; c < 3; ++c)
    rgb[c] = static_cast<std::uint8_t>(std::lround(kStops[i][c] + (kStops[i + 1][c] - kStops[i][c]) * f));
  return rgb;
}

Rgba8Image to_rgba8(const Frame& frame, std::uint32_t view_mode) {
  if (view_mode >= iface::kViewCount) throw std::invalid_argument(fmt::format("unknown view mode {}", view_mode));
  const std::size_t count = std::size_t{frame.width} * frame.height;
  if (frame.pixels.size() != count * 4)
    throw std::invalid_argument(fmt::format("{}x{} frame holds {} floats, expected {}", frame.width,
                                            frame.height, frame.pixels.size(), count * 4));
  Rgba8Image image{frame.width, frame.height, std::vector<std::uint8_t>(count * 4)};

  float t_min = std::numeric_limits<float>::max();
  float t_max = std::numeric_limits<float>::lowest();
  for (std::size_t i = 0; i < count; ++i) {
    const float t = frame.pixels[i * 4 + 3];
    if (is_hit(t)) {
      t_min = std::min(t_min, t);
      t_max = std::max(t_max, t);
    }
  }
  const float t_range = t_max - t_min;
  const float heat_max = is_heat_view(view_mode) ? float(heat_scale(frame).max) : 0.0f;

  for (std::size_t i = 0; i < count; ++i) {
    const float* in = &frame.pixels[i * 4];
    std::uint8_t* out = &image.pixels[i * 4];
    if (is_heat_view(view_mode)) {
      const auto rgb = heat_colour(heat_max > 0.0f ? in[0] / heat_max : 0.0f);
      std::copy(rgb.begin(), rgb.end(), out);
    } else if (view_mode == iface::kViewNormal) {
      for (int c = 0; c < 3; ++c) out[c] = to_unorm8(in[c]);  // an encoded vector, not a colour
    } else if (view_mode == iface::kViewShaded || view_mode == iface::kViewExhausted) {
      for (int c = 0; c < 3; ++c) out[c] = srgb8(in[c]);
    } else {
      float brightness = 0.0f;
      if (is_hit(in[3])) {
        const float along = t_range > 0.0f ? (in[3] - t_min) / t_range : 0.0f;  // 0 nearest .. 1 farthest
        brightness = 1.0f + (kFarthestHitBrightness - 1.0f) * along;
      }
      out[0] = out[1] = out[2] = to_unorm8(brightness);
    }
    out[3] = 255;
  }
  return image;
}

std::string write_png(const std::filesystem::path& path, const Rgba8Image& image) {
  if (image.width == 0 || image.height == 0 ||
      image.pixels.size() != std::size_t{image.width} * image.height * 4)
    return fmt::format("cannot write '{}': malformed {}x{} image", path.string(), image.width, image.height);
  // Encoded in memory, then written as every output is (io/output_file.h).
  std::vector<char> png;
  const int width = static_cast<int>(image.width);
  auto append = [](void* context, void* data, int size) {
    auto* bytes = static_cast<const char*>(data);
    static_cast<std::vector<char>*>(context)->insert(static_cast<std::vector<char>*>(context)->end(), bytes, bytes + size);
  };
  if (stbi_write_png_to_func(append, &png, width, static_cast<int>(image.height), 4, image.pixels.data(), width * 4) == 0)
    return fmt::format("cannot write '{}': PNG encoding failed", path.string());
  return write_file_atomically(path, png);
}

std::size_t count_non_finite(const Frame& frame) {
  return static_cast<std::size_t>(
      std::ranges::count_if(frame.pixels, [](float v) { return !std::isfinite(v); }));
}

}  // namespace sdfc::rt
