#include "app/cli/sweep_plot_command.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/sweep/results_table.hpp"
#include "app/sweep/sweep_plots.hpp"
#include "engine/log/output_path.hpp"

namespace pushsim::app {
namespace {

struct SweepPlotArgs {
  std::string results;
  std::string out;
  std::string polar;
  std::string versus;
  std::string heatmap;
  SweepPlotDef def;
};

// a column name as part of a file name
std::string fileSafe(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

void runSweepPlotCommand(SweepPlotArgs args) {
  if (args.def.width < 300 || args.def.width > 8000 || args.def.height < 300 || args.def.height > 8000) {
    throw std::invalid_argument("--width, --height: must be in 300..8000 px");
  }
  const ResultsTable t = readResultsTable(args.results);
  auto has = [&](const std::string& c) {
    for (const std::string& k : t.columns) {
      if (k == c) return true;
    }
    return false;
  };
  // the usual axes are found by name when no figure is asked for
  if (args.polar.empty() && args.versus.empty() && args.heatmap.empty()) {
    if (has("push.direction")) args.polar = "push.direction";
    if (has("push.start")) args.versus = "push.start";
    if (args.polar.empty() && args.versus.empty()) {
      throw std::invalid_argument(args.results + ": no push.direction or push.start column; give --polar, --versus or --heatmap");
    }
  }
  std::vector<std::pair<std::filesystem::path, engine::PlotImage>> images;
  const std::filesystem::path out(args.out);
  engine::prepareOutputFolder(out, "--out");
  if (!args.polar.empty()) images.emplace_back(out / "capture_region.png", captureRegionPlot(t, args.polar, args.def).image);
  if (!args.versus.empty()) {
    images.emplace_back(out / (fileSafe(args.def.value) + "_vs_" + fileSafe(args.versus) + ".png"),
                        versusPlot(t, args.versus, args.def).image);
  }
  if (!args.heatmap.empty()) {
    const std::size_t comma = args.heatmap.find(',');
    if (comma == std::string::npos) throw std::invalid_argument("--heatmap: expected two columns X,Y");
    const std::string x = args.heatmap.substr(0, comma), y = args.heatmap.substr(comma + 1);
    images.emplace_back(out / ("heatmap_" + fileSafe(x) + "_" + fileSafe(y) + ".png"), heatmapPlot(t, x, y, args.def).image);
  }
  // drawn first, written after: a bad column leaves no figure half the set
  for (const auto& [path, image] : images) {
    engine::writePlotPng(path, image);
    std::printf("wrote %s\n", path.string().c_str());
  }
}

}  // namespace

void registerSweepPlotCommand(CLI::App& app) {
  auto args = std::make_shared<SweepPlotArgs>();
  CLI::App* cmd = app.add_subcommand("sweep-plot", "Plot a sweep's results.csv: capture region, value over push time, heatmaps");
  cmd->add_option("results", args->results, "results.csv of `pushsim sweep` or `sweep-merge`")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", args->out, "folder for the PNGs")->required();
  cmd->add_option("--polar", args->polar, "direction column (angle [deg] or [x, y, z]): capture_region.png");
  cmd->add_option("--versus", args->versus, "numeric column on the x axis (e.g. push.start): VALUE_vs_COLUMN.png");
  cmd->add_option("--heatmap", args->heatmap, "two columns X,Y: heatmap_X_Y.png");
  cmd->add_option("--value", args->def.value, "column plotted")->capture_default_str();
  cmd->add_option("--group", args->def.group, "one curve per value of this column (e.g. controller.type)");
  cmd->add_option("--width", args->def.width, "image width [px]")->capture_default_str();
  cmd->add_option("--height", args->def.height, "image height [px]")->capture_default_str();
  cmd->callback([args] { runSweepPlotCommand(*args); });
}

}  // namespace pushsim::app
