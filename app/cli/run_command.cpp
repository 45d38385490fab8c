#include "app/cli/run_command.hpp"

#include <stdexcept>

#include <unistd.h>

#include <iostream>
#include <memory>
#include <optional>

#include "app/cli/video_options.hpp"
#include "app/runner/frame_recorder.hpp"
#include "app/runner/headless_run.hpp"
#include "app/runner/interrupt.hpp"
#include "app/runner/output_budget.hpp"
#include "app/runner/tick_log.hpp"
#include "engine/log/output_path.hpp"
#include "engine/scenario/scenario_loader.hpp"

namespace pushsim::app {
namespace {

struct RunArgs {
  std::string scenario;
  std::string out = "out";
  bool quiet = false;
  bool allow_large = false;
  VideoArgs video;
};

int runCommand(const RunArgs& args) {
  const engine::Scenario scenario = engine::loadScenario(args.scenario);
  // every output is checked before the simulation starts, not found bad after it
  const std::filesystem::path out(args.out);
  engine::prepareOutputFolder(out, "--out");
  for (const char* name : {"log.csv", "summary.json", "footsteps.csv"}) engine::prepareOutputFile(out / name, "--out");
  if (!args.video.video.empty()) engine::prepareOutputFile(args.video.video, "--video");
  if (!args.video.frames.empty()) engine::prepareOutputFolder(args.video.frames, "--frames");
  SimLoop loop(scenario);
  std::optional<VideoPlan> plan;
  if (!args.video.video.empty() || !args.video.frames.empty()) {
    plan = VideoPlan{args.video.fps, args.video.width, args.video.height, !args.video.frames.empty()};
  }
  checkOutputBudget(scenario, estimateOutputs(scenario, static_cast<long>(logColumns(loop).size()), plan), out,
                    args.video.frames, args.allow_large);
  RunOptions options;
  options.out_dir = args.out;
  options.progress = !args.quiet;
  std::unique_ptr<FrameRecorder> recorder;
  if (!args.video.video.empty() || !args.video.frames.empty()) {
    VideoOptions video;
    video.video = args.video.video;
    video.frames_dir = args.video.frames;
    video.fps = args.video.fps;
    video.width = args.video.width;
    video.height = args.video.height;
    video.camera = chooseCamera(args.video, scenario.camera);
    loop.enableContactReach();  // the spheres show it
    recorder = std::make_unique<FrameRecorder>(loop, video);
    options.on_tick = [&recorder](const SimLoop& l) { recorder->onTick(l); };
  }
  installInterruptHandlers();
  options.stop_on_interrupt = true;
  const RunResult result = runHeadless(loop, options);
  if (recorder) recorder->finish();
  if (!args.quiet) {
    std::cout << scenario.name << ": " << toString(result.status);
    if (result.fell) std::cout << " at " << result.fall_time << " s (" << loop.fall().reason << ")";
    std::cout << ", " << result.sim_time << " s simulated at " << result.real_time_factor
              << "x real time\n";
    std::cout << "outputs: " << (std::filesystem::path(args.out) / "log.csv").string() << ", "
              << (std::filesystem::path(args.out) / "summary.json").string();
    if (!args.video.video.empty()) std::cout << ", " << args.video.video;
    if (!args.video.frames.empty()) std::cout << ", " << args.video.frames << "/";
    if (recorder) std::cout << " (" << recorder->framesWritten() << " frames)";
    std::cout << "\n";
  }
  if (result.status == RunStatus::NumericalFailure) {
    std::cerr << "pushsim run: " << loop.numericalFailure() << "\n";
    return 1;
  }
  // the outputs up to the event are written; the event itself is bad input
  if (result.status == RunStatus::EventFailed) {
    std::cerr << "pushsim: " << scenario.path << ": " << loop.eventFailure() << "\n";
    return 2;
  }
  if (result.status == RunStatus::Interrupted) {
    std::cerr << "pushsim run: interrupted by signal " << result.interrupt_signal << " at t = "
              << result.sim_time << " s; the outputs hold the run up to there\n";
    return interruptExitCode(result.interrupt_signal);
  }
  return 0;
}

}  // namespace

void registerRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario headless; write log.csv and summary.json");
  cmd->add_option("scenario", args->scenario, "scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", args->out, "output folder")->capture_default_str();
  cmd->add_flag("--quiet,-q", args->quiet, "no progress bar and no report");
  cmd->add_flag("--allow-large", args->allow_large,
                "run even when the log or the video is estimated beyond its limit (4 GB of log.csv, "
                "1e11 pixels of video) or beyond the free disk space");
  addVideoOptions(*cmd, args->video, true);
  cmd->callback([args] {
    const int code = runCommand(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace pushsim::app
