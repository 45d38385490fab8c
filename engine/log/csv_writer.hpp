#pragma once
// A CSV file written row by row through an AtomicFile: the header first, then rows of
// doubles in shortest round-trip form (std::to_chars), so equal runs give equal bytes.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/log/atomic_file.hpp"

namespace pushsim::engine {

class CsvWriter {
 public:
  /// Creates the temporary file and writes the header. @throws std::runtime_error.
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns);

  std::size_t columns() const { return columns_; }
  /// Appends one row; `values` must have columns() entries. NaN is written as "nan".
  void writeRow(const Eigen::Ref<const Eigen::VectorXd>& values);
  /// Flushes and moves the file into place.
  void commit();

 private:
  void flushBuffer();
  AtomicFile file_;
  std::size_t columns_;
  std::string buffer_;
};

/// Appends the shortest round-trip text of x ("nan", "inf", "-inf" for non-finite).
void appendNumber(std::string& out, double x);

/// A CSV field: as is, or in double quotes (quotes doubled) if it holds ',', '"' or a line
/// break (RFC 4180). Names that come from the user (a scenario's file name) go through it.
std::string csvField(const std::string& text);

}  // namespace pushsim::engine
