#include "engine/scenario/input_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/scenario/scenario_error.hpp"

namespace pushsim::engine {

std::string readInputFile(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw ScenarioError(path + ": no such " + what);
  if (fs::is_directory(st)) throw ScenarioError(path + ": is a folder, not a " + what);
  if (!fs::is_regular_file(st)) {
    throw ScenarioError(path + ": is not a regular file (a device, FIFO or socket), not a " + what);
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes) {
    throw ScenarioError(path + ": " + std::to_string(size) + " bytes, too large for a " + what + " (" +
                        std::to_string(max_bytes >> 20) + " MiB at most)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot read " + what);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace pushsim::engine
