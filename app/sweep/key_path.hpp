#pragma once
// Key paths into a YAML tree, as a sweep names the scenario keys it varies:
// "controller.R", "pushes[0].direction", "gait.single_support". A path is map keys joined by
// '.', each optionally followed by list indices "[k]".
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace pushsim::app {

/// One step of a key path: a map key or a list index.
using KeyStep = std::variant<std::string, std::size_t>;

/// Splits a key path into its steps.
/// @throws std::invalid_argument naming the fault (an empty key, an unclosed bracket, an
///   index that is not a whole number >= 0).
std::vector<KeyStep> parseKeyPath(const std::string& path);

/// Sets the value at `path` in `root`, making the maps on the way where they are missing
/// (a scenario without a controller section takes `controller.R`). Lists are never grown:
/// an index must name an element that exists. Whether the key means anything is for the
/// scenario loader to say.
/// @throws std::invalid_argument naming the step that cannot be taken (a map key into a
///   list or a number, an index past a list's end).
void setKeyPath(YAML::Node root, const std::vector<KeyStep>& path, const YAML::Node& value);

/// The node at `path`, if every step exists.
std::optional<YAML::Node> findKeyPath(const YAML::Node& root, const std::vector<KeyStep>& path);

}  // namespace pushsim::app
