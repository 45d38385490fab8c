#include "app/sweep/results_table.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/scenario/input_file.hpp"

namespace pushsim::app {
namespace {

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  out.push_back(field);
  return out;
}

}  // namespace

std::size_t ResultsTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return i;
  }
  std::string known;
  for (const std::string& c : columns) known += (known.empty() ? "" : ", ") + c;
  throw std::invalid_argument(path + ": no column '" + name + "' (columns: " + known + ")");
}

ResultsTable readResultsTable(const std::string& path) {
  ResultsTable t;
  t.path = path;
  std::istringstream in(engine::readInputFile(path, "sweep results", 1u << 30));
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw std::invalid_argument(path + ":1: empty, expected a header row");
  t.columns = splitCsvLine(line);
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    std::vector<std::string> cells = splitCsvLine(line);
    if (cells.size() != t.columns.size()) {
      throw std::invalid_argument(path + ":" + std::to_string(n) + ": " + std::to_string(cells.size()) +
                                  " fields, the header has " + std::to_string(t.columns.size()));
    }
    t.rows.push_back(std::move(cells));
  }
  return t;
}

std::optional<double> cellNumber(const std::string& cell) {
  double x = 0.0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
  if (cell.empty() || ec != std::errc() || end != cell.data() + cell.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

}  // namespace pushsim::app
