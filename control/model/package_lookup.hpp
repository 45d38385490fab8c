#pragma once
// ROS `package://NAME/REST` URIs resolved without ROS: NAME is looked up in lists of
// directories (a robot description's package paths, ROS_PACKAGE_PATH), in order.
// A directory D holds package NAME if D itself is the package (D/package.xml's <name> is
// NAME, or D has no package.xml and is named NAME), or if one of its direct subfolders is.
// Only one level down is searched (rospack crawls the whole tree; a description names its
// folders, so one level is enough and costs no crawl of a large tree).
#include <optional>
#include <string>
#include <vector>

namespace pushsim::control {

/// Directories to look packages up in, and where the list came from (for messages).
struct PackagePaths {
  std::string origin;             // "robot.yaml package_paths", "ROS_PACKAGE_PATH", ...
  std::vector<std::string> dirs;  // absolute, or relative to the working directory
};

/// The package's folder, or nullopt if no directory of any list holds it.
std::optional<std::string> findPackage(const std::vector<PackagePaths>& lists,
                                       const std::string& name);

/// The path a package:// URI names, or nullopt if the package is unknown.
/// @throws std::invalid_argument if `uri` is not package://NAME/REST with NAME non-empty.
std::optional<std::string> resolvePackageUri(const std::vector<PackagePaths>& lists,
                                             const std::string& uri);

/// "robot.yaml package_paths (/a, /b); ROS_PACKAGE_PATH (unset)" for error messages.
std::string describePackagePaths(const std::vector<PackagePaths>& lists);

/// ROS_PACKAGE_PATH's directories (':'-separated, empty entries dropped); empty if unset.
PackagePaths rosPackagePath(const char* value);

}  // namespace pushsim::control
