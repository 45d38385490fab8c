#pragma once
// URDF -> Model. The only file input control/ accepts.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "control/model/model.hpp"
#include "control/model/package_lookup.hpp"

namespace pushsim::control {

/// A URDF that cannot become a Model. what() names the file, the line when known, and the
/// element: "robot.urdf:42: <joint name=\"knee\">: revolute joint needs a <limit>".
class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a robot description adds to its URDF (engine/scenario/robot_description.hpp).
struct UrdfOptions {
  // where package:// mesh URIs are looked up, list by list (package_lookup.hpp)
  std::vector<PackagePaths> packages;
  // glob patterns (fnmatch) of revolute or continuous joints built as fixed at 0 rad
  // (fingers): their child links merge into the parent body, so the model has fewer joints;
  // each pattern must match at least one such joint
  std::vector<std::string> locked_joints;
};

/// Parses a URDF file. Mesh paths are resolved relative to the file's folder and must exist.
/// Accepted joints: revolute, continuous and fixed. The root link becomes a floating base.
/// @throws UrdfError on unreadable files, malformed XML, unsupported joints, invalid
///   inertias, massless moving bodies, and missing mesh files.
///   A package:// mesh URI whose package no list holds is an error naming every list.
Model parseUrdfFile(const std::string& path, const UrdfOptions& options = {});

/// Parses URDF text. `source` names it in errors; `mesh_dir` resolves relative mesh paths.
/// @throws UrdfError as parseUrdfFile.
Model parseUrdfString(std::string_view xml, const std::string& source = "<string>",
                      const std::string& mesh_dir = ".", const UrdfOptions& options = {});

}  // namespace pushsim::control
