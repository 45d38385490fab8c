#pragma once
// A robot description as a scenario reads it: the checks of every input file and a bound on
// the XML's nesting (xml_depth.hpp) before control::parseUrdfString(), whose XML library
// recurses per element. The fuzz target of the URDF path drives parseUrdfInput().
#include <string>
#include <string_view>

#include "control/model/model.hpp"
#include "control/model/urdf_parser.hpp"

namespace pushsim::engine {

/// Meshes resolve against the folder of `path`, which names the text in messages; `options`
/// are the robot description's (package paths, locked joints: robot_description.hpp).
/// @throws ScenarioError (nested too deeply) or control::UrdfError (anything else).
control::Model parseUrdfInput(std::string_view xml, const std::string& path, const control::UrdfOptions& options = {});

/// @throws ScenarioError (not a readable regular file of a sane size, nested too deeply) or
///   control::UrdfError.
control::Model loadUrdfInput(const std::string& path, const control::UrdfOptions& options = {});

}  // namespace pushsim::engine
