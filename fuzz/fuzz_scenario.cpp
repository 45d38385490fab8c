// libFuzzer entry point: the scenario loader (scripts/fuzz.sh scenario SECONDS).
#include "fuzz/fuzz_main.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pushsim::fuzz::fuzzOneInput<pushsim::engine::ScenarioError>(pushsim::fuzz::loadScenarioInput, data, size);
}
