#pragma once
// Scenario -> YAML that loadScenario() reads back to an equal Scenario. The GUI saves
// sessions (the pushes and parameter changes made live, up to the time reached) and tuned
// parameters with it, and `pushsim run` replays the file exactly.
//
// What the Scenario does not carry, the writer takes from the file it was loaded from
// (Scenario::path): the postures file and the payloads strapped to links, whose masses are
// merged into the Model. The merged model is checked against them, so a stale source file
// is an error, never a silently different robot.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/scenario/scenario_def.hpp"

namespace pushsim::engine {

/// A file the scenario refers to that has to be written beside it (a recorded push profile
/// with no unchanged source CSV).
struct WrittenFile {
  std::filesystem::path path;  // absolute, or relative to the YAML's folder
  std::string contents;
};

/// The YAML text of `scenario` for a file in folder `yaml_dir`; paths are written relative
/// to it. CSV files the text refers to are appended to `extra_files`.
/// @param csv_stem  prefix of the names of those CSV files, e.g. the YAML's stem
/// @throws std::invalid_argument naming the field when part of the scenario has no YAML form
///   (a start orientation other than the posture's, sole frames other than l_sole/r_sole, a
///   non-finite number, a model that differs from the URDF plus the source's payloads).
std::string scenarioYaml(const Scenario& scenario, const std::filesystem::path& yaml_dir,
                         const std::string& csv_stem, std::vector<WrittenFile>& extra_files);

/// Writes scenarioYaml() to `path` and the CSV files it refers to beside it, each atomically,
/// creating the folder if needed.
/// @throws std::invalid_argument as scenarioYaml(); std::runtime_error naming the file when
///   it cannot be written.
void writeScenario(const Scenario& scenario, const std::filesystem::path& path);

}  // namespace pushsim::engine
