#include "plot.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <fmt/format.h>

#include "image_output.h"

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#endif
#include <stb/stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace sdfc::bench {
namespace {

struct Color {
  std::uint8_t r, g, b;
};

constexpr Color kBlack{0, 0, 0};
constexpr Color kAxis{60, 60, 60};
constexpr Color kGrid{225, 225, 225};
constexpr Color kSeriesColors[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}, {148, 103, 189}};

// stb_easy_font has glyphs for ' '..'~' only.
std::string printable(std::string s) {
  for (char& c : s)
    if (c < 32 || c > 126) c = '?';
  return s;
}

class Canvas {
 public:
  Canvas(int width, int height) : image_{static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height), {}} {
    image_.pixels.assign(std::size_t(width) * height * 4, 255);
  }
  int width() const { return static_cast<int>(image_.width); }
  int height() const { return static_cast<int>(image_.height); }
  const rt::Rgba8Image& image() const { return image_; }

  // Blends `color` over the pixel with `coverage` in [0, 1].
  void blend(int x, int y, Color color, double coverage) {
    if (x < 0 || y < 0 || x >= width() || y >= height() || coverage <= 0) return;
    const double a = std::min(coverage, 1.0);
    std::uint8_t* p = &image_.pixels[(std::size_t(y) * image_.width + x) * 4];
    p[0] = static_cast<std::uint8_t>(std::lround(p[0] + (color.r - p[0]) * a));
    p[1] = static_cast<std::uint8_t>(std::lround(p[1] + (color.g - p[1]) * a));
    p[2] = static_cast<std::uint8_t>(std::lround(p[2] + (color.b - p[2]) * a));
  }

  void fill(int x0, int y0, int x1, int y1, Color color) {  // [x0, x1) x [y0, y1)
    for (int y = std::max(y0, 0); y < std::min(y1, height()); ++y)
      for (int x = std::max(x0, 0); x < std::min(x1, width()); ++x) blend(x, y, color, 1);
  }

  // Anti-aliased segment of the given width (coverage from the distance of
  // each pixel centre to the segment).
  void line(double ax, double ay, double bx, double by, double line_width, Color color) {
    const double r = line_width / 2;
    const int x0 = static_cast<int>(std::floor(std::min(ax, bx) - r - 1));
    const int x1 = static_cast<int>(std::ceil(std::max(ax, bx) + r + 1));
    const int y0 = static_cast<int>(std::floor(std::min(ay, by) - r - 1));
    const int y1 = static_cast<int>(std::ceil(std::max(ay, by) + r + 1));
    const double dx = bx - ax, dy = by - ay, length2 = dx * dx + dy * dy;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5 - ax, py = y + 0.5 - ay;
        const double t = length2 > 0 ? std::clamp((px * dx + py * dy) / length2, 0.0, 1.0) : 0.0;
        const double distance = std::hypot(px - t * dx, py - t * dy);
        blend(x, y, color, r + 0.5 - distance);
      }
  }

  void disc(double cx, double cy, double radius, Color color) { line(cx, cy, cx, cy, 2 * radius, color); }

  // Text with its top-left corner at (x, y), glyphs scaled by `scale`;
  // `vertical` turns it 90 degrees to read bottom to top, (x, y) then being
  // its bottom-left corner.
  void text(int x, int y, const std::string& s, int scale, Color color, bool vertical = false) {
    std::vector<char> buffer(s.size() * 1200 + 1000);  // stb_easy_font: up to ~18 quads of 64 bytes per glyph
    std::string copy = printable(s);
    const int quads = stb_easy_font_print(0, 0, copy.data(), nullptr, buffer.data(), static_cast<int>(buffer.size()));
    const auto* vertices = reinterpret_cast<const float*>(buffer.data());  // x, y, z, colour: 16 bytes each
    for (int q = 0; q < quads; ++q) {
      const float* v = vertices + q * 16;
      const int u0 = static_cast<int>(v[0]) * scale, v0 = static_cast<int>(v[1]) * scale;
      const int u1 = static_cast<int>(v[8]) * scale, v1 = static_cast<int>(v[9]) * scale;
      if (vertical) fill(x + v0, y - u1, x + v1, y - u0, color);
      else fill(x + u0, y + v0, x + u1, y + v1, color);
    }
  }

  static int text_width(const std::string& s, int scale) {
    std::string copy = printable(s);
    return stb_easy_font_width(copy.data()) * scale;
  }
  static int text_height(int scale) { return 7 * scale; }

 private:
  rt::Rgba8Image image_;
};

std::string tick_label(double value) { return fmt::format("{:g}", value); }

struct Range {
  double lo = 0, hi = 0;  // in log units
};

// Log range of the values, padded; a default when there are none.
// Log range of the values, padded by `pad` of its span on each side and at
// least `min_span` wide; `fallback` when there are none.
Range log_range(const std::vector<double>& values, double (*log_fn)(double), double pad, double min_span,
                Range fallback) {
  if (values.empty()) return fallback;
  const auto [mn, mx] = std::ranges::minmax(values);
  Range r{log_fn(mn), log_fn(mx)};
  const double span = r.hi - r.lo;
  r.lo -= pad * span;
  r.hi += pad * span;
  if (r.hi - r.lo < min_span) {
    const double centre = (r.lo + r.hi) / 2;
    r.lo = centre - min_span / 2;
    r.hi = centre + min_span / 2;
  }
  return r;
}

// Ticks m x 10^k inside a log10 range: the sparsest of the mantissa sets
// {1}, {1, 2, 5}, {1..9} that gives at least three, else the densest.
std::vector<double> log10_ticks(Range r) {
  const std::vector<std::vector<double>> mantissa_sets = {{1}, {1, 2, 5}, {1, 2, 3, 4, 5, 6, 7, 8, 9}};
  std::vector<double> ticks;
  for (const std::vector<double>& mantissas : mantissa_sets) {
    ticks.clear();
    for (int k = static_cast<int>(std::floor(r.lo)) - 1; k <= static_cast<int>(std::ceil(r.hi)); ++k)
      for (const double m : mantissas) {
        const double value = m * std::pow(10.0, k);
        const double l = std::log10(value);
        if (l >= r.lo && l <= r.hi) ticks.push_back(value);
      }
    if (ticks.size() >= 3) break;
  }
  return ticks;
}

void draw_panel(Canvas& canvas, int left, int top, int width, int height, const PlotPanel& panel,
                const PlotSpec& spec, Range xr, Range yr, const std::vector<double>& data_xs) {
  constexpr int kMarginLeft = 88, kMarginRight = 24, kMarginTop = 40, kMarginBottom = 64;
  const int px0 = left + kMarginLeft, px1 = left + width - kMarginRight;
  const int py0 = top + kMarginTop, py1 = top + height - kMarginBottom;
  auto sx = [&](double x) { return px0 + (std::log2(x) - xr.lo) / (xr.hi - xr.lo) * (px1 - px0); };
  auto sy = [&](double y) { return py1 - (std::log10(y) - yr.lo) / (yr.hi - yr.lo) * (py1 - py0); };

  canvas.text(left + (width - Canvas::text_width(panel.title, 2)) / 2, top + 12, panel.title, 2, kBlack);

  // Grid lines and ticks.
  const std::vector<double> yticks = log10_ticks(yr);
  for (const double y : yticks) {
    const int yy = static_cast<int>(std::lround(sy(y)));
    canvas.fill(px0, yy, px1, yy + 1, kGrid);
    canvas.fill(px0 - 6, yy, px0, yy + 1, kAxis);
    const std::string label = tick_label(y);
    canvas.text(px0 - 10 - Canvas::text_width(label, 2), yy - Canvas::text_height(2) / 2, label, 2, kAxis);
  }
  // x ticks at the data's own x values when there are few of them, else at powers of two.
  std::vector<double> xticks = data_xs;
  if (xticks.empty() || xticks.size() > 10) {
    xticks.clear();
    for (int k = static_cast<int>(std::ceil(xr.lo)); k <= static_cast<int>(std::floor(xr.hi)); ++k)
      xticks.push_back(std::pow(2.0, k));
  }
  const int label_every = xticks.size() > 8 ? 2 : 1;
  for (std::size_t i = 0; i < xticks.size(); ++i) {
    const int xx = static_cast<int>(std::lround(sx(xticks[i])));
    canvas.fill(xx, py0, xx + 1, py1, kGrid);
    canvas.fill(xx, py1, xx + 1, py1 + 6, kAxis);
    if (i % label_every != 0) continue;
    const std::string label = tick_label(xticks[i]);
    canvas.text(xx - Canvas::text_width(label, 2) / 2, py1 + 12, label, 2, kAxis);
  }
  // Axes box.
  canvas.fill(px0, py0, px1 + 1, py0 + 1, kAxis);
  canvas.fill(px0, py1, px1 + 1, py1 + 1, kAxis);
  canvas.fill(px0, py0, px0 + 1, py1 + 1, kAxis);
  canvas.fill(px1, py0, px1 + 1, py1 + 1, kAxis);
  // Axis labels.
  canvas.text(px0 + (px1 - px0 - Canvas::text_width(spec.x_label, 2)) / 2, py1 + 38, spec.x_label, 2, kBlack);
  canvas.text(left + 10, py0 + (py1 - py0 + Canvas::text_width(spec.y_label, 2)) / 2, spec.y_label, 2, kBlack,
              true);

  // Series, then the legend over them.
  for (std::size_t s = 0; s < panel.series.size(); ++s) {
    const Color color = kSeriesColors[s % std::size(kSeriesColors)];
    std::vector<std::pair<double, double>> points;
    for (const auto& p : panel.series[s].points)
      if (std::isfinite(p.first) && std::isfinite(p.second) && p.first > 0 && p.second > 0) points.push_back(p);
    std::ranges::sort(points);
    for (std::size_t i = 1; i < points.size(); ++i)
      canvas.line(sx(points[i - 1].first), sy(points[i - 1].second), sx(points[i].first), sy(points[i].second), 2.5,
                  color);
    for (const auto& p : points) canvas.disc(sx(p.first), sy(p.second), 4.5, color);
  }
  int legend_y = py0 + 12;
  for (std::size_t s = 0; s < panel.series.size(); ++s) {
    const Color color = kSeriesColors[s % std::size(kSeriesColors)];
    canvas.line(px0 + 14, legend_y + 6, px0 + 44, legend_y + 6, 2.5, color);
    canvas.disc(px0 + 29, legend_y + 6, 4.5, color);
    canvas.text(px0 + 52, legend_y, panel.series[s].name, 2, kBlack);
    legend_y += 22;
  }
}

}  // namespace

std::string write_plot(const std::filesystem::path& path, const PlotSpec& spec) {
  constexpr int kPanelWidth = 640, kPanelHeight = 460, kTitleHeight = 64;
  const int panels = std::max<int>(1, static_cast<int>(spec.panels.size()));
  const int width = std::max({kPanelWidth * panels, Canvas::text_width(spec.title, 2) + 40,
                              Canvas::text_width(spec.subtitle, 1) + 40});
  Canvas canvas(width, kPanelHeight + kTitleHeight);
  canvas.text((canvas.width() - Canvas::text_width(spec.title, 2)) / 2, 12, spec.title, 2, kBlack);
  canvas.text((canvas.width() - Canvas::text_width(spec.subtitle, 1)) / 2, 38, spec.subtitle, 1, kAxis);

  // One x range for all panels (same scenes); a y range per panel (times grow with the resolution).
  std::vector<double> xs;
  for (const PlotPanel& panel : spec.panels)
    for (const PlotSeries& series : panel.series)
      for (const auto& [x, y] : series.points)
        if (std::isfinite(x) && x > 0 && std::isfinite(y) && y > 0) xs.push_back(x);
  const Range xr = log_range(xs, [](double v) { return std::log2(v); }, 0.08, 2, {3, 11});
  std::ranges::sort(xs);
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());  // not ranges::unique: clang 14's libstdc++ 12 ranges break
  for (int i = 0; i < static_cast<int>(spec.panels.size()); ++i) {
    std::vector<double> ys;
    for (const PlotSeries& series : spec.panels[i].series)
      for (const auto& [x, y] : series.points)
        if (std::isfinite(x) && x > 0 && std::isfinite(y) && y > 0) ys.push_back(y);
    const Range yr = log_range(ys, [](double v) { return std::log10(v); }, 0.12, 0.5, {-1, 2});
    const int left = (canvas.width() - kPanelWidth * panels) / 2 + i * kPanelWidth;
    draw_panel(canvas, left, kTitleHeight, kPanelWidth, kPanelHeight, spec.panels[i], spec, xr, yr, xs);
  }
  return rt::write_png(path, canvas.image());
}

}  // namespace sdfc::bench
