#pragma once
// scenarios/*.yaml -> Scenario. The format reference is in README.md ("Scenario format").
#include <string>

#include "engine/scenario/scenario_def.hpp"
#include "engine/scenario/scenario_error.hpp"

namespace pushsim::engine {

/// Loads, validates and resolves a scenario: its URDF, postures and push profiles are read,
/// relative paths resolve against the scenario's folder.
/// @throws ScenarioError naming file:line:col and the key for every kind of bad input.
Scenario loadScenario(const std::string& path);

}  // namespace pushsim::engine
