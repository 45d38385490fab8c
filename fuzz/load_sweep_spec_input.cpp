#include "app/sweep/sweep_spec.hpp"
#include "fuzz/fuzz_inputs.hpp"

namespace pushsim::fuzz {

void loadSweepSpecInput(std::string_view bytes) {
  const std::string path = fuzzInputPath(FuzzTarget::SweepSpec);
  writeFuzzFile(path, bytes);
  (void)app::loadSweepSpec(path);
}

}  // namespace pushsim::fuzz
