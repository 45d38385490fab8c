// libFuzzer entry point: the urdf loader (scripts/fuzz.sh urdf SECONDS).
#include "fuzz/fuzz_main.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pushsim::fuzz::fuzzOneInput<pushsim::control::UrdfError>(pushsim::fuzz::loadUrdfInput, data, size);
}
