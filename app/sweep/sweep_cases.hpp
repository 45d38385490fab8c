#pragma once
// A spec's axes expanded into cases. Case ids count in nested-loop order over the axes as
// listed, the first axis slowest: with axes A (2 values) and B (3), case 4 is A[1], B[1].
// A case is the base scenario's YAML tree with each axis's value set at its key, loaded by
// the scenario loader like any file, so a key the scenario does not have is the loader's
// "unknown key" error.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <vector>

#include "app/sweep/sweep_spec.hpp"
#include "engine/scenario/scenario_def.hpp"

namespace pushsim::app {

/// The index into each axis's values of case `id`. @pre id < spec.case_count
std::vector<std::size_t> caseValueIndices(const SweepSpec& spec, std::size_t id);

/// The case's scenario tree: the axes' values set into a copy of spec.scenario_tree. Scenario
/// keys go first, then push.direction (an angle [deg] becomes [cos, sin, 0]), then
/// push.magnitude, which sets pushes[0].force to impulse / duration (constant profile) or
/// pi impulse / (2 duration) (half_sine), so a duration axis changes the force too.
/// @throws std::invalid_argument naming the key that cannot be set.
YAML::Node caseTree(const SweepSpec& spec, const std::vector<std::size_t>& indices);

/// Loads case `id`'s scenario. @throws engine::ScenarioError naming the spec, the case and
/// its axis values, then the loader's or the key path's message.
engine::Scenario loadCaseScenario(const SweepSpec& spec, std::size_t id);

/// Loads one case per axis value (the other axes at their first value), so that a key the
/// scenario schema does not have, or a value it refuses, is reported at the axis in the spec
/// before any simulation runs. @throws engine::ScenarioError "spec:line:col: axes[i]: ...".
void validateSweepAxes(const SweepSpec& spec);

/// The cases of shard `index` of `count`: every count-th id from index, so that shards of a
/// sweep ordered by difficulty along its first axis get equal shares.
/// @throws std::invalid_argument unless 0 <= index < count.
std::vector<std::size_t> shardCases(std::size_t case_count, std::size_t index, std::size_t count);

/// An axis value as a results.csv field: a scalar as written, a list or map as flow YAML
/// ("[0, 1, 0]", "{phase: double_support, fraction: 0.3}").
std::string axisValueText(const YAML::Node& value);

}  // namespace pushsim::app
