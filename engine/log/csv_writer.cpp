#include "engine/log/csv_writer.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace pushsim::engine {

namespace {
constexpr std::size_t kFlushBytes = 1 << 20;
}

void appendNumber(std::string& out, double x) {
  if (std::isnan(x)) {
    out += "nan";
    return;
  }
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof(buf), x);
  out.append(buf, result.ptr);
}

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns)
    : file_(path), columns_(columns.size()) {
  buffer_.reserve(2 * kFlushBytes);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) buffer_ += ',';
    buffer_ += columns[i];
  }
  buffer_ += '\n';
}

void CsvWriter::writeRow(const Eigen::Ref<const Eigen::VectorXd>& values) {
  if (static_cast<std::size_t>(values.size()) != columns_) {
    throw std::logic_error("CsvWriter: row has " + std::to_string(values.size()) +
                           " values for " + std::to_string(columns_) + " columns");
  }
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (i > 0) buffer_ += ',';
    appendNumber(buffer_, values[i]);
  }
  buffer_ += '\n';
  if (buffer_.size() >= kFlushBytes) flushBuffer();
}

void CsvWriter::flushBuffer() {
  file_.write(buffer_);
  buffer_.clear();
}

void CsvWriter::commit() {
  flushBuffer();
  file_.commit();
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace pushsim::engine
