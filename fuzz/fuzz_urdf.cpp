// libFuzzer entry point: the URDF path of a scenario (scripts/fuzz.sh urdf SECONDS).
#include "fuzz/fuzz_main.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // the parser's errors, and the nesting bound checked before it
  try {
    return pushsim::fuzz::fuzzOneInput<pushsim::control::UrdfError>(pushsim::fuzz::loadUrdfInput, data, size);
  } catch (const pushsim::engine::ScenarioError&) {
    return 0;
  }
}
