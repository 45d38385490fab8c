// `pushsim sweep`, `sweep-merge` and `sweep-plot` as a user meets them: the same results
// whatever the layout (threads, shards, GNU parallel, an interrupted run resumed), and bad
// input named and refused with exit code 2.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/temp_dir.hpp"

extern char** environ;

namespace pushsim {
namespace {

namespace fs = std::filesystem;
using testing::readFile;
using testing::sourcePath;
using testing::TempDir;

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Outcome shell(const std::string& cmd) {
  Outcome out;
  FILE* pipe = ::popen((cmd + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.output.append(buf.data(), n);
  const int status = ::pclose(pipe);
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

Outcome pushsim(const std::string& args) { return shell(std::string(PUSHSIM_BINARY) + " " + args); }

// 8 short runs of the LQR pushed on the torso: 4 directions x 2 impulses, 0.6 s each
std::string tinySpec(const TempDir& dir, const std::string& duration = "0.6") {
  return dir.write("tiny.yaml",
                   "scenario: " + sourcePath("scenarios/lqr_push_double_support.yaml") +
                       "\nset: {duration: " + duration + "}\n"
                       "outputs: [fell, max_com_deviation, \"pushes[0].impulse_norm\"]\n"
                       "axes:\n"
                       "  - {key: push.direction, range: {from: 0, to: 270, step: 90}}\n"
                       "  - {key: push.magnitude, values: [3, 9]}\n"
                       "  - {key: push.start, values: [0.1]}\n");
}

// results.csv without its last column (wall_time, the one that differs between equal runs)
std::string withoutTiming(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

TEST(SweepCli, WritesOneRowPerCaseAndAManifest) {
  const TempDir dir;
  const std::string out = (dir.path() / "out").string();
  const Outcome o = pushsim("sweep " + tinySpec(dir) + " --out " + out + " --jobs 2");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string csv = readFile(out + "/results.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "case,push.direction,push.magnitude,push.start,outcome,fell,max_com_deviation,pushes[0].impulse_norm,wall_time");
  ASSERT_EQ(lines(csv), 9u) << csv;
  // case 3 is direction 90 deg, 9 N s; the impulse delivered is the one asked for
  const std::string row3 = csv.substr(csv.find("\n3,") + 1);
  EXPECT_EQ(row3.rfind("3,90,9,0.1,completed,false,", 0), 0u) << csv;
  const std::string manifest = readFile(out + "/manifest.json");
  for (const char* field : {"\"spec_hash\": \"", "\"scenario_hash\": \"", "\"pushsim_version\": \"", "\"case_count\": 8"}) {
    EXPECT_NE(manifest.find(field), std::string::npos) << field << "\n" << manifest;
  }
  // off a terminal, a line per finished case
  EXPECT_NE(o.output.find("sweep: case=7 outcome=completed"), std::string::npos) << o.output;
}

TEST(SweepCli, ThreadsAndShardsGiveTheSameResults) {
  const TempDir dir;
  const std::string spec = tinySpec(dir);
  const std::string root = dir.path().string();
  ASSERT_EQ(pushsim("sweep " + spec + " -q --out " + root + "/j1 --jobs 1").exit_code, 0);
  ASSERT_EQ(pushsim("sweep " + spec + " -q --out " + root + "/j2 --jobs 2").exit_code, 0);
  std::string shards;
  for (int i = 0; i < 4; ++i) {
    const std::string d = root + "/s" + std::to_string(i);
    const Outcome o = pushsim("sweep " + spec + " -q --out " + d + " --shard " + std::to_string(i) + "/4");
    ASSERT_EQ(o.exit_code, 0) << o.output;
    EXPECT_EQ(lines(readFile(d + "/results.csv")), 3u);  // header + 2 of the 8 cases
    shards += " " + d;
  }
  const Outcome merge = pushsim("sweep-merge" + shards + " --out " + root + "/merged");
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  const std::string j1 = withoutTiming(readFile(root + "/j1/results.csv"));
  EXPECT_EQ(lines(j1), 9u);
  EXPECT_EQ(withoutTiming(readFile(root + "/j2/results.csv")), j1);
  EXPECT_EQ(withoutTiming(readFile(root + "/merged/results.csv")), j1);
  // merging refuses a shard missing, and the shards of another spec
  EXPECT_EQ(pushsim("sweep-merge " + root + "/s0 " + root + "/s1 --out " + root + "/m2").exit_code, 2);
  const std::string other = dir.write("other.yaml", readFile(spec) + "seed: 9\n");
  ASSERT_EQ(pushsim("sweep " + other + " -q --out " + root + "/o3 --shard 3/4").exit_code, 0);
  const Outcome refused = pushsim("sweep-merge " + root + "/s0 " + root + "/s1 " + root + "/s2 " + root + "/o3 --out " + root + "/m3");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.output.find("another spec"), std::string::npos) << refused.output;
}

// the README's one-liner: GNU parallel runs the shards as separate processes, then they merge
TEST(SweepCli, GnuParallelRunsTheShards) {
  if (shell("command -v parallel").exit_code != 0) {
    GTEST_SKIP() << "GNU parallel is not installed (scripts/install-deps.sh installs it)";
  }
  const TempDir dir;
  const std::string spec = tinySpec(dir);
  const std::string root = dir.path().string();
  ASSERT_EQ(pushsim("sweep " + spec + " -q --out " + root + "/whole").exit_code, 0);
  const Outcome p = shell("parallel --will-cite --halt now,fail=1 -j 2 " + std::string(PUSHSIM_BINARY) + " sweep " +
                          spec + " -q --out " + root + "/shard{} --shard {}/2 ::: 0 1");
  ASSERT_EQ(p.exit_code, 0) << p.output;
  const Outcome merge = pushsim("sweep-merge " + root + "/shard0 " + root + "/shard1 --out " + root + "/merged");
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_EQ(lines(readFile(root + "/shard0/results.csv")), 5u);
  EXPECT_EQ(withoutTiming(readFile(root + "/merged/results.csv")), withoutTiming(readFile(root + "/whole/results.csv")));
}

// the case files a sweep into `out` has written
std::size_t finishedCases(const std::string& out) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out + "/cases", ec)) n += e.path().extension() == ".csv";
  return n;
}

// runs `pushsim sweep spec -q --out out`, sends `signal` once two cases are written, and
// returns its wait status (-1 if it could not start)
int sweepStoppedBySignal(const std::string& spec, const std::string& out, int signal) {
  std::vector<std::string> args = {PUSHSIM_BINARY, "sweep", spec, "-q", "--out", out};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (::posix_spawn(&pid, PUSHSIM_BINARY, nullptr, nullptr, argv.data(), environ) != 0) return -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (finishedCases(out) < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, signal);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST(SweepCli, AKilledSweepResumesToTheSameResults) {
  const TempDir dir;
  const std::string spec = tinySpec(dir, "1.2");
  const std::string root = dir.path().string();
  ASSERT_EQ(pushsim("sweep " + spec + " -q --out " + root + "/whole").exit_code, 0);
  // kill -9 once the first cases are written
  const std::string out = root + "/killed";
  const int status = sweepStoppedBySignal(spec, out, SIGKILL);
  ASSERT_NE(status, -1) << "cannot start " << PUSHSIM_BINARY;
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it was killed; make its cases longer";
  const std::size_t done = finishedCases(out);
  ASSERT_LT(done, 8u);
  EXPECT_FALSE(fs::exists(out + "/results.csv"));
  // without --resume the folder is refused, not overwritten
  EXPECT_EQ(pushsim("sweep " + spec + " -q --out " + out).exit_code, 2);
  const Outcome resumed = pushsim("sweep " + spec + " --out " + out + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find(std::to_string(8 - done) + " ran, " + std::to_string(done) + " already done"),
            std::string::npos) << resumed.output;
  EXPECT_EQ(withoutTiming(readFile(out + "/results.csv")), withoutTiming(readFile(root + "/whole/results.csv")));
  // a resume with another spec is refused
  const std::string other = dir.write("other.yaml", readFile(spec) + "seed: 9\n");
  const Outcome refused = pushsim("sweep " + other + " -q --out " + out + " --resume");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.output.find("another spec"), std::string::npos) << refused.output;
}

// SIGINT stops the sweep between cases: the cases in flight finish and are written, results.csv
// is not, the exit code is 130, and --resume goes on to the same results
TEST(SweepCli, AnInterruptedSweepStopsBetweenCasesAndResumes) {
  const TempDir dir;
  const std::string spec = tinySpec(dir, "1.2");
  const std::string root = dir.path().string();
  ASSERT_EQ(pushsim("sweep " + spec + " -q --out " + root + "/whole").exit_code, 0);
  const std::string out = root + "/interrupted";
  const int status = sweepStoppedBySignal(spec, out, SIGINT);
  ASSERT_NE(status, -1) << "cannot start " << PUSHSIM_BINARY;
  ASSERT_TRUE(WIFEXITED(status)) << "the signal killed the sweep instead of stopping it";
  if (WEXITSTATUS(status) == 0) GTEST_SKIP() << "the sweep ended before the signal came";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::size_t done = finishedCases(out);
  ASSERT_LT(done, 8u);
  EXPECT_FALSE(fs::exists(out + "/results.csv"));
  const Outcome resumed = pushsim("sweep " + spec + " -q --out " + out + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(withoutTiming(readFile(out + "/results.csv")), withoutTiming(readFile(root + "/whole/results.csv")));
}

TEST(SweepCli, BadSpecsExitWithTwoAndNameTheKey) {
  const TempDir dir;
  const std::string spec = dir.write("bad.yaml", "scenario: " + sourcePath("scenarios/stand.yaml") +
                                                     "\naxes:\n  - {key: controller.gain, values: [1, 2]}\n");
  const Outcome o = pushsim("sweep " + spec + " --out " + (dir.path() / "out").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("bad.yaml:3:5: axes[0]: controller.gain = 1: "), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("unknown key"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "results.csv"));
  EXPECT_EQ(pushsim("sweep " + tinySpec(dir) + " --out " + (dir.path() / "o2").string() + " --shard 4/4").exit_code, 2);
  EXPECT_EQ(pushsim("sweep " + tinySpec(dir) + " --out " + (dir.path() / "o3").string() + " --jobs 0").exit_code, 2);
}

// a design that fails for one case's parameters is that case's result, and the reason is
// said even with -q
TEST(SweepCli, AFailedDesignIsACaseResultNotABadSpec) {
  const TempDir dir;
  const std::string spec = dir.write("dt.yaml", "scenario: " + sourcePath("scenarios/lqr_stand.yaml") +
                                                    "\nset: {duration: 0.2}\naxes:\n  - {key: world.dt, values: [0.001, 0.05]}\n");
  const std::string out = (dir.path() / "out").string();
  const Outcome o = pushsim("sweep " + spec + " -q --out " + out);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("sweep: case 1: "), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("LQR design failed (sampled_unstable)"), std::string::npos) << o.output;
  const std::string csv = readFile(out + "/results.csv");
  EXPECT_NE(csv.find("\n0,0.001,completed,false,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n1,0.05,error,,,,,"), std::string::npos) << csv;
}

TEST(SweepCli, PlotWritesTheFiguresOfAResultsFile) {
  const TempDir dir;
  const std::string csv = dir.write("results.csv",
                                    "case,controller.type,push.direction,push.start,outcome,impulse_recovered,wall_time\n"
                                    "0,a,0,1,bracketed,10,1\n1,a,90,1,bracketed,20,1\n2,a,180,2,bracketed,10,1\n"
                                    "3,b,0,1,bracketed,5,1\n4,b,90,2,bracketed,6,1\n5,b,180,2,bracketed,5,1\n");
  const std::string out = (dir.path() / "plots").string();
  const Outcome o = pushsim("sweep-plot " + csv + " --out " + out + " --group controller.type");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const char* png : {"capture_region.png", "impulse_recovered_vs_push_start.png"}) {
    EXPECT_EQ(readFile(out + "/" + png).substr(1, 3), "PNG") << png;
  }
  EXPECT_EQ(pushsim("sweep-plot " + csv + " --out " + out + " --heatmap push.direction,controller.type").exit_code, 0);
  EXPECT_TRUE(fs::exists(out + "/heatmap_push_direction_controller_type.png"));
  const Outcome bad = pushsim("sweep-plot " + csv + " --out " + out + " --value nothing");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("no column 'nothing'"), std::string::npos) << bad.output;
}

// a max_impulse case is the maxpush bisection: the same bracket as `pushsim maxpush` finds
// with one trial per round
TEST(SweepCli, AMaxImpulseCaseBracketsLikeMaxpush) {
  const TempDir dir;
  const std::string spec = dir.write("mi.yaml", "scenario: " + sourcePath("scenarios/lqr_push_double_support.yaml") +
                                                    "\nkind: max_impulse\n"
                                                    "push: {link: chest, point: [0, 0, 0.2], direction: [1, 0, 0], start: 0.2, duration: 0.1}\n"
                                                    "search: {max_impulse: 40, tolerance: 5, settle: 0.8}\n"
                                                    "axes:\n  - {key: push.direction, values: [0]}\n");
  const std::string out = (dir.path() / "out").string();
  const Outcome o = pushsim("sweep " + spec + " -q --out " + out);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string csv = readFile(out + "/results.csv");
  const std::string mp = (dir.path() / "mp.csv").string();
  ASSERT_EQ(pushsim("maxpush " + sourcePath("scenarios/lqr_push_double_support.yaml") +
                    " --dir x --start 0.2 --duration 0.1 --max-impulse 40 --tolerance 5 --settle 0.8 --threads 1 -q --out " + mp)
                .exit_code, 0);
  const std::string maxpush = readFile(mp);
  // maxpush: scenario,controller,direction,duration,impulse_recovered,impulse_failed,...
  std::vector<std::string> f;
  std::istringstream row(maxpush.substr(maxpush.find('\n') + 1));
  for (std::string x; std::getline(row, x, ',');) f.push_back(x);
  ASSERT_GE(f.size(), 6u);
  EXPECT_NE(csv.find("\n0,0,bracketed," + f[4] + "," + f[5] + ","), std::string::npos) << csv << maxpush;
}

}  // namespace
}  // namespace pushsim
