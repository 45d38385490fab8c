#pragma once
// A sweep's results.csv read back as text cells (axis values such as a controller type or a
// gait phase are text; figures are numbers or empty).
#include <optional>
#include <string>
#include <vector>

namespace pushsim::app {

struct ResultsTable {
  std::string path;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // each columns.size() cells

  /// The index of a column. @throws std::invalid_argument naming the file and the columns.
  std::size_t column(const std::string& name) const;
};

/// Reads a CSV with a header row; fields may be double-quoted (quotes doubled inside).
/// @throws std::invalid_argument naming file:line for a row with another field count.
ResultsTable readResultsTable(const std::string& path);

/// The number a cell holds, if it is exactly one finite number.
std::optional<double> cellNumber(const std::string& cell);

}  // namespace pushsim::app
