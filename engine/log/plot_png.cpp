#include "engine/log/plot_png.hpp"

// the one translation unit of pushsim_engine that compiles stb_image_write
#define STB_IMAGE_WRITE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb/stb_easy_font.h>
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "engine/log/atomic_file.hpp"

namespace pushsim::engine {
namespace {

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kText{20, 20, 20};
constexpr Rgb kAxis{40, 40, 40};
constexpr Rgb kGrid{226, 226, 226};

// stb_easy_font glyphs: capitals are 7 units tall, descenders reach 9
constexpr int kCapHeight = 7;
constexpr int kLabelScale = 2;  // axis and tick labels: 14 px capitals
constexpr int kTitleScale = 3;  // figure titles: 21 px capitals

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

// ---------------------------------------------------------------- pixels

class Canvas {
 public:
  explicit Canvas(PlotImage& image) : img_(image) {}

  void set(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= img_.width || y >= img_.height) return;
    std::uint8_t* p = img_.rgb.data() + (static_cast<std::size_t>(y) * img_.width + x) * 3;
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }

  // fills columns [x0, x1) and rows [y0, y1)
  void fillRect(int x0, int y0, int x1, int y1, Rgb c) {
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, img_.width);
    y1 = std::min(y1, img_.height);
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) set(x, y, c);
    }
  }

  // one-pixel outline of the box with corners (x0, y0) and (x1, y1), inclusive
  void frame(int x0, int y0, int x1, int y1, Rgb c) {
    fillRect(x0, y0, x1 + 1, y0 + 1, c);
    fillRect(x0, y1, x1 + 1, y1 + 1, c);
    fillRect(x0, y0, x0 + 1, y1 + 1, c);
    fillRect(x1, y0, x1 + 1, y1 + 1, c);
  }

  // a segment of `width` px, drawn only inside the clip box (inclusive bounds)
  void segment(double x0, double y0, double x1, double y1, Rgb c, int width,
               const PlotArea& clip) {
    // Liang-Barsky: cut the segment to the clip box first, so that points far outside a
    // fixed range cost nothing
    const double lo_x = clip.left, hi_x = clip.right, lo_y = clip.top, hi_y = clip.bottom;
    const double dx = x1 - x0, dy = y1 - y0;
    double t0 = 0.0, t1 = 1.0;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {x0 - lo_x, hi_x - x0, y0 - lo_y, hi_y - y0};
    for (int k = 0; k < 4; ++k) {
      if (p[k] == 0.0) {
        if (q[k] < 0.0) return;
        continue;
      }
      const double t = q[k] / p[k];
      if (p[k] < 0.0) {
        t0 = std::max(t0, t);
      } else {
        t1 = std::min(t1, t);
      }
      if (t0 > t1) return;
    }
    const double ax = x0 + t0 * dx, ay = y0 + t0 * dy;
    const double bx = x0 + t1 * dx, by = y0 + t1 * dy;
    const int steps = static_cast<int>(std::ceil(std::max(std::abs(bx - ax), std::abs(by - ay))));
    const int lo = -(width - 1) / 2, hi = width / 2;
    for (int s = 0; s <= steps; ++s) {
      const double t = steps == 0 ? 0.0 : static_cast<double>(s) / steps;
      const int cx = static_cast<int>(std::lround(ax + t * (bx - ax)));
      const int cy = static_cast<int>(std::lround(ay + t * (by - ay)));
      for (int oy = lo; oy <= hi; ++oy) {
        for (int ox = lo; ox <= hi; ++ox) {
          const int x = cx + ox, y = cy + oy;
          if (x >= clip.left && x <= clip.right && y >= clip.top && y <= clip.bottom) set(x, y, c);
        }
      }
    }
  }

 private:
  PlotImage& img_;
};

PlotImage blankImage(int width, int height) {
  PlotImage img;
  img.width = width;
  img.height = height;
  img.rgb.assign(static_cast<std::size_t>(width) * height * 3, 255);
  return img;
}

// ---------------------------------------------------------------- text

// stb_easy_font indexes its glyph table by (c - 32): only printable ASCII is safe
std::string printable(const std::string& s) {
  std::string out = s;
  for (char& c : out) {
    if (c < 32 || c > 126) c = '?';
  }
  return out;
}

int textWidth(const std::string& s, int scale) {
  if (s.empty()) return 0;
  std::string text = printable(s);
  // the font's advance leaves one unit of spacing after the last glyph
  return (stb_easy_font_width(text.data()) - 1) * scale;
}

enum class Align { Start, Center, End };

// Draws `s` with its box's anchor at (x, y): h aligns along the text, v across it (on the
// capital height). rotated: the text reads bottom to top, as a y-axis label does.
void drawText(Canvas& canvas, int x, int y, const std::string& s, Rgb color, int scale,
              Align h, Align v, bool rotated = false) {
  if (s.empty()) return;
  std::string text = printable(s);
  // 16-byte vertices, 4 per quad; the heaviest glyphs need about 10 quads
  std::vector<char> quads(text.size() * 1024 + 64);
  const int n = stb_easy_font_print(0.0f, 0.0f, text.data(), nullptr, quads.data(),
                                    static_cast<int>(quads.size()));
  const int w = textWidth(text, scale);
  const int ht = kCapHeight * scale;
  const int along = h == Align::Start ? 0 : h == Align::Center ? -w / 2 : -w;
  const int across = v == Align::Start ? 0 : v == Align::Center ? -ht / 2 : -ht;
  for (int q = 0; q < n; ++q) {
    float u0 = 1e9f, v0 = 1e9f, u1 = -1e9f, v1 = -1e9f;
    for (int k = 0; k < 4; ++k) {
      const float* vert = reinterpret_cast<const float*>(quads.data() + (q * 4 + k) * 16);
      u0 = std::min(u0, vert[0]);
      u1 = std::max(u1, vert[0]);
      v0 = std::min(v0, vert[1]);
      v1 = std::max(v1, vert[1]);
    }
    const int a0 = static_cast<int>(std::lround(u0 * scale)) + along;
    const int a1 = static_cast<int>(std::lround(u1 * scale)) + along;
    const int c0 = static_cast<int>(std::lround(v0 * scale)) + across;
    const int c1 = static_cast<int>(std::lround(v1 * scale)) + across;
    if (!rotated) {
      canvas.fillRect(x + a0, y + c0, x + a1, y + c1, color);
    } else {
      // along the text goes up the image, across it goes right
      canvas.fillRect(x + c0, y - a1, x + c1, y - a0, color);
    }
  }
}

// ---------------------------------------------------------------- axes

double niceStep(double range, int target) {
  const double raw = range / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  const double nice = r < 1.5 ? 1.0 : r < 3.0 ? 2.0 : r < 7.0 ? 5.0 : 10.0;
  return nice * mag;
}

struct Ticks {
  std::vector<double> values;
  std::vector<std::string> labels;
};

Ticks makeTicks(double lo, double hi, int target) {
  Ticks t;
  const double step = niceStep(hi - lo, target);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  const double first = std::ceil(lo / step - 1e-9);
  for (int k = 0;; ++k) {
    const double v = (first + k) * step;
    if (v > hi + 1e-9 * step || k > 1000) break;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < 0.5 * step * 1e-6 ? 0.0 : v);
    t.values.push_back(v);
    t.labels.emplace_back(buf);
  }
  return t;
}

// the largest scale, up to `scale`, at which `s` fits in `room` px (at least 1)
int fittingScale(const std::string& s, int scale, int room) {
  while (scale > 1 && textWidth(s, scale) > room) --scale;
  return scale;
}

int maxTextWidth(const std::vector<std::string>& labels, int scale) {
  int w = 0;
  for (const std::string& s : labels) w = std::max(w, textWidth(s, scale));
  return w;
}

// widens a degenerate range so that a constant series still gets an axis
std::pair<double, double> widen(double lo, double hi) {
  if (hi - lo > 1e-12 * std::max(1.0, std::max(std::abs(lo), std::abs(hi)))) return {lo, hi};
  const double d = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
  return {lo - d, hi + d};
}

void checkRange(const std::optional<std::pair<double, double>>& r, const std::string& where) {
  if (!r) return;
  if (!std::isfinite(r->first) || !std::isfinite(r->second) || !(r->first < r->second)) {
    fail(where + ": fixed range [" + std::to_string(r->first) + ", " + std::to_string(r->second) +
         "] must be finite with min < max");
  }
}

void validatePanel(const LinePlotDef& p, const std::string& where) {
  if (p.series.empty()) fail(where + ": has no series");
  for (std::size_t s = 0; s < p.series.size(); ++s) {
    const PlotSeries& ser = p.series[s];
    const std::string name = where + " series " + std::to_string(s) +
                             (ser.label.empty() ? "" : " '" + ser.label + "'");
    if (ser.x.empty()) fail(name + ": has no points");
    if (ser.x.size() != ser.y.size()) {
      fail(name + ": x has " + std::to_string(ser.x.size()) + " values but y has " +
           std::to_string(ser.y.size()));
    }
    for (std::size_t i = 0; i < ser.x.size(); ++i) {
      if (!std::isfinite(ser.x[i]) || !std::isfinite(ser.y[i])) {
        fail(name + ": point " + std::to_string(i) + " is not finite (x = " +
             std::to_string(ser.x[i]) + ", y = " + std::to_string(ser.y[i]) + ")");
      }
    }
    if (ser.line_width < 1 || ser.line_width > 9) {
      fail(name + ": line_width must be 1..9 px, got " + std::to_string(ser.line_width));
    }
  }
  checkRange(p.x_range, where + " x_range");
  checkRange(p.y_range, where + " y_range");
}

void drawPanel(Canvas& canvas, const LinePlotDef& p, int width, int top, int height,
               const std::string& where, PlotArea& area) {
  // data limits
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double x_lo = kInf, x_hi = -kInf, y_lo = kInf, y_hi = -kInf;
  for (const PlotSeries& s : p.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      x_lo = std::min(x_lo, s.x[i]);
      x_hi = std::max(x_hi, s.x[i]);
      y_lo = std::min(y_lo, s.y[i]);
      y_hi = std::max(y_hi, s.y[i]);
    }
  }
  std::tie(x_lo, x_hi) = p.x_range ? *p.x_range : widen(x_lo, x_hi);
  if (p.y_range) {
    std::tie(y_lo, y_hi) = *p.y_range;
  } else {
    std::tie(y_lo, y_hi) = widen(y_lo, y_hi);
    const double pad = 0.05 * (y_hi - y_lo);
    y_lo -= pad;
    y_hi += pad;
  }
  const Ticks xt = makeTicks(x_lo, x_hi, 8);
  const Ticks yt = makeTicks(y_lo, y_hi, 6);

  // margins from the text they must hold; the legend goes right of the axes, where it hides
  // no data
  const int label_h = kCapHeight * kLabelScale;
  std::vector<const PlotSeries*> listed;
  if (p.legend) {
    for (const PlotSeries& s : p.series) {
      if (!s.label.empty()) listed.push_back(&s);
    }
  }
  int text_w = 0;
  for (const PlotSeries* s : listed) text_w = std::max(text_w, textWidth(s->label, kLabelScale));
  const int row = label_h + 10, swatch = 28;
  const int box_w = listed.empty() ? 0 : 10 + swatch + 8 + text_w + 10;
  const int left = 12 + (p.y_label.empty() ? 0 : label_h + 12) + maxTextWidth(yt.labels, kLabelScale) + 10;
  const int right = width - 24 - (listed.empty() ? 0 : box_w + 14);
  const int plot_top = top + (p.title.empty() ? 12 : label_h + 20);
  const int plot_bottom = top + height - 1 - (10 + label_h + 10 + (p.x_label.empty() ? 0 : label_h + 12));
  if (right - left < 60 || plot_bottom - plot_top < 40) {
    fail(where + ": image too small for the plot (" + std::to_string(width) + " x " +
         std::to_string(height) + " px per panel)");
  }
  area = PlotArea{left, plot_top, right, plot_bottom, x_lo, x_hi, y_lo, y_hi};

  // grid, then data, then axes on top
  for (double v : xt.values) {
    const int x = static_cast<int>(std::lround(area.pixelX(v)));
    canvas.fillRect(x, plot_top + 1, x + 1, plot_bottom, kGrid);
  }
  for (double v : yt.values) {
    const int y = static_cast<int>(std::lround(area.pixelY(v)));
    canvas.fillRect(left + 1, y, right, y + 1, kGrid);
  }
  for (const PlotSeries& s : p.series) {
    if (s.x.size() == 1) {
      canvas.segment(area.pixelX(s.x[0]), area.pixelY(s.y[0]), area.pixelX(s.x[0]),
                     area.pixelY(s.y[0]), s.color, s.line_width + 2, area);
      continue;
    }
    for (std::size_t i = 1; i < s.x.size(); ++i) {
      canvas.segment(area.pixelX(s.x[i - 1]), area.pixelY(s.y[i - 1]), area.pixelX(s.x[i]),
                     area.pixelY(s.y[i]), s.color, s.line_width, area);
    }
  }
  canvas.frame(left, plot_top, right, plot_bottom, kAxis);
  for (std::size_t k = 0; k < xt.values.size(); ++k) {
    const int x = static_cast<int>(std::lround(area.pixelX(xt.values[k])));
    canvas.fillRect(x, plot_bottom, x + 1, plot_bottom + 6, kAxis);
    drawText(canvas, x, plot_bottom + 10, xt.labels[k], kText, kLabelScale, Align::Center, Align::Start);
  }
  for (std::size_t k = 0; k < yt.values.size(); ++k) {
    const int y = static_cast<int>(std::lround(area.pixelY(yt.values[k])));
    canvas.fillRect(left - 6, y, left, y + 1, kAxis);
    drawText(canvas, left - 10, y, yt.labels[k], kText, kLabelScale, Align::End, Align::Center);
  }
  drawText(canvas, width / 2, top + 8, p.title, kText, fittingScale(p.title, kLabelScale, width - 16),
           Align::Center, Align::Start);
  drawText(canvas, (left + right) / 2, plot_bottom + 10 + label_h + 12, p.x_label, kText,
           kLabelScale, Align::Center, Align::Start);
  drawText(canvas, 12, (plot_top + plot_bottom) / 2, p.y_label, kText, kLabelScale, Align::Center,
           Align::Start, true);

  // legend, right of the axes at their top
  if (listed.empty()) return;
  const int box_h = 8 + row * static_cast<int>(listed.size()) - 2;
  const int bx = right + 14, by = plot_top;
  canvas.fillRect(bx, by, bx + box_w, by + box_h, kWhite);
  canvas.frame(bx, by, bx + box_w, by + box_h, kAxis);
  for (std::size_t k = 0; k < listed.size(); ++k) {
    const int cy = by + 4 + row * static_cast<int>(k) + row / 2;
    const PlotArea box{bx + 1, by + 1, bx + box_w - 1, by + box_h - 1, 0, 1, 0, 1};
    canvas.segment(bx + 10, cy, bx + 10 + swatch, cy, listed[k]->color,
                   std::max(3, listed[k]->line_width), box);
    drawText(canvas, bx + 10 + swatch + 8, cy, listed[k]->label, kText, kLabelScale, Align::Start,
             Align::Center);
  }
}

// ---------------------------------------------------------------- colours

Rgb lerp(Rgb a, Rgb b, double t) {
  auto mix = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + t * (static_cast<double>(y) - x)));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

}  // namespace

Rgb PlotImage::pixel(int x, int y) const {
  const std::uint8_t* p = rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  return {p[0], p[1], p[2]};
}

double PlotArea::pixelX(double x) const {
  return left + (x - x_min) / (x_max - x_min) * (right - left);
}

double PlotArea::pixelY(double y) const {
  return bottom - (y - y_min) / (y_max - y_min) * (bottom - top);
}

FigureRender renderFigure(const FigureDef& def) {
  if (def.panels.empty()) fail("renderFigure: the figure has no panels");
  if (def.width < 200) fail("renderFigure: width must be >= 200 px, got " + std::to_string(def.width));
  for (std::size_t k = 0; k < def.panels.size(); ++k) {
    validatePanel(def.panels[k], "renderFigure: panel " + std::to_string(k) +
                                     (def.panels[k].title.empty() ? "" : " '" + def.panels[k].title + "'"));
  }
  const int title_h = def.title.empty() ? 0 : kCapHeight * kTitleScale + 24;
  const int n = static_cast<int>(def.panels.size());
  const int panel_h = (def.height - title_h) / n;
  if (panel_h < 150) {
    fail("renderFigure: height " + std::to_string(def.height) + " px leaves " +
         std::to_string(panel_h) + " px per panel, need >= 150");
  }
  FigureRender out;
  out.image = blankImage(def.width, def.height);
  out.panels.resize(def.panels.size());
  Canvas canvas(out.image);
  drawText(canvas, def.width / 2, 12, def.title, kText,
           fittingScale(def.title, kTitleScale, def.width - 16), Align::Center, Align::Start);
  for (int k = 0; k < n; ++k) {
    drawPanel(canvas, def.panels[k], def.width, title_h + k * panel_h, panel_h,
              "renderFigure: panel " + std::to_string(k), out.panels[k]);
  }
  return out;
}

Rgb colorMapRgb(ColorMap map, double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  if (map == ColorMap::Diverging) {
    // blue -> white -> red; red minus blue rises linearly with t
    if (t < 0.5) return lerp({0, 0, 255}, kWhite, 2.0 * t);
    return lerp(kWhite, {255, 0, 0}, 2.0 * t - 1.0);
  }
  // anchors chosen with rising luminance (0.2126 R + 0.7152 G + 0.0722 B), so the map
  // reads as brighter = larger even in grey scale
  static constexpr Rgb anchors[] = {{48, 18, 59}, {40, 90, 180}, {30, 160, 150}, {160, 210, 60},
                                    {250, 240, 90}};
  const double s = t * 4.0;
  const int k = std::min(3, static_cast<int>(s));
  return lerp(anchors[k], anchors[k + 1], s - k);
}

HeatmapRender renderHeatmap(const HeatmapDef& def) {
  const Eigen::Index rows = def.values.rows(), cols = def.values.cols();
  if (rows == 0 || cols == 0) {
    fail("renderHeatmap: the matrix is empty (" + std::to_string(rows) + " x " +
         std::to_string(cols) + ")");
  }
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j) {
      if (!std::isfinite(def.values(i, j))) {
        fail("renderHeatmap: entry (" + std::to_string(i) + ", " + std::to_string(j) +
             ") is not finite (" + std::to_string(def.values(i, j)) + ")");
      }
    }
  }
  auto checkGroups = [](const std::vector<HeatmapGroup>& groups, Eigen::Index n, const char* what) {
    if (groups.empty()) return;
    long total = 0;
    for (const HeatmapGroup& g : groups) {
      if (g.count <= 0) {
        fail(std::string("renderHeatmap: ") + what + " group '" + g.label +
             "' must have count > 0, got " + std::to_string(g.count));
      }
      total += g.count;
    }
    if (total != n) {
      fail(std::string("renderHeatmap: ") + what + " group counts add up to " +
           std::to_string(total) + ", the matrix has " + std::to_string(n));
    }
  };
  checkGroups(def.row_groups, rows, "row");
  checkGroups(def.col_groups, cols, "column");

  // value limits
  HeatmapRender out;
  if (def.color_map == ColorMap::Diverging) {
    double m = def.values.cwiseAbs().maxCoeff();
    if (m == 0.0) m = 1.0;
    out.value_min = -m;
    out.value_max = m;
  } else {
    std::tie(out.value_min, out.value_max) = widen(def.values.minCoeff(), def.values.maxCoeff());
  }
  const Ticks bar_ticks = makeTicks(out.value_min, out.value_max, 6);

  // layout from the text it holds
  const int label_h = kCapHeight * kLabelScale;
  std::vector<std::string> row_labels;
  for (const HeatmapGroup& g : def.row_groups) row_labels.push_back(g.label);
  const int title_h = def.title.empty() ? 12 : kCapHeight * kTitleScale + 28;
  const int left = 12 + (def.row_axis_label.empty() ? 0 : label_h + 14) +
                   maxTextWidth(row_labels, kLabelScale) + 12;
  const int bar_w = 24;
  const int right_margin = 24 + bar_w + 10 + maxTextWidth(bar_ticks.labels, kLabelScale) +
                           (def.colorbar_label.empty() ? 0 : label_h + 16) + 12;
  const int bottom_margin = (def.col_groups.empty() ? 0 : label_h + 12) +
                            (def.col_axis_label.empty() ? 0 : label_h + 14) + 14;
  const int avail_w = def.width - left - right_margin;
  const int avail_h = def.height - title_h - bottom_margin;
  const int cw = avail_w > 0 ? avail_w / static_cast<int>(cols) : 0;
  const int ch = avail_h > 0 ? avail_h / static_cast<int>(rows) : 0;
  if (cw < 1 || ch < 1) {
    fail("renderHeatmap: " + std::to_string(def.width) + " x " + std::to_string(def.height) +
         " px is too small for " + std::to_string(rows) + " x " + std::to_string(cols) + " cells");
  }
  out.left = left;
  out.top = title_h;
  out.cell_width = cw;
  out.cell_height = ch;
  const int mat_right = left + cw * static_cast<int>(cols);
  const int mat_bottom = title_h + ch * static_cast<int>(rows);

  out.image = blankImage(def.width, def.height);
  Canvas canvas(out.image);
  const double span = out.value_max - out.value_min;
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j) {
      const Rgb c = colorMapRgb(def.color_map, (def.values(i, j) - out.value_min) / span);
      const int x0 = left + static_cast<int>(j) * cw, y0 = title_h + static_cast<int>(i) * ch;
      canvas.fillRect(x0, y0, x0 + cw, y0 + ch, c);
    }
  }
  // group separators and labels
  int start = 0;
  for (std::size_t g = 0; g < def.col_groups.size(); ++g) {
    const int end = start + def.col_groups[g].count;
    if (g > 0) canvas.fillRect(left + start * cw - 1, title_h, left + start * cw + 1, mat_bottom, kAxis);
    drawText(canvas, left + (start + end) * cw / 2, mat_bottom + 12, def.col_groups[g].label, kText,
             kLabelScale, Align::Center, Align::Start);
    start = end;
  }
  start = 0;
  for (std::size_t g = 0; g < def.row_groups.size(); ++g) {
    const int end = start + def.row_groups[g].count;
    if (g > 0) canvas.fillRect(left, title_h + start * ch - 1, mat_right, title_h + start * ch + 1, kAxis);
    drawText(canvas, left - 12, title_h + (start + end) * ch / 2, def.row_groups[g].label, kText,
             kLabelScale, Align::End, Align::Center);
    start = end;
  }
  canvas.frame(left - 1, title_h - 1, mat_right, mat_bottom, kAxis);
  drawText(canvas, def.width / 2, 12, def.title, kText,
           fittingScale(def.title, kTitleScale, def.width - 16), Align::Center, Align::Start);
  drawText(canvas, 12, (title_h + mat_bottom) / 2, def.row_axis_label, kText, kLabelScale,
           Align::Center, Align::Start, true);
  drawText(canvas, (left + mat_right) / 2,
           mat_bottom + 14 + (def.col_groups.empty() ? 0 : label_h + 12), def.col_axis_label, kText,
           kLabelScale, Align::Center, Align::Start);

  // colour bar: value_max at the top
  const int bx = mat_right + 24;
  const int bar_h = mat_bottom - title_h;
  for (int y = 0; y < bar_h; ++y) {
    const double t = bar_h > 1 ? 1.0 - static_cast<double>(y) / (bar_h - 1) : 0.5;
    canvas.fillRect(bx, title_h + y, bx + bar_w, title_h + y + 1, colorMapRgb(def.color_map, t));
  }
  canvas.frame(bx - 1, title_h - 1, bx + bar_w, mat_bottom, kAxis);
  for (std::size_t k = 0; k < bar_ticks.values.size(); ++k) {
    const double t = (bar_ticks.values[k] - out.value_min) / span;
    const int y = mat_bottom - static_cast<int>(std::lround(t * (bar_h - 1))) - 1;
    canvas.fillRect(bx + bar_w, y, bx + bar_w + 5, y + 1, kAxis);
    drawText(canvas, bx + bar_w + 10, y, bar_ticks.labels[k], kText, kLabelScale, Align::Start,
             Align::Center);
  }
  drawText(canvas, def.width - 12 - label_h, (title_h + mat_bottom) / 2, def.colorbar_label, kText,
           kLabelScale, Align::Center, Align::Start, true);
  return out;
}

std::string encodePlotPng(const PlotImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    fail("encodePlotPng: image of " + std::to_string(image.width) + " x " +
         std::to_string(image.height) + " px has " + std::to_string(image.rgb.size()) + " bytes");
  }
  std::string bytes;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
  };
  if (stbi_write_png_to_func(append, &bytes, image.width, image.height, 3, image.rgb.data(),
                             image.width * 3) == 0) {
    throw std::runtime_error("encodePlotPng: stb_image_write failed");
  }
  return bytes;
}

void writePlotPng(const std::filesystem::path& path, const PlotImage& image) {
  writeFileAtomic(path, encodePlotPng(image));
}

}  // namespace pushsim::engine
