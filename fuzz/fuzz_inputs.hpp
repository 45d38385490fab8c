#pragma once
// The five input loaders the fuzz targets exercise, each fed one input's bytes the way a user's
// file reaches it. Shared by the libFuzzer programs (fuzz/fuzz_*.cpp) and by the GCC test that
// replays the regression inputs (tests/fuzz/), so that both drive exactly the same path.
#include <string>
#include <string_view>

namespace pushsim::fuzz {

enum class FuzzTarget { Scenario, Urdf, PushCsv, SweepSpec, RobotDescription };

/// "scenario", "urdf", "push_csv", "sweep_spec", "robot_description": the names of the fuzz programs (fuzz_NAME)
/// and of the regression folders (tests/data/fuzz_regressions/NAME).
const char* fuzzTargetName(FuzzTarget target);

/// Feeds `bytes` to the target's real loader: a scenario is written to scenarios/ of a
/// per-process copy of the repository's layout (so that ../assets/... and data/... resolve),
/// a sweep spec to sweeps/, a push CSV to a file; a URDF is parsed from memory as a scenario
/// parses it, with the shipped robot's mesh folder; a robot description is the robot.yaml
/// beside a link to the shipped humanoid's URDF, loaded by a scenario of that robot (so that
/// its frames, groups and postures file reach the model). Returns when the input loads.
/// @throws engine::ScenarioError, and for a URDF also control::UrdfError: the loaders'
///   documented bad-input errors; anything else thrown is a bug.
void loadFuzzInput(FuzzTarget target, std::string_view bytes);

/// The file a scenario, CSV or sweep input is written to (messages about the input name it).
std::string fuzzInputPath(FuzzTarget target);

// loadFuzzInput() for one target each, in files of their own so that a fuzz program links
// only its own loader (fuzz/CMakeLists.txt)
void loadScenarioInput(std::string_view bytes);
void loadUrdfInput(std::string_view bytes);
void loadPushCsvInput(std::string_view bytes);
void loadSweepSpecInput(std::string_view bytes);
void loadRobotDescriptionInput(std::string_view bytes);

/// Writes `bytes` to `path` (the fuzz work folder's files). @throws std::runtime_error.
void writeFuzzFile(const std::string& path, std::string_view bytes);

}  // namespace pushsim::fuzz
