// libFuzzer entry point: a robot's robot.yaml (scripts/fuzz.sh robot_description SECONDS).
#include "fuzz/fuzz_main.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pushsim::fuzz::fuzzOneInput<pushsim::engine::ScenarioError>(pushsim::fuzz::loadRobotDescriptionInput, data,
                                                                     size);
}
