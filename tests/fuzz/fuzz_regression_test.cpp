// Every file under tests/data/fuzz_regressions/TARGET/ goes through TARGET's loader: the
// inputs the fuzzers found (a crash, a hang, an unexpected exception before the fix) and
// hand-made hostile ones. The file name says what is expected:
//   reject_*  the documented bad-input error, whose message names the input file
//   load_*    loads
//   other     either, but nothing else (an other exception type fails; a crash or a hang
//             ends the test program, which ctest reports)
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "control/model/urdf_parser.hpp"
#include "engine/scenario/scenario_error.hpp"
#include "fuzz/fuzz_inputs.hpp"

namespace pushsim::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> regressionInputs(FuzzTarget target) {
  const fs::path dir = fs::path(PUSHSIM_SOURCE_DIR) / "tests/data/fuzz_regressions" / fuzzTargetName(target);
  std::vector<fs::path> files;
  if (fs::is_directory(dir)) {
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
      if (e.is_regular_file()) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// the error the target documents; its message, or "" when the input loaded
template <class Error>
std::string loadMessage(FuzzTarget target, const std::string& bytes, bool& threw) {
  threw = false;
  try {
    loadFuzzInput(target, bytes);
  } catch (const Error& e) {
    threw = true;
    return e.what();
  }
  return "";
}

void replayAll(FuzzTarget target) {
  const std::vector<fs::path> files = regressionInputs(target);
  ASSERT_FALSE(files.empty()) << "no inputs in tests/data/fuzz_regressions/" << fuzzTargetName(target);
  const std::string input_name = fs::path(fuzzInputPath(target)).filename().string();
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const std::string name = file.filename().string();
    const std::string bytes = readBytes(file);
    bool threw = false;
    std::string message;
    try {
      message = target == FuzzTarget::Urdf ? loadMessage<control::UrdfError>(target, bytes, threw)
                                            : loadMessage<engine::ScenarioError>(target, bytes, threw);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not the documented bad-input error: " << e.what();
      continue;
    }
    if (startsWith(name, "reject_")) {
      EXPECT_TRUE(threw) << "loaded, expected a bad-input error";
      if (threw) EXPECT_NE(message.find(input_name), std::string::npos) << "the message does not name the file: " << message;
    } else if (startsWith(name, "load_")) {
      EXPECT_FALSE(threw) << "expected to load: " << message;
    }
  }
}

TEST(FuzzRegressions, ScenarioInputs) { replayAll(FuzzTarget::Scenario); }
TEST(FuzzRegressions, UrdfInputs) { replayAll(FuzzTarget::Urdf); }
TEST(FuzzRegressions, PushCsvInputs) { replayAll(FuzzTarget::PushCsv); }
TEST(FuzzRegressions, SweepSpecInputs) { replayAll(FuzzTarget::SweepSpec); }

}  // namespace
}  // namespace pushsim::fuzz
