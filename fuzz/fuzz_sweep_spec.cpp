// libFuzzer entry point: the sweep spec loader (scripts/fuzz.sh sweep_spec SECONDS).
#include "fuzz/fuzz_main.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pushsim::fuzz::fuzzOneInput<pushsim::engine::ScenarioError>(pushsim::fuzz::loadSweepSpecInput, data, size);
}
