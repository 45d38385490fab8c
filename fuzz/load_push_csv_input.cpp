#include "engine/scenario/push_csv.hpp"
#include "fuzz/fuzz_inputs.hpp"

namespace pushsim::fuzz {

void loadPushCsvInput(std::string_view bytes) {
  const std::string path = fuzzInputPath(FuzzTarget::PushCsv);
  writeFuzzFile(path, bytes);
  (void)engine::loadPushCsv(path);
}

}  // namespace pushsim::fuzz
