#include "control/model/urdf_parser.hpp"
#include "fuzz/fuzz_inputs.hpp"

namespace pushsim::fuzz {

// from memory: parseUrdfFile() reads the file and calls the same parser
void loadUrdfInput(std::string_view bytes) {
  (void)control::parseUrdfString(bytes, fuzzInputPath(FuzzTarget::Urdf), fuzzMeshDir());
}

}  // namespace pushsim::fuzz
