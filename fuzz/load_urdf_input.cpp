#include "engine/scenario/urdf_input.hpp"
#include "fuzz/fuzz_inputs.hpp"

namespace pushsim::fuzz {

// from memory, the way a scenario's URDF is parsed once read (engine/scenario/urdf_input.hpp)
void loadUrdfInput(std::string_view bytes) {
  (void)engine::parseUrdfInput(bytes, fuzzInputPath(FuzzTarget::Urdf));
}

}  // namespace pushsim::fuzz
