#pragma once
// URDF -> Model. The only file input control/ accepts.
#include <stdexcept>
#include <string>
#include <string_view>

#include "control/model/model.hpp"

namespace pushsim::control {

/// A URDF that cannot become a Model. what() names the file, the line when known, and the
/// element: "robot.urdf:42: <joint name=\"knee\">: revolute joint needs a <limit>".
class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses a URDF file. Mesh paths are resolved relative to the file's folder and must exist.
/// Accepted joints: revolute, continuous and fixed. The root link becomes a floating base.
/// @throws UrdfError on unreadable files, malformed XML, unsupported joints, invalid
///   inertias, massless moving bodies, and missing mesh files.
Model parseUrdfFile(const std::string& path);

/// Parses URDF text. `source` names it in errors; `mesh_dir` resolves relative mesh paths.
/// @throws UrdfError as parseUrdfFile.
Model parseUrdfString(std::string_view xml, const std::string& source = "<string>",
                      const std::string& mesh_dir = ".");

}  // namespace pushsim::control
