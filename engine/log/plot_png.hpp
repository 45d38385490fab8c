#pragma once
// A tiny raster plotter for reports and tests: line plots (several coloured series, axes
// with ticks and labels, a legend and a title, panels stacked in one figure) and heatmaps
// (a matrix as colours, with row/column group labels and a colour bar, in the style of the
// LQR gain matrices of thesis Fig. 4.2). No plotting library: pixels are drawn here, text
// comes from stb_easy_font and PNG encoding from stb_image_write.
//
// The renderers return the image and its geometry (where each plot area or cell lies), so
// that tests can check pixels, and callers can annotate the image further.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace pushsim::engine {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

/// An 8-bit RGB raster, row-major, top row first.
struct PlotImage {
  int width = 0;                  // [px]
  int height = 0;                 // [px]
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes

  /// The pixel at column x, row y from the top. @pre 0 <= x < width, 0 <= y < height
  Rgb pixel(int x, int y) const;
};

/// One line of a plot: points (x[i], y[i]) joined in order.
struct PlotSeries {
  std::string label;      // shown in the legend; empty: not listed
  std::vector<double> x;  // [unit of the x axis]
  std::vector<double> y;  // [unit of the y axis], same size as x
  Rgb color{31, 119, 180};
  int line_width = 2;     // [px], 1..9
};

/// One set of axes.
struct LinePlotDef {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;              // at least one
  std::optional<std::pair<double, double>> x_range;  // fixed limits; default: the data
  std::optional<std::pair<double, double>> y_range;  // fixed limits; default: data + 5 %
  bool legend = true;
};

/// Several line plots stacked top to bottom, sharing one image.
struct FigureDef {
  std::string title;
  int width = 1000;   // [px], >= 200
  int height = 700;   // [px], >= 150 per panel
  std::vector<LinePlotDef> panels;  // at least one
};

/// Where a plot's data lands in the image: the data rectangle [x_min, x_max] x
/// [y_min, y_max] fills the pixel box [left, right] x [top, bottom].
struct PlotArea {
  int left = 0, top = 0, right = 0, bottom = 0;  // [px]
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  double pixelX(double x) const;  // column of data x [px]
  double pixelY(double y) const;  // row of data y [px], larger y is higher up
};

struct FigureRender {
  PlotImage image;
  std::vector<PlotArea> panels;  // one per LinePlotDef, in order
};

/// Draws the figure.
/// @throws std::invalid_argument with a message naming the panel and series for: no
/// panels, a series without points, x and y of different sizes, a non-finite value, an
/// empty or inverted fixed range, or an image too small for its panels.
FigureRender renderFigure(const FigureDef& def);

enum class ColorMap {
  Diverging,   // blue (negative) - white (0) - red (positive), symmetric limits +-max|v|
  Sequential,  // dark purple - blue - green - yellow, limits [min, max], brightness rises
};

/// Colour of the normalised value t in [0, 1] (clamped) on the map.
Rgb colorMapRgb(ColorMap map, double t);

/// A run of consecutive rows or columns with one label (e.g. "left leg").
struct HeatmapGroup {
  std::string label;
  int count = 0;  // rows or columns in the group, > 0
};

struct HeatmapDef {
  std::string title;
  Eigen::MatrixXd values;                 // at least 1 x 1, finite
  std::vector<HeatmapGroup> row_groups;   // empty, or counts summing to values.rows()
  std::vector<HeatmapGroup> col_groups;   // empty, or counts summing to values.cols()
  std::string row_axis_label;             // e.g. "joint torques"
  std::string col_axis_label;             // e.g. "state"
  std::string colorbar_label;             // e.g. "gain"
  ColorMap color_map = ColorMap::Diverging;
  int width = 1000;   // [px]
  int height = 700;   // [px]
};

struct HeatmapRender {
  PlotImage image;
  int left = 0, top = 0;                 // top-left corner of cell (0, 0) [px]
  int cell_width = 0, cell_height = 0;   // [px]
  double value_min = 0.0, value_max = 0.0;  // values mapped to t = 0 and t = 1
};

/// Draws the heatmap. Cell (i, j) covers columns left + j cell_width ... and rows
/// top + i cell_height ... . Group boundaries get separator lines.
/// @throws std::invalid_argument naming the problem for: an empty matrix, a non-finite
/// entry (with its row and column), group counts that do not add up, or an image too small
/// for one pixel per cell.
HeatmapRender renderHeatmap(const HeatmapDef& def);

/// The image as PNG bytes. @throws std::invalid_argument for an inconsistent image,
/// std::runtime_error if encoding fails.
std::string encodePlotPng(const PlotImage& image);

/// Writes the image as a PNG atomically (temporary file, then rename).
/// @throws std::runtime_error naming the path if it cannot be written.
void writePlotPng(const std::filesystem::path& path, const PlotImage& image);

}  // namespace pushsim::engine
