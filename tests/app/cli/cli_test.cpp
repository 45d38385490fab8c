// The pushsim executable as a user meets it: exit codes, messages and output files.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/temp_dir.hpp"

namespace pushsim {
namespace {

using testing::readFile;
using testing::sourcePath;
using testing::TempDir;

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// a shell command's exit code (-1 if it did not exit, e.g. killed) and output
Outcome runCommand(const std::string& cmd) {
  Outcome out;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.output.append(buf.data(), n);
  const int status = ::pclose(pipe);
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

Outcome runPushsim(const std::string& args) { return runCommand(std::string(PUSHSIM_BINARY) + " " + args + " 2>&1"); }

TEST(Cli, HelpListsTheSubcommands) {
  const Outcome o = runPushsim("--help");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_NE(o.output.find("run"), std::string::npos);
}

TEST(Cli, BadScenarioExitsWithTwoAndNamesTheKey) {
  TempDir dir;
  const std::string yaml = dir.write(
      "bad.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                      "\nworld:\n  dt: -1\n");
  const Outcome o = runPushsim("run " + yaml + " --out " + (dir.path() / "out").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("bad.yaml:4:7: world.dt"), std::string::npos) << o.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "summary.json"));
}

TEST(Cli, MissingScenarioFileExitsWithTwo) {
  EXPECT_EQ(runPushsim("run /nonexistent/scenario.yaml").exit_code, 2);
}

TEST(Cli, UnknownOptionExitsWithTwo) {
  EXPECT_EQ(runPushsim("run " + sourcePath("scenarios/stand.yaml") + " --frobnicate").exit_code, 2);
}

TEST(Cli, AFallIsAResultNotAnError) {
  TempDir dir;
  // a 400 N shove for 0.2 s topples the PD-controlled robot
  const std::string yaml = dir.write(
      "fall.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                       "\nduration: 3\npushes:\n  - {link: chest, start: 0.2, direction: [1, 0, 0], "
                       "force: 400, duration: 0.2}\nfall: {continue_after: 0.2}\n");
  const Outcome o = runPushsim("run " + yaml + " -q --out " + (dir.path() / "out").string());
  EXPECT_EQ(o.exit_code, 0) << o.output;
  const std::string summary = readFile((dir.path() / "out" / "summary.json").string());
  EXPECT_NE(summary.find("\"fell\": true"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"status\": \"fell\""), std::string::npos) << summary;
}

TEST(Cli, RunWritesTheOutputsAtomically) {
  TempDir dir;
  const std::string yaml = dir.write(
      "short.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                        "\nduration: 0.3\n");
  const Outcome o = runPushsim("run " + yaml + " --out " + (dir.path() / "out").string());
  EXPECT_EQ(o.exit_code, 0) << o.output;
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path() / "out")) {
    ++files;
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos);
  }
  EXPECT_EQ(files, 2);
}

TEST(Cli, RunWritesAVideoThatFfprobeReads) {
  TempDir dir;
  const std::string yaml = dir.write(
      "short.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                        "\nduration: 0.5\n");
  // inside the run's output folder, which does not exist yet, as scripts/run.sh does
  const std::string video = (dir.path() / "out" / "video.mp4").string();
  const Outcome o = runPushsim("run " + yaml + " -q --out " + (dir.path() / "out").string() +
                               " --video " + video + " --fps 20 --width 320 --height 180");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  FILE* probe = ::popen(("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                         "stream=nb_read_frames,width,height,pix_fmt -of csv=p=0 " + video)
                            .c_str(), "r");
  ASSERT_NE(probe, nullptr);
  char buf[256] = {};
  const std::size_t n = std::fread(buf, 1, sizeof(buf) - 1, probe);
  ::pclose(probe);
  // frames at 0, 0.05, ..., 0.5 s
  EXPECT_EQ(std::string(buf, n), "320,180,yuv420p,11\n");
}

TEST(Cli, ScreenshotWritesAPng) {
  TempDir dir;
  const std::string png = (dir.path() / "s.png").string();
  const Outcome o = runPushsim("screenshot " + sourcePath("scenarios/wall_push.yaml") +
                               " --at 0.1 --width 320 --height 180 --out " + png);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string bytes = readFile(png);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_EQ(runPushsim("screenshot " + sourcePath("scenarios/wall_push.yaml") +
                       " --at 99 --out " + png).exit_code, 2);
}

// `gains`: K as CSV (one row per joint, 2 nv gain columns) and the two heatmaps, with the norms
TEST(Cli, GainsWritesTheMatrixTheHeatmapsAndTheNorms) {
  const TempDir dir;
  const Outcome o = runPushsim("gains " + sourcePath("scenarios/lqr_stand.yaml") + " --out " +
                               (dir.path() / "g").string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("Frobenius norms: ||K|| = "), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("PD-diag ||[kp kd]|| = "), std::string::npos) << o.output;
  const std::string csv = readFile((dir.path() / "g" / "K.csv").string());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 31);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 2 * 37);
  for (const char* png : {"K_position.png", "K_velocity.png"}) {
    EXPECT_EQ(readFile((dir.path() / "g" / png).string()).substr(1, 3), "PNG") << png;
  }
}

// `gains` with one-foot recovery on: the one-foot gain sets too, and the Frobenius distances
// of thesis sec. 4.3, measured: the contact state moves the gains far more than the pose
TEST(Cli, GainsWritesTheOneFootGainSetsAndTheirDistances) {
  const TempDir dir;
  const Outcome o = runPushsim("gains " + sourcePath("scenarios/lqr_push_sideways.yaml") + " --out " +
                               (dir.path() / "g").string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const char* stem : {"K_left_stance", "K_right_stance"}) {
    const std::string csv = readFile((dir.path() / "g" / (std::string(stem) + ".csv")).string());
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 31) << stem;
    EXPECT_EQ(readFile((dir.path() / "g" / (std::string(stem) + "_position.png")).string()).substr(1, 3), "PNG");
  }
  for (const char* side : {"left stance", "right stance"}) {
    const std::size_t at = o.output.find(side);
    ASSERT_NE(at, std::string::npos) << o.output;
    const std::string line = o.output.substr(at, o.output.find('\n', at) - at);
    const std::size_t c = line.find("double-support K: ");
    const std::size_t p = line.find("sideways: ");
    ASSERT_NE(c, std::string::npos) << line;
    ASSERT_NE(p, std::string::npos) << line;
    const double contact = std::stod(line.substr(c + 18)), pose = std::stod(line.substr(p + 10));
    EXPECT_GT(pose, 0.0) << line;
    EXPECT_GT(contact, 5.0 * pose) << line;
  }
}

// `maxpush`: a coarse bisection from behind brackets the limit above the 15 N s the push test
// recovers, below the capture-point bound it prints; a bad direction is bad input
TEST(Cli, MaxPushBracketsTheLimitAndWritesCsv) {
  const TempDir dir;
  const std::string csv_path = (dir.path() / "mp.csv").string();
  const Outcome o = runPushsim("maxpush " + sourcePath("scenarios/lqr_push_double_support.yaml") +
                               " --dir x --duration 0.1 --max-impulse 30 --tolerance 8 --threads 2 --out " +
                               csv_path);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string csv = readFile(csv_path);
  const std::string row = csv.substr(csv.find('\n') + 1);
  ASSERT_EQ(row.rfind("lqr_push_double_support,lqr_momentum,+x,0.1,", 0), 0u) << csv;
  std::vector<double> v;
  std::size_t pos = 0;
  for (int k = 0; k < 12; ++k) {
    const std::size_t next = row.find_first_of(",\n", pos);
    v.push_back(k < 3 ? 0.0 : std::stod(row.substr(pos, next - pos)));
    pos = next + 1;
  }
  EXPECT_GE(v[4], 15.0);               // recovered
  EXPECT_GT(v[5], v[4]);               // failed above it
  EXPECT_LE(v[5] - v[4], 8.0 + 1e-9);  // bracket within the tolerance
  // posture stand_centered: the CoM projects 0.04 m ahead of the ankles, the toe edge is
  // 0.15 m ahead of them, so d = 0.11 m and the bound is m sqrt(g / z_c) d
  EXPECT_NEAR(v[9], 0.11, 1e-6);
  EXPECT_NEAR(v[8], 62.5 * std::sqrt(9.81 / 0.78) * 0.11, 1e-3);
  EXPECT_EQ(runPushsim("maxpush " + sourcePath("scenarios/lqr_push_double_support.yaml") +
                       " --dir z").exit_code, 2);
}

// `maxpush --scan N`: the first round tries 0 and N impulses evenly up to the maximum, so a
// failure below a lucky success is found (a tolerance as wide as the range stops after it)
TEST(Cli, MaxPushScanSetsTheFirstRound) {
  const TempDir dir;
  const std::string trials = (dir.path() / "trials.csv").string();
  const Outcome o = runPushsim("maxpush " + sourcePath("scenarios/stand.yaml") +
                               " --dir x --max-impulse 30 --tolerance 30 --settle 0.5 --scan 5 --threads 2 -q --trials " +
                               trials);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string csv = readFile(trials);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7) << csv;  // header + 6 trials
  for (const char* impulse : {",+x,0,", ",+x,6,", ",+x,12,", ",+x,18,", ",+x,24,", ",+x,30,"}) {
    EXPECT_NE(csv.find(impulse), std::string::npos) << impulse << "\n" << csv;
  }
  EXPECT_EQ(runPushsim("maxpush " + sourcePath("scenarios/stand.yaml") + " --scan -1").exit_code, 2);
}

// a scenario's name is its file's, which may hold a comma or a quote: its CSV cell is quoted
// (RFC 4180), so the columns after it stay where the header says
TEST(Cli, MaxPushQuotesAScenarioNameThatHoldsAComma) {
  const TempDir dir;
  std::string yaml = readFile(sourcePath("scenarios/stand.yaml"));
  for (std::size_t at = yaml.find("../assets/"); at != std::string::npos; at = yaml.find("../assets/", at)) {
    yaml.replace(at, 10, sourcePath("assets") + "/");
  }
  const std::string scenario = dir.write("walk, \"fast\".yaml", yaml);
  const std::string csv_path = (dir.path() / "mp.csv").string();
  const Outcome o = runPushsim("maxpush '" + scenario + "' --dir x --max-impulse 30 --tolerance 30 --settle 0.5 "
                               "--scan 1 --threads 2 -q --out " + csv_path);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string csv = readFile(csv_path);
  const std::string row = csv.substr(csv.find('\n') + 1);
  EXPECT_EQ(row.rfind("\"walk, \"\"fast\"\"\",pd_posture,+x,0.1,", 0), 0u) << csv;
}

// the diagonals are directions of their own, named in the CSV; an unknown one is bad input
TEST(Cli, MaxPushDiagonalDirectionsUseTheHull) {
  const TempDir dir;
  const std::string out = (dir.path() / "mp.csv").string();
  const Outcome o = runPushsim("maxpush " + sourcePath("scenarios/stand.yaml") +
                               " --dir x+y --dir -x-y --max-impulse 2 --tolerance 2 --settle 0.5 --threads 2 -q --out " + out);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string csv = readFile(out);
  EXPECT_NE(csv.find(",+x+y,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",-x-y,"), std::string::npos) << csv;
  EXPECT_EQ(runPushsim("maxpush " + sourcePath("scenarios/stand.yaml") + " --dir x+z").exit_code, 2);
}

// a gait that breaks its rules is bad input: exit 2 with the file, line, column and key
TEST(Cli, BadGaitExitsWithTwoAndNamesTheKey) {
  TempDir dir;
  const std::string head = "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                           "\n  posture: stand_centered\nworld:\n  wall:\n    position: [0.0, 0.65, 1.0]\n"
                           "controller:\n  type: walking_lqr\ngait:\n  pattern: in_place\n  steps: 4\n";
  const std::string negative = dir.write("negative.yaml", head + "  single_support: -0.5\n");
  Outcome o = runPushsim("run " + negative + " --out " + (dir.path() / "a").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("negative.yaml:12:19: gait.single_support"), std::string::npos) << o.output;

  // a step list whose second step lands 0.3 m from the wall's face (clearance 0.35 m)
  const std::string list =
      "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
      "\n  posture: stand_centered\nworld:\n  wall:\n    position: [0.0, 0.65, 1.0]\n"
      "controller:\n  type: walking_lqr\ngait:\n  pattern: list\n  steps:\n"
      "    - {side: right, x: 0.1, y: -0.1}\n    - {side: left, x: 0.2, y: 0.3}\n";
  o = runPushsim("run " + dir.write("wall.yaml", list) + " --out " + (dir.path() / "b").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("wall.yaml:13:7: gait.steps[1]"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("wall"), std::string::npos) << o.output;

  // a gait without the walking controller says which controller it needs
  const std::string standing = dir.write(
      "standing.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                           "\ngait:\n  pattern: in_place\n  steps: 2\n");
  o = runPushsim("run " + standing + " --out " + (dir.path() / "c").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("walking_lqr"), std::string::npos) << o.output;
}

// a walking run writes its footsteps and summary figures; plot draws its columns and names a
// missing one; gains writes the library's distance matrix
TEST(Cli, WalkingRunFootstepsPlotAndGainLibrary) {
  TempDir dir;
  const std::string yaml = dir.write(
      "walk.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                       "\n  posture: stand_centered\nworld:\n  wall: {enabled: false}\nduration: 2.5\n"
                       "gait:\n  pattern: in_place\n  steps: 1\n  start: 0.2\n  initial_double_support: 0.5\n"
                       "controller:\n  type: walking_lqr\n  poses_per_contact: 1\n");
  const std::string out = (dir.path() / "run").string();
  Outcome o = runPushsim("run " + yaml + " --out " + out);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string summary = readFile(out + "/summary.json");
  EXPECT_NE(summary.find("\"walking\": {\n    \"steps_planned\": 1,\n    \"steps_landed\": 1,"), std::string::npos)
      << summary;
  const std::string feet = readFile(out + "/footsteps.csv");
  EXPECT_EQ(feet.substr(0, feet.find('\n')), "step,side,x,y,yaw,length,width,t_touchdown");
  EXPECT_EQ(std::count(feet.begin(), feet.end(), '\n'), 1 + 2 + 1);  // header, two start soles, one step

  const std::string png = (dir.path() / "zmp.png").string();
  o = runPushsim("plot " + out + "/log.csv --out " + png + " --y zmp_y,ctl_zmp_ref_y --footsteps " + out +
                 "/footsteps.csv");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_EQ(readFile(png).substr(1, 3), "PNG");
  o = runPushsim("plot " + out + "/log.csv --out " + png + " --y no_such_column");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("log.csv: no column 'no_such_column'"), std::string::npos) << o.output;

  o = runPushsim("gains " + yaml + " --out " + (dir.path() / "gains").string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string d = readFile((dir.path() / "gains" / "gain_distances.csv").string());
  // three sets (double, left, right), each at zero distance from itself
  EXPECT_EQ(std::count(d.begin(), d.end(), '\n'), 4);
  EXPECT_NE(d.find("0,\"double, CoM +0.000 m lateral\",double,0,"), std::string::npos) << d;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "gains" / "gain_distances.png"));
}

// numbers that would run forever or mean nothing are refused before anything runs (issue 18)
TEST(Cli, NonFiniteTimesAndEmptyOutputsAreBadInput) {
  TempDir dir;
  const std::string stand = sourcePath("scenarios/stand.yaml");
  for (const std::string args : {"--duration inf", "--start inf", "--settle nan", "--com-tolerance -1",
                                  "--com-tolerance nan", "--max-impulse inf", "--tolerance 0"}) {
    const Outcome o = runPushsim("maxpush " + stand + " --dir x " + args);
    EXPECT_EQ(o.exit_code, 2) << args << "\n" << o.output;
    const std::string option = args.substr(0, args.find(' '));
    EXPECT_NE(o.output.find(option + " must be finite"), std::string::npos) << args << "\n" << o.output;
  }
  Outcome o = runPushsim("screenshot " + stand + " --at nan --out " + (dir.path() / "a.png").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("--at: must be a finite time"), std::string::npos) << o.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "a.png"));
  o = runPushsim("run " + stand + " --out \"\"");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("--out: an output folder is required"), std::string::npos) << o.output;
  const std::string tiny = dir.write(
      "tiny.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") + "\nworld:\n  dt: 1e-7\n");
  o = runPushsim("run " + tiny + " --out " + (dir.path() / "out").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("tiny.yaml:4:7: world.dt: must be a period in [1e-5, 0.05] s"), std::string::npos)
      << o.output;
}

// an output path that exists and is not a regular file is refused before the run, never
// replaced (issue 18: a FIFO or device node was renamed over; a folder as log.csv was found
// only after the whole run)
TEST(Cli, OutputsOverSpecialFilesAreRefusedBeforeTheRun) {
  TempDir dir;
  const std::string stand = sourcePath("scenarios/stand.yaml");
  const std::filesystem::path fifo = dir.path() / "pipe.mp4";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  Outcome o = runPushsim("run " + stand + " --out " + (dir.path() / "a").string() + " --video " + fifo.string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("pipe.mp4' exists and is not a regular file"), std::string::npos) << o.output;
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  std::filesystem::create_directories(dir.path() / "b" / "log.csv");
  o = runPushsim("run " + stand + " --out " + (dir.path() / "b").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("log.csv' exists and is a folder"), std::string::npos) << o.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "b" / "summary.json"));
  o = runPushsim("run " + stand + " --out " + fifo.string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("exists and is not a folder"), std::string::npos) << o.output;
  o = runPushsim("screenshot " + stand + " --at 0 --out " + fifo.string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
}

// every output path that cannot be written is bad input naming the path and its option,
// found before the simulation starts (issue 18: under a file, in /proc or too long it was an
// "internal failure" at the start or after the whole run; --video onto a folder ended with
// "...: Success")
TEST(Cli, UnwritableOutputPathsAreBadInputNamedWithTheirOption) {
  TempDir dir;
  const std::string stand = sourcePath("scenarios/stand.yaml");
  const std::string file = dir.write("file.txt", "a file\n");
  const std::string long_name = (dir.path() / std::string(300, 'a')).string();
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"run " + stand + " --out " + file + "/out", "--out: '" + file + "/out' cannot be made as a folder"},
      {"run " + stand + " --out /proc/pushsim_out", "--out: '/proc/pushsim_out' cannot be made as a folder"},
      {"run " + stand + " --out " + long_name, "--out: '" + long_name + "' cannot be made as a folder"},
      {"run " + stand + " --out " + (dir.path() / "a").string() + " --video " + dir.path().string(),
       "--video: output '" + dir.path().string() + "' exists and is a folder"},
      {"run " + stand + " --out " + (dir.path() / "b").string() + " --frames " + file,
       "--frames: '" + file + "' exists and is not a folder"},
      {"screenshot " + stand + " --at 10 --out /proc/shot.png", "--out: '/proc/shot.png' cannot be written"},
      {"maxpush " + stand + " --dir x --out /proc/max.csv", "--out: '/proc/max.csv' cannot be written"},
      {"maxpush " + stand + " --dir x --trials " + file + "/t.csv", "--trials: '" + file + "' (the folder of 't.csv') exists and is not a folder"},
      {"gains " + sourcePath("scenarios/lqr_stand.yaml") + " --out " + file, "--out: '" + file + "' exists and is not a folder"},
  };
  for (const Case& c : cases) {
    const Outcome o = runPushsim(c.args);
    EXPECT_EQ(o.exit_code, 2) << c.args << "\n" << o.output;
    EXPECT_NE(o.output.find(c.message), std::string::npos) << c.args << "\n" << o.output;
    EXPECT_EQ(o.output.find("internal failure"), std::string::npos) << c.args << "\n" << o.output;
  }
  EXPECT_EQ(readFile(file), "a file\n");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "a" / "log.csv"));
}

// a device node as the output is refused and stays a device (issue 18: run as root,
// screenshot --out replaced a character device with a PNG); mknod needs root
TEST(Cli, ACharacterDeviceAsOutputIsNeverReplaced) {
  if (::geteuid() != 0) GTEST_SKIP() << "making a device node needs root";
  TempDir dir;
  const std::filesystem::path device = dir.path() / "null.png";
  ASSERT_EQ(::mknod(device.c_str(), S_IFCHR | 0600, ::makedev(1, 3)), 0);
  const std::string stand = sourcePath("scenarios/stand.yaml");
  Outcome o = runPushsim("screenshot " + stand + " --at 0 --out " + device.string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("--out: output '" + device.string() + "' exists and is not a regular file"), std::string::npos)
      << o.output;
  o = runPushsim("run " + stand + " --out " + (dir.path() / "out").string() + " --video " + device.string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("--video: output '" + device.string() + "' exists and is not a regular file"), std::string::npos)
      << o.output;
  EXPECT_TRUE(std::filesystem::is_character_file(device));
}

// a controller design that fails is bad input naming the scenario, in gains as in run
// (issue 18: gains said "internal failure", exit 1)
TEST(Cli, AFailedDesignIsBadInputInEveryCommand) {
  TempDir dir;
  // sampled every 50 ms, the LQR's closed loop is unstable
  const std::string yaml = dir.write("slow.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                                                      "\nworld:\n  dt: 0.05\ncontroller:\n  type: lqr_momentum\n");
  for (const std::string command : {"gains", "run"}) {
    const Outcome o = runPushsim(command + " " + yaml + " --out " + (dir.path() / command).string());
    EXPECT_EQ(o.exit_code, 2) << command << "\n" << o.output;
    EXPECT_NE(o.output.find("slow.yaml: controller: "), std::string::npos) << command << "\n" << o.output;
    EXPECT_NE(o.output.find("LQR design failed (sampled_unstable)"), std::string::npos) << command << "\n" << o.output;
  }
}

// an event whose redesign fails ends the run with a status and the outputs so far (issue 18:
// it threw out of SimLoop::tick and left no summary.json); it is bad input, exit 2
TEST(Cli, AFailedEventEndsTheRunWithItsStatus) {
  TempDir dir;
  // R_acc 0 with R 1e-4: stable in continuous time, not sampled at 1 kHz
  const std::string yaml = dir.write("ev.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                                                    "\nduration: 1\ncontroller:\n  type: lqr_momentum\nevents:\n"
                                                    "  - {t: 0.2, controller: {R_acc: 0, R: 1e-4}}\n");
  Outcome o = runPushsim("run " + yaml + " -q --out " + (dir.path() / "out").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("ev.yaml: the event at t = 0.2 s: lqr_momentum: LQR design failed (sampled_unstable)"),
            std::string::npos) << o.output;
  const std::string summary = readFile((dir.path() / "out" / "summary.json").string());
  EXPECT_NE(summary.find("\"status\": \"event_failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"error\": \"the event at t = 0.2 s: "), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"ticks\": 200,"), std::string::npos) << summary;
  const std::string log = readFile((dir.path() / "out" / "log.csv").string());
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1 + 200);  // the header and the ticks before the event
  o = runPushsim("maxpush " + yaml + " --dir x --start 0.5 --settle 0.2 --max-impulse 2 --tolerance 1 --scan 1 -q");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("ev.yaml: the event at t = 0.2 s: "), std::string::npos) << o.output;
}

// a signal stops a run at the next tick: log.csv up to there, summary.json "interrupted", the
// video closed so that it plays, and the shell's exit code (128 + the signal). The run gets its
// own process group and the signal goes to the group, as a Ctrl-C on a terminal does (ffmpeg
// too). It is sent once the log being written holds 1 MB (about 400 ticks), not after a fixed
// wall-clock time: on a starved machine 3 s were once too few for 100 ticks
TEST(Cli, ASignalEndsTheRunWithItsOutputsAndTheShellsExitCode) {
  TempDir dir;
  const std::string yaml = dir.write("long.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                                                      "\n  posture: stand\nduration: 600.0\ncontroller:\n  type: lqr_momentum\n");
  for (const auto& [signal, code] : {std::pair<std::string, int>{"INT", 130}, {"TERM", 143}}) {
    const std::filesystem::path out = dir.path() / signal;
    const std::string video = signal == "INT" ? " --video " + (out / "v.mp4").string() : "";
    // 600 s at 1 kHz is a log of 2.3 GB: allowed, as the run is stopped long before
    // at most 120 s of waiting: a run that writes nothing fails the log's check below
    const std::string cmd = "setsid " + std::string(PUSHSIM_BINARY) + " run " + yaml + " --allow-large --out " +
                            out.string() + video + " 2>&1 & pid=$!; n=0; while [ $n -lt 1200 ]; do " +
                            "[ \"$(cat " + out.string() + "/.log.csv.tmp.* 2>/dev/null | wc -c)\" -gt 1000000 ] && break; " +
                            "sleep 0.1; n=$((n + 1)); done; kill -s " + signal + " -- -$pid; wait $pid";
    const Outcome o = runCommand(cmd);
    const std::string& output = o.output;
    EXPECT_EQ(o.exit_code, code) << output;
    EXPECT_NE(output.find("interrupted by signal"), std::string::npos) << output;
    const std::string summary = readFile(out / "summary.json");
    EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
    const std::string log = readFile(out / "log.csv");
    EXPECT_GT(std::count(log.begin(), log.end(), '\n'), 100) << signal;
    for (const auto& f : std::filesystem::directory_iterator(out)) {
      EXPECT_EQ(f.path().string().find(".tmp"), std::string::npos) << "a temporary file is left: " << f.path();
    }
    if (!video.empty()) {
      // the MP4 is complete: ffprobe reads its duration
      const std::string probe = "ffprobe -v error -show_entries format=duration -of csv=p=0 " + (out / "v.mp4").string();
      FILE* p = ::popen(probe.c_str(), "r");
      ASSERT_NE(p, nullptr);
      double duration = 0.0;
      EXPECT_EQ(std::fscanf(p, "%lf", &duration), 1);
      ::pclose(p);
      EXPECT_GT(duration, 0.1);
    }
  }
}

// maxpush interrupted: the trials in flight stop, the directions finished are written (none
// here: each trial lasts 600 s), and it exits as a shell does, promptly
TEST(Cli, ASignalEndsAMaxpushSearchWithTheDirectionsDone) {
  TempDir dir;
  const std::string yaml = dir.write("long.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                                                      "\n  posture: stand\nduration: 1.0\ncontroller:\n  type: lqr_momentum\n");
  const std::filesystem::path out = dir.path() / "maxpush.csv";
  const auto t0 = std::chrono::steady_clock::now();
  const std::string cmd = "timeout --preserve-status -s INT 3 " + std::string(PUSHSIM_BINARY) + " maxpush " + yaml +
                          " --dir all --settle 600 --out " + out.string() + " -q 2>&1";
  const Outcome o = runCommand(cmd);
  const std::string& output = o.output;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(o.exit_code, 130) << output;
  EXPECT_NE(output.find("interrupted by signal 2 in direction +x"), std::string::npos) << output;
  const std::string csv = readFile(out);
  EXPECT_EQ(csv.rfind("scenario,controller,direction,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1) << csv;  // the header alone
  EXPECT_LT(seconds, 60.0) << "the 600 s trials did not stop";
}

// a screenshot far into a scenario runs the simulation there first: a signal stops it, and no
// image is left, whole or partial
TEST(Cli, ASignalEndsAScreenshotWithoutAnImage) {
  TempDir dir;
  const std::string yaml = dir.write("long.yaml", "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                                                      "\n  posture: stand\nduration: 600.0\ncontroller:\n  type: lqr_momentum\n");
  const std::filesystem::path png = dir.path() / "late.png";
  const Outcome o = runCommand("timeout --preserve-status -s INT 3 " + std::string(PUSHSIM_BINARY) + " screenshot " +
                               yaml + " --at 590 --out " + png.string() + " 2>&1");
  EXPECT_EQ(o.exit_code, 130) << o.output;
  EXPECT_NE(o.output.find("interrupted by signal 2 at t = "), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("late.png is not written"), std::string::npos) << o.output;
  for (const auto& f : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(f.path().extension(), ".yaml") << "left behind: " << f.path();
  }
}

// a run that would write tens of GB of log or render for hours is refused before it starts,
// with the estimate and the keys; --allow-large lets it go
TEST(Cli, ARunBeyondTheOutputLimitsIsRefusedUpFront) {
  TempDir dir;
  // standing for hours: a robot that fell would end the run long before
  const std::string robot = "robot:\n  urdf: " + sourcePath("assets/humanoid/humanoid.urdf") +
                            "\n  posture: stand\ncontroller:\n  type: lqr_momentum\n";
  const std::string hours = dir.write("hours.yaml", robot + "duration: 36000.0\n");
  const auto t0 = std::chrono::steady_clock::now();
  Outcome o = runPushsim("run " + hours + " --out " + (dir.path() / "a").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("hours.yaml: duration 3.6e+04 s at world.dt 0.001 s and output.log_every 1: 36000000 log rows"),
            std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("raise output.log_every, shorten duration or set output.log: false"), std::string::npos)
      << o.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "a" / "log.csv"));

  const std::string film = dir.write("film.yaml", robot + "duration: 3600.0\noutput: {log: false}\n");
  o = runPushsim("run " + film + " --out " + (dir.path() / "b").string() + " --video " +
                 (dir.path() / "b" / "v.mp4").string() + " --width 3840 --height 2160");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("--fps, --width, --height: 3.6e+03 s of video is 108001 frames"), std::string::npos)
      << o.output;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 60.0)
      << "refused only after simulating";

  // allowed: it starts (and is stopped here)
  o = runCommand("timeout --preserve-status -s INT 2 " + std::string(PUSHSIM_BINARY) + " run " + hours +
                 " --allow-large -q --out " + (dir.path() / "c").string() + " 2>&1");
  EXPECT_EQ(o.exit_code, 130) << o.output;
}

}  // namespace
}  // namespace pushsim

namespace pushsim {
namespace {

// `pushsim pose`: writes the posture, refuses the same name without --force, and bad input
// is exit 2 with the file or option named
TEST(Cli, PoseWritesANamedPostureAndRefusesToOverwriteItWithoutForce) {
  TempDir dir;
  const std::string postures = dir.write("postures.yaml", readFile(sourcePath("assets/jvrc1/urdf/postures.yaml")));
  const std::string urdf = sourcePath("assets/jvrc1/urdf/jvrc1.urdf");
  const std::string args = "pose " + urdf + " --postures " + postures + " --name low --height 0.7";
  Outcome o = runPushsim(args);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("wrote posture 'low' into " + postures), std::string::npos) << o.output;
  EXPECT_NE(o.output.find(", 0.700000]"), std::string::npos) << o.output;  // the CoM height
  const std::string written = readFile(postures);
  EXPECT_NE(written.find("\n  low:\n"), std::string::npos);
  EXPECT_NE(written.find("\n  stand:\n"), std::string::npos);

  o = runPushsim(args);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find(postures + ":"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("postures.low: a posture of this name exists already"), std::string::npos) << o.output;
  EXPECT_EQ(readFile(postures), written);

  o = runPushsim("pose " + urdf + " --postures " + postures + " --name low --height 0.72 --force");
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(readFile(postures), written);

  o = runPushsim("pose " + urdf + " --postures " + postures + " --name other");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("exactly one of --height"), std::string::npos) << o.output;
  o = runPushsim("pose " + urdf + " --postures " + postures + " --name other --knee 0.5 --from nowhere");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("no posture named 'nowhere'"), std::string::npos) << o.output;
}

}  // namespace
}  // namespace pushsim
