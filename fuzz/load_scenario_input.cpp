#include "engine/scenario/scenario_loader.hpp"
#include "fuzz/fuzz_inputs.hpp"

namespace pushsim::fuzz {

void loadScenarioInput(std::string_view bytes) {
  const std::string path = fuzzInputPath(FuzzTarget::Scenario);
  writeFuzzFile(path, bytes);
  (void)engine::loadScenario(path);
}

}  // namespace pushsim::fuzz
