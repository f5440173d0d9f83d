// A minimal line-plot rasterizer: log-scale axes, ticks, grid lines, labels
// (stb_easy_font's built-in bitmap glyphs), one polyline with markers per
// series and a legend; several panels side by side in one PNG.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sdfc::bench {

struct PlotSeries {
  std::string name;
  std::vector<std::pair<double, double>> points;  // (x, y), both > 0; drawn in x order
};

struct PlotPanel {
  std::string title;
  std::vector<PlotSeries> series;
};

struct PlotSpec {
  std::string title;
  std::string subtitle;  // a second, smaller line under the title
  std::string x_label;  // x is on a log2 axis
  std::string y_label;  // y is on a log10 axis
  std::vector<PlotPanel> panels;
};

// Writes the PNG; returns "" on success, else a message. Points that are not
// positive and finite are skipped; a panel without any is drawn empty.
std::string write_plot(const std::filesystem::path& path, const PlotSpec& spec);

}  // namespace sdfc::bench
