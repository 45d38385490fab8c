// libFuzzer entry point: the push csv loader (scripts/fuzz.sh push_csv SECONDS).
#include "fuzz/fuzz_main.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pushsim::fuzz::fuzzOneInput<pushsim::engine::ScenarioError>(pushsim::fuzz::loadPushCsvInput, data, size);
}
