// Where the fuzzed inputs are written: a private folder shaped like the repository.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "fuzz/fuzz_inputs.hpp"

namespace pushsim::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = PUSHSIM_SOURCE_DIR;

// assets/ and every entry of scenarios/ are links to the shipped ones, and the inputs are
// written beside them, so that a scenario's ../assets/... and data/... and a sweep's
// ../scenarios/... resolve. Per process, because libFuzzer's -jobs and ctest may run several
// at once; removed at exit.
class WorkDir {
 public:
  WorkDir() {
    std::string tmpl = (fs::temp_directory_path() / "pushsim-fuzz-XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("fuzz: mkdtemp failed");
    root_ = tmpl;
    fs::create_directory_symlink(kSource / "assets", root_ / "assets");
    fs::create_directory(root_ / "scenarios");
    fs::create_directory(root_ / "sweeps");
    for (const fs::directory_entry& e : fs::directory_iterator(kSource / "scenarios")) {
      fs::create_symlink(e.path(), root_ / "scenarios" / e.path().filename());
    }
    // the robot description's folder: the shipped humanoid's URDF, postures and meshes beside
    // the input robot.yaml, and the scenario that loads the robot
    const fs::path robot = root_ / "robot", shipped = kSource / "assets" / "humanoid";
    fs::create_directory(robot);
    for (const char* f : {"humanoid.urdf", "postures.yaml", "meshes"}) fs::create_symlink(shipped / f, robot / f);
    std::ofstream(robot / "scenario.yaml") << "robot:\n  urdf: humanoid.urdf\n  posture: stand\nduration: 1.0\n";
  }
  ~WorkDir() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  const fs::path& root() const { return root_; }

 private:
  fs::path root_;
};

const WorkDir& workDir() {
  static const WorkDir dir;
  return dir;
}

}  // namespace

const char* fuzzTargetName(FuzzTarget target) {
  switch (target) {
    case FuzzTarget::Scenario: return "scenario";
    case FuzzTarget::Urdf: return "urdf";
    case FuzzTarget::PushCsv: return "push_csv";
    case FuzzTarget::SweepSpec: return "sweep_spec";
    case FuzzTarget::RobotDescription: return "robot_description";
  }
  return "?";
}

std::string fuzzInputPath(FuzzTarget target) {
  // parsed from memory, beside the shipped robot so that its mesh paths resolve
  if (target == FuzzTarget::Urdf) return (kSource / "assets" / "humanoid" / "fuzz_input.urdf").string();
  const fs::path& root = workDir().root();
  switch (target) {
    case FuzzTarget::Scenario: return (root / "scenarios" / "fuzz_input.yaml").string();
    case FuzzTarget::PushCsv: return (root / "fuzz_input.csv").string();
    case FuzzTarget::SweepSpec: return (root / "sweeps" / "fuzz_input.yaml").string();
    case FuzzTarget::RobotDescription: return (root / "robot" / "robot.yaml").string();
    case FuzzTarget::Urdf: break;
  }
  return "?";
}

void writeFuzzFile(const std::string& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("fuzz: cannot write " + path);
}

}  // namespace pushsim::fuzz
