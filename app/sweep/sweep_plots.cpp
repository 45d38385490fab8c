#include "app/sweep/sweep_plots.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "engine/log/csv_writer.hpp"

namespace pushsim::app {
namespace {

constexpr double kPi = 3.14159265358979323846;

const engine::Rgb kPalette[] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {255, 127, 14},
                                {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127}};

// the direction cell as an angle from +x towards +y [rad]
double directionAngle(const std::string& cell, const ResultsTable& t, std::size_t row) {
  if (const std::optional<double> deg = cellNumber(cell)) return *deg * kPi / 180.0;
  // "[x, y, z]"
  std::vector<double> v;
  std::string item;
  for (char c : cell + ",") {
    if (c == '[' || c == ']' || c == ' ') continue;
    if (c == ',') {
      if (const std::optional<double> x = cellNumber(item)) v.push_back(*x);
      item.clear();
    } else {
      item += c;
    }
  }
  if (v.size() != 3 || std::hypot(v[0], v[1]) < 1e-12) {
    throw std::invalid_argument(t.path + ":" + std::to_string(row + 2) + ": '" + cell +
                                "' is no direction in the ground plane (an angle [deg] or [x, y, z])");
  }
  return std::atan2(v[1], v[0]);
}

// (group, x) -> mean of the value, groups in order of appearance
struct Curves {
  std::vector<std::string> groups;
  std::vector<std::map<double, std::pair<double, int>>> points;  // x -> (sum, count)
  bool averaged = false;
};

Curves collect(const ResultsTable& t, const SweepPlotDef& def,
               const std::function<double(const std::string&, std::size_t)>& x_of, std::size_t x_col) {
  const std::size_t v_col = t.column(def.value);
  const std::size_t g_col = def.group.empty() ? 0 : t.column(def.group);
  Curves c;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::optional<double> v = cellNumber(t.rows[r][v_col]);
    if (!v) continue;
    const std::string g = def.group.empty() ? def.value : t.rows[r][g_col];
    auto it = std::find(c.groups.begin(), c.groups.end(), g);
    if (it == c.groups.end()) {
      c.groups.push_back(g);
      c.points.emplace_back();
      it = c.groups.end() - 1;
    }
    auto& p = c.points[static_cast<std::size_t>(it - c.groups.begin())][x_of(t.rows[r][x_col], r)];
    p.first += *v;
    c.averaged |= ++p.second > 1;
  }
  if (c.groups.empty()) throw std::invalid_argument(t.path + ": no row has a number in '" + def.value + "'");
  return c;
}

// a round step near span / 4: 1, 2 or 5 times a power of ten
double niceStep(double span) {
  const double raw = std::max(span, 1e-12) / 4.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

std::string subtitle(const Curves& c) { return c.averaged ? " (mean over the other axes)" : ""; }

}  // namespace

engine::FigureRender captureRegionPlot(const ResultsTable& t, const std::string& direction, const SweepPlotDef& def) {
  const Curves c = collect(
      t, def, [&](const std::string& cell, std::size_t row) { return directionAngle(cell, t, row); }, t.column(direction));
  engine::LinePlotDef plot;
  plot.x_label = "impulse along x [N s]";
  plot.y_label = "impulse along y [N s]";
  double r_max = 0.0;
  for (const auto& points : c.points) {
    for (const auto& [angle, p] : points) r_max = std::max(r_max, p.first / p.second);
  }
  const double step = niceStep(r_max);
  const double edge = std::max(step, std::ceil(r_max / step) * step) * 1.08;
  // rings at round impulses and the two axes, light grey under the curves
  for (double ring = step; ring <= edge; ring += step) {
    engine::PlotSeries s;
    s.color = {205, 205, 205};
    s.line_width = 1;
    for (int k = 0; k <= 96; ++k) {
      s.x.push_back(ring * std::cos(2.0 * kPi * k / 96));
      s.y.push_back(ring * std::sin(2.0 * kPi * k / 96));
    }
    plot.series.push_back(std::move(s));
  }
  for (int axis = 0; axis < 2; ++axis) {
    engine::PlotSeries s;
    s.color = {205, 205, 205};
    s.line_width = 1;
    s.x = axis == 0 ? std::vector<double>{-edge, edge} : std::vector<double>{0.0, 0.0};
    s.y = axis == 0 ? std::vector<double>{0.0, 0.0} : std::vector<double>{-edge, edge};
    plot.series.push_back(std::move(s));
  }
  for (std::size_t g = 0; g < c.groups.size(); ++g) {
    engine::PlotSeries s;
    s.label = c.groups[g];
    s.color = kPalette[g % std::size(kPalette)];
    // by angle in [-pi, pi), closed when the directions go round
    std::vector<std::pair<double, double>> pts;
    for (const auto& [angle, p] : c.points[g]) pts.emplace_back(std::remainder(angle, 2.0 * kPi), p.first / p.second);
    std::sort(pts.begin(), pts.end());
    for (const auto& [a, r] : pts) {
      s.x.push_back(r * std::cos(a));
      s.y.push_back(r * std::sin(a));
    }
    if (pts.size() > 2) {
      s.x.push_back(s.x.front());
      s.y.push_back(s.y.front());
    }
    plot.series.push_back(std::move(s));
  }
  plot.x_range = std::make_pair(-edge, edge);
  plot.y_range = std::make_pair(-edge, edge);
  engine::FigureDef fig;
  std::string ring_text;
  engine::appendNumber(ring_text, step);
  fig.title = "capture region: " + def.value + " by push direction" + subtitle(c) + ", rings every " + ring_text + " N s";
  fig.width = def.width;
  fig.height = def.height;
  fig.panels.push_back(std::move(plot));
  // equal scales on x and y, so the region's shape is true: the legend takes width, so the
  // image loses height until the plot area is square
  const engine::PlotArea a = engine::renderFigure(fig).panels.at(0);
  fig.height = std::max(300, fig.height - ((a.bottom - a.top) - (a.right - a.left)));
  return engine::renderFigure(fig);
}

engine::FigureRender versusPlot(const ResultsTable& t, const std::string& x, const SweepPlotDef& def) {
  const Curves c = collect(
      t, def,
      [&](const std::string& cell, std::size_t row) {
        const std::optional<double> v = cellNumber(cell);
        if (!v) {
          throw std::invalid_argument(t.path + ":" + std::to_string(row + 2) + ": " + x + " '" + cell + "' is not a number");
        }
        return *v;
      },
      t.column(x));
  engine::LinePlotDef plot;
  plot.x_label = x;
  plot.y_label = def.value;
  for (std::size_t g = 0; g < c.groups.size(); ++g) {
    engine::PlotSeries s;
    s.label = c.groups[g];
    s.color = kPalette[g % std::size(kPalette)];
    for (const auto& [xv, p] : c.points[g]) {
      s.x.push_back(xv);
      s.y.push_back(p.first / p.second);
    }
    plot.series.push_back(std::move(s));
  }
  engine::FigureDef fig;
  fig.title = def.value + " against " + x + subtitle(c);
  fig.width = def.width;
  fig.height = def.height;
  fig.panels.push_back(std::move(plot));
  return engine::renderFigure(fig);
}

engine::HeatmapRender heatmapPlot(const ResultsTable& t, const std::string& x, const std::string& y,
                              const SweepPlotDef& def) {
  const std::size_t xc = t.column(x), yc = t.column(y), vc = t.column(def.value);
  // the distinct values of a column: ascending if all are numbers, else as they come
  auto levels = [&](std::size_t col) {
    std::vector<std::string> out;
    bool numeric = true;
    for (const auto& row : t.rows) {
      if (std::find(out.begin(), out.end(), row[col]) == out.end()) out.push_back(row[col]);
      numeric &= cellNumber(row[col]).has_value();
    }
    if (numeric) {
      std::sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) { return *cellNumber(a) < *cellNumber(b); });
    }
    return out;
  };
  const std::vector<std::string> xs = levels(xc), ys = levels(yc);
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(ys.size()), static_cast<Eigen::Index>(xs.size()));
  Eigen::MatrixXi count = Eigen::MatrixXi::Zero(sum.rows(), sum.cols());
  for (const auto& row : t.rows) {
    const std::optional<double> v = cellNumber(row[vc]);
    if (!v) continue;
    const auto i = static_cast<Eigen::Index>(std::find(ys.begin(), ys.end(), row[yc]) - ys.begin());
    const auto j = static_cast<Eigen::Index>(std::find(xs.begin(), xs.end(), row[xc]) - xs.begin());
    sum(i, j) += *v;
    ++count(i, j);
  }
  bool averaged = false;
  for (Eigen::Index i = 0; i < sum.rows(); ++i) {
    for (Eigen::Index j = 0; j < sum.cols(); ++j) {
      if (count(i, j) == 0) {
        throw std::invalid_argument(t.path + ": no row with a number in '" + def.value + "' at " + x + " = " +
                                    xs[static_cast<std::size_t>(j)] + ", " + y + " = " + ys[static_cast<std::size_t>(i)]);
      }
      averaged |= count(i, j) > 1;
      sum(i, j) /= count(i, j);
    }
  }
  engine::HeatmapDef h;
  h.title = def.value + " over " + x + " and " + y + (averaged ? " (mean over the other axes)" : "");
  h.values = sum;
  for (const std::string& v : xs) h.col_groups.push_back({v, 1});
  for (const std::string& v : ys) h.row_groups.push_back({v, 1});
  h.col_axis_label = x;
  h.row_axis_label = y;
  h.colorbar_label = def.value;
  h.color_map = engine::ColorMap::Sequential;
  h.width = def.width;
  h.height = def.height;
  return engine::renderHeatmap(h);
}

}  // namespace pushsim::app
