#include "app/cli/plot_command.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/log/output_path.hpp"
#include "engine/log/plot_png.hpp"

namespace pushsim::app {
namespace {

struct PlotArgs {
  std::string csv;
  std::string out;
  std::string x = "t";
  std::vector<std::string> panels;  // comma-separated columns per panel
  std::string title;
  std::string y_label;
  std::string footsteps;
  double from = -std::numeric_limits<double>::infinity();
  double to = std::numeric_limits<double>::infinity();
  int width = 1000;
  int height = 0;  // 0: 300 px per panel
};

std::vector<std::string> splitComma(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

// a numeric CSV with a header row; quoted text fields become NaN
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;  // per column

  int column(const std::string& name, const std::string& path) const {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (columns[i] == name) return static_cast<int>(i);
    }
    std::string known;
    for (std::size_t i = 0; i < columns.size() && i < 12; ++i) known += (i ? ", " : "") + columns[i];
    if (columns.size() > 12) known += ", ...";
    throw std::invalid_argument(path + ": no column '" + name + "' (columns: " + known + ")");
  }
};

Table readTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot read the file");
  Table t;
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument(path + ":1: empty file, expected a header row");
  t.columns = splitComma(line);
  t.values.resize(t.columns.size());
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    // split on commas outside quotes
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        fields.push_back(field);
        field.clear();
      } else {
        field += c;
      }
    }
    fields.push_back(field);
    if (fields.size() != t.columns.size()) {
      throw std::invalid_argument(path + ":" + std::to_string(row) + ": " + std::to_string(fields.size()) +
                                  " fields, the header has " + std::to_string(t.columns.size()));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      char* end = nullptr;
      const double v = std::strtod(fields[c].c_str(), &end);
      t.values[c].push_back(end != fields[c].c_str() && *end == '\0' ? v : std::nan(""));
    }
  }
  return t;
}

const engine::Rgb kPalette[] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {255, 127, 14},
                                {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127}};

// the sole outlines of footsteps.csv: side, x, y, yaw, length, width [m, rad]
std::vector<engine::PlotSeries> footstepOutlines(const std::string& path) {
  const Table t = readTable(path);
  const int side = t.column("side", path), x = t.column("x", path), y = t.column("y", path);
  const int yaw = t.column("yaw", path), length = t.column("length", path), width = t.column("width", path);
  std::vector<engine::PlotSeries> out;
  bool labelled[2] = {false, false};
  for (std::size_t r = 0; r < t.values[0].size(); ++r) {
    const int s = t.values[static_cast<std::size_t>(side)][r] > 0.5 ? 1 : 0;  // 0 left, 1 right
    const double c = std::cos(t.values[static_cast<std::size_t>(yaw)][r]);
    const double sn = std::sin(t.values[static_cast<std::size_t>(yaw)][r]);
    const double hl = 0.5 * t.values[static_cast<std::size_t>(length)][r];
    const double hw = 0.5 * t.values[static_cast<std::size_t>(width)][r];
    engine::PlotSeries outline;
    outline.color = s == 0 ? engine::Rgb{120, 160, 220} : engine::Rgb{230, 150, 120};
    outline.line_width = 1;
    if (!labelled[s]) outline.label = s == 0 ? "left footsteps" : "right footsteps";
    labelled[s] = true;
    const double corners[5][2] = {{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}, {hl, hw}};
    for (const auto& k : corners) {
      outline.x.push_back(t.values[static_cast<std::size_t>(x)][r] + c * k[0] - sn * k[1]);
      outline.y.push_back(t.values[static_cast<std::size_t>(y)][r] + sn * k[0] + c * k[1]);
    }
    out.push_back(std::move(outline));
  }
  return out;
}

void runPlotCommand(const PlotArgs& args) {
  if (args.panels.empty()) throw std::invalid_argument("plot: give at least one --y");
  if (args.width < 200 || args.width > 8000) throw std::invalid_argument("--width: must be in 200..8000 px");
  if (args.height != 0 && (args.height < 150 || args.height > 8000)) {
    throw std::invalid_argument("--height: must be in 150..8000 px");
  }
  if (!(args.from < args.to)) throw std::invalid_argument("--from must be below --to");
  engine::prepareOutputFile(args.out, "--out");
  const Table t = readTable(args.csv);
  const int xc = t.column(args.x, args.csv);
  const std::vector<double>& xs = t.values[static_cast<std::size_t>(xc)];
  engine::FigureDef fig;
  fig.title = args.title;
  fig.width = args.width;
  fig.height = args.height > 0 ? args.height : 80 + 300 * static_cast<int>(args.panels.size());
  for (const std::string& panel : args.panels) {
    engine::LinePlotDef p;
    const std::vector<std::string> names = splitComma(panel);
    p.x_label = names.empty() || names[0].find(':') == std::string::npos ? args.x : names[0].substr(0, names[0].find(':'));
    if (names.empty()) throw std::invalid_argument("--y: empty column list");
    std::string y_label;
    for (std::size_t k = 0; k < names.size(); ++k) {
      // "a:b" plots column b against column a instead of against --x (a path on the ground)
      const std::size_t colon = names[k].find(':');
      const std::vector<double>& px =
          colon == std::string::npos ? xs : t.values[static_cast<std::size_t>(t.column(names[k].substr(0, colon), args.csv))];
      const std::string y_name = colon == std::string::npos ? names[k] : names[k].substr(colon + 1);
      const int yc = t.column(y_name, args.csv);
      const std::vector<double>& ys = t.values[static_cast<std::size_t>(yc)];
      engine::PlotSeries s;
      s.label = names[k];
      s.color = kPalette[k % (sizeof(kPalette) / sizeof(kPalette[0]))];
      // rows with a non-finite value (no contact, a text field) and rows outside the x window
      // are left out
      for (std::size_t r = 0; r < xs.size(); ++r) {
        if (!std::isfinite(xs[r]) || !std::isfinite(px[r]) || !std::isfinite(ys[r]) || xs[r] < args.from ||
            xs[r] > args.to) {
          continue;
        }
        s.x.push_back(px[r]);
        s.y.push_back(ys[r]);
      }
      if (s.x.empty()) {
        throw std::invalid_argument(args.csv + ": column '" + names[k] + "' has no finite value in the plotted range");
      }
      y_label += (k ? ", " : "") + y_name;
      p.series.push_back(std::move(s));
    }
    // several series are named by the legend; a long joined label would run off the axis
    p.y_label = !args.y_label.empty() ? args.y_label : names.size() == 1 ? y_label : "";
    if (!args.footsteps.empty()) {
      std::vector<engine::PlotSeries> feet = footstepOutlines(args.footsteps);
      p.series.insert(p.series.begin(), feet.begin(), feet.end());
    }
    fig.panels.push_back(std::move(p));
  }
  engine::writePlotPng(args.out, engine::renderFigure(fig).image);
  std::printf("wrote %s\n", args.out.c_str());
}

}  // namespace

void registerPlotCommand(CLI::App& app) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand("plot", "Plot CSV columns (a log.csv, a sweep's results) as a PNG");
  cmd->add_option("csv", args->csv, "CSV file with a header row")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", args->out, "PNG to write")->required();
  cmd->add_option("--x", args->x, "column on the horizontal axis")->capture_default_str();
  cmd->add_option("--y", args->panels, "comma-separated columns of one panel (X:Y plots Y against X; --from/--to still select rows by --x); repeat for more panels")->required();
  cmd->add_option("--title", args->title, "figure title");
  cmd->add_option("--ylabel", args->y_label, "label of every panel's vertical axis (default: the column, if one)");
  cmd->add_option("--footsteps", args->footsteps, "a run's footsteps.csv: sole outlines in every panel")
      ->check(CLI::ExistingFile);
  cmd->add_option("--from", args->from, "smallest x plotted");
  cmd->add_option("--to", args->to, "largest x plotted");
  cmd->add_option("--width", args->width, "image width [px]")->capture_default_str();
  cmd->add_option("--height", args->height, "image height [px] (default 300 per panel + 80)");
  cmd->callback([args] { runPlotCommand(*args); });
}

}  // namespace pushsim::app
