#include "engine/scenario/push_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/scenario/input_file.hpp"
#include "engine/scenario/scenario_error.hpp"

namespace pushsim::engine {
namespace {

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto first = cell.find_first_not_of(" \t\r");
    const auto last = cell.find_last_not_of(" \t\r");
    cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

RecordedProfile loadPushCsv(const std::string& path) {
  std::string text = readInputFile(path, "push profile CSV");
  // a spreadsheet's UTF-8 byte order mark, which the YAML files may carry too
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  std::istringstream in(text);
  RecordedProfile profile;
  profile.source = path;

  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    header = splitCells(line);
  }
  if (header.empty()) throw ScenarioError(path + ": empty CSV, expected a header t,fx,fy,fz");
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) {
    static const std::array<const char*, 7> known = {"t", "fx", "fy", "fz", "px", "py", "pz"};
    bool ok = false;
    for (const char* k : known) ok = ok || header[i] == k;
    if (!ok) {
      throw ScenarioError(path + ":" + std::to_string(line_no) + ": unknown column '" +
                          header[i] + "' (expected t,fx,fy,fz and optionally px,py,pz)");
    }
    if (!column.emplace(header[i], i).second) {
      throw ScenarioError(path + ":" + std::to_string(line_no) + ": column '" + header[i] +
                          "' appears twice");
    }
  }
  for (const char* k : {"t", "fx", "fy", "fz"}) {
    if (column.count(k) == 0) {
      throw ScenarioError(path + ":" + std::to_string(line_no) + ": missing column '" + k + "'");
    }
  }
  const int point_columns = static_cast<int>(column.count("px") + column.count("py") + column.count("pz"));
  if (point_columns != 0 && point_columns != 3) {
    throw ScenarioError(path + ":" + std::to_string(line_no) +
                        ": give all of px,py,pz or none of them");
  }

  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = splitCells(line);
    if (cells.size() != header.size()) {
      throw ScenarioError(path + ":" + std::to_string(line_no) + ": expected " +
                          std::to_string(header.size()) + " cells, got " +
                          std::to_string(cells.size()));
    }
    auto value = [&](const char* name) {
      const std::string& s = cells[column.at(name)];
      double x = 0.0;
      const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
      if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(x)) {
        throw ScenarioError(path + ":" + std::to_string(line_no) + ": column '" + name +
                            "': expected a finite number, got '" + s + "'");
      }
      return x;
    };
    const double t = value("t");
    if (!profile.t.empty() && !(t > profile.t.back())) {
      throw ScenarioError(path + ":" + std::to_string(line_no) +
                          ": column 't': time must increase strictly");
    }
    if (profile.t.empty() && t < 0.0) {
      throw ScenarioError(path + ":" + std::to_string(line_no) +
                          ": column 't': time is relative to the push start and must be >= 0");
    }
    profile.t.push_back(t);
    profile.f_W.emplace_back(value("fx"), value("fy"), value("fz"));
    if (point_columns == 3) profile.p_L.emplace_back(value("px"), value("py"), value("pz"));
  }
  if (profile.t.size() < 2) {
    throw ScenarioError(path + ": a recorded profile needs at least two samples");
  }
  return profile;
}

}  // namespace pushsim::engine
