// loadFuzzInput(): the replay test's way in; each fuzz program calls its own loader.
#include "fuzz/fuzz_inputs.hpp"

namespace pushsim::fuzz {

void loadFuzzInput(FuzzTarget target, std::string_view bytes) {
  switch (target) {
    case FuzzTarget::Scenario: return loadScenarioInput(bytes);
    case FuzzTarget::Urdf: return loadUrdfInput(bytes);
    case FuzzTarget::PushCsv: return loadPushCsvInput(bytes);
    case FuzzTarget::SweepSpec: return loadSweepSpecInput(bytes);
    case FuzzTarget::RobotDescription: return loadRobotDescriptionInput(bytes);
  }
}

}  // namespace pushsim::fuzz
