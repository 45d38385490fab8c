#pragma once
// A robot description as a scenario reads it: the checks of every input file and a bound on
// the XML's nesting (xml_depth.hpp) before control::parseUrdfString(), whose XML library
// recurses per element. The fuzz target of the URDF path drives parseUrdfInput().
#include <string>
#include <string_view>

#include "control/model/model.hpp"

namespace pushsim::engine {

/// Meshes resolve against the folder of `path`, which names the text in messages.
/// @throws ScenarioError (nested too deeply) or control::UrdfError (anything else).
control::Model parseUrdfInput(std::string_view xml, const std::string& path);

/// @throws ScenarioError (not a readable regular file of a sane size, nested too deeply) or
///   control::UrdfError.
control::Model loadUrdfInput(const std::string& path);

}  // namespace pushsim::engine
