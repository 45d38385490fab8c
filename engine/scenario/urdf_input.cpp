#include "engine/scenario/urdf_input.hpp"

#include <filesystem>

#include "control/model/urdf_parser.hpp"
#include "engine/scenario/input_file.hpp"
#include "engine/scenario/xml_depth.hpp"

namespace pushsim::engine {

control::Model parseUrdfInput(std::string_view xml, const std::string& path, const control::UrdfOptions& options) {
  checkXmlDepth(xml, path);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return control::parseUrdfString(xml, path, dir.empty() ? "." : dir, options);
}

control::Model loadUrdfInput(const std::string& path, const control::UrdfOptions& options) {
  return parseUrdfInput(readInputFile(path, "URDF file"), path, options);
}

}  // namespace pushsim::engine
