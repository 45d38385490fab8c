#pragma once
// scenarios/*.yaml -> Scenario. The format reference is in README.md ("Scenario format").
#include <yaml-cpp/yaml.h>

#include <string>

#include "engine/scenario/file_digests.hpp"
#include "engine/scenario/scenario_def.hpp"
#include "engine/scenario/scenario_error.hpp"

namespace pushsim::engine {

/// Loads, validates and resolves a scenario: its URDF, postures and push profiles are read,
/// relative paths resolve against the scenario's folder.
/// @throws ScenarioError naming file:line:col and the key for every kind of bad input.
Scenario loadScenario(const std::string& path);

/// Loads a scenario from a YAML tree held in memory, such as a file's tree with some keys
/// overridden (the cases of a sweep), with the same checks as loadScenario(). `path` is the
/// file the tree came from: relative paths resolve against its folder and messages name it
/// (keys set in memory have no line). Scenario::hash covers the tree's emitted text instead
/// of the file's bytes, and the digest of every file the tree refers to, taken from
/// `digests` when given (loads of many trees over the same files hash each file once).
/// @throws ScenarioError as loadScenario().
Scenario loadScenarioTree(const YAML::Node& tree, const std::string& path,
                          FileDigestCache* digests = nullptr);

}  // namespace pushsim::engine
