#include <filesystem>

#include "engine/scenario/scenario_loader.hpp"
#include "fuzz/fuzz_inputs.hpp"

namespace pushsim::fuzz {

// robot.yaml beside the URDF, read the way every scenario of that robot reads it
void loadRobotDescriptionInput(std::string_view bytes) {
  const std::string path = fuzzInputPath(FuzzTarget::RobotDescription);
  writeFuzzFile(path, bytes);
  (void)engine::loadScenario((std::filesystem::path(path).parent_path() / "scenario.yaml").string());
}

}  // namespace pushsim::fuzz
