// Every file under tests/data/fuzz_regressions/TARGET/ goes through TARGET's loader: the
// inputs the fuzzers found (a crash, a hang, an unexpected exception before the fix) and
// hand-made hostile ones. The file name says what is expected:
//   reject_*  the documented bad-input error, whose message names the input file
//   load_*    loads
//   other     either, but nothing else (an other exception type fails; a crash or a hang
//             ends the test program, which ctest reports); open_* are findings not fixed
//             yet, listed in docs/fuzzing.md
// (Invalid UTF-8 in a text value loads by design: the JSON writer escapes it.)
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

// the documented bad-input errors: ScenarioError, and for the URDF path also UrdfError
struct Outcome {
  bool threw = false;
  std::string message;
};

Outcome load(FuzzTarget target, const std::string& bytes) {
  try {
    loadFuzzInput(target, bytes);
  } catch (const engine::ScenarioError& e) {
    return {true, e.what()};
  } catch (const control::UrdfError& e) {
    if (target == FuzzTarget::Urdf) return {true, e.what()};
    throw;  // a scenario must name its key: the URDF's errors arrive as ScenarioError
  }
  return {};
}

void replayAll(FuzzTarget target) {
  const std::vector<fs::path> files = regressionInputs(target);
  ASSERT_FALSE(files.empty()) << "no inputs in tests/data/fuzz_regressions/" << fuzzTargetName(target);
  const std::string input_name = fs::path(fuzzInputPath(target)).filename().string();
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const std::string name = file.filename().string();
    const std::string bytes = readBytes(file);
    Outcome out;
    try {
      out = load(target, bytes);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not the documented bad-input error: " << e.what();
      continue;
    }
    if (startsWith(name, "reject_")) {
      EXPECT_TRUE(out.threw) << "loaded, expected a bad-input error";
      if (out.threw) {
        EXPECT_NE(out.message.find(input_name), std::string::npos) << "the message does not name the file: " << out.message;
      }
    } else if (startsWith(name, "load_")) {
      EXPECT_FALSE(out.threw) << "expected to load: " << out.message;
    }
  }
}

// the fuzzers' first finding: yaml-cpp's LoadAll looped for ever (allocating) on a top-level
// ','; the message must place it, not just end the loop
TEST(FuzzRegressions, TopLevelCommaIsRefusedWhereItStands) {
  for (FuzzTarget target : {FuzzTarget::Scenario, FuzzTarget::SweepSpec}) {
    for (const auto& [text, where] : {std::pair<std::string, std::string>{",a\n", ":1:1: "},
                                      {"\"a\"\n, b\n", ":2:1: "}}) {
      SCOPED_TRACE(text);
      try {
        loadFuzzInput(target, text);
        ADD_FAILURE() << "loaded";
      } catch (const engine::ScenarioError& e) {
        EXPECT_NE(std::string(e.what()).find("fuzz_input.yaml" + where + "malformed YAML: unexpected ','"),
                  std::string::npos)
            << e.what();
      }
    }
  }
}

// found past the fuzzers' 64 KiB inputs, from the slow deep-nesting URDFs they made: tinyxml
// recurses per element and overflowed the stack at about 10^5 levels. Written at run time: the
// file is 7 MB.
TEST(FuzzRegressions, DeeplyNestedUrdfOfAScenarioIsRefused) {
  const fs::path dir = fs::path(fuzzInputPath(FuzzTarget::Scenario)).parent_path();
  const int levels = 1000000;
  std::string xml = "<robot name=\"deep\">\n";
  for (int i = 0; i < levels; ++i) xml += "<a>";
  for (int i = 0; i < levels; ++i) xml += "</a>";
  xml += "</robot>\n";
  writeFuzzFile((dir / "deep.urdf").string(), xml);
  try {
    loadFuzzInput(FuzzTarget::Scenario, "robot:\n  urdf: deep.urdf\n  posture: stand\n");
    ADD_FAILURE() << "loaded";
  } catch (const engine::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("fuzz_input.yaml:2:9: robot.urdf: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("deep.urdf:2: XML elements nested more than 100 levels deep"),
              std::string::npos)
        << e.what();
  }
}

TEST(FuzzRegressions, ScenarioInputs) { replayAll(FuzzTarget::Scenario); }
TEST(FuzzRegressions, UrdfInputs) { replayAll(FuzzTarget::Urdf); }
TEST(FuzzRegressions, PushCsvInputs) { replayAll(FuzzTarget::PushCsv); }
TEST(FuzzRegressions, SweepSpecInputs) { replayAll(FuzzTarget::SweepSpec); }
TEST(FuzzRegressions, RobotDescriptionInputs) { replayAll(FuzzTarget::RobotDescription); }

}  // namespace
}  // namespace pushsim::fuzz
