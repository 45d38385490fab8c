#include "app/cli/screenshot_command.hpp"

#include <cmath>

#include <iostream>
#include <memory>

#include "app/cli/video_options.hpp"
#include "app/runner/frame_recorder.hpp"
#include "app/runner/interrupt.hpp"
#include "engine/log/output_path.hpp"
#include "engine/render/image.hpp"
#include "engine/scenario/scenario_loader.hpp"

namespace pushsim::app {
namespace {

struct ScreenshotArgs {
  std::string scenario;
  double at = 0.0;
  std::string out = "screenshot.png";
  VideoArgs video;
};

int screenshot(const ScreenshotArgs& args) {
  // NaN passes CLI11's NonNegativeNumber and would render t = 0
  if (!std::isfinite(args.at)) throw std::invalid_argument("--at: must be a finite time [s]");
  const engine::Scenario scenario = engine::loadScenario(args.scenario);
  if (args.at > scenario.duration) {
    throw engine::ScenarioError("--at " + std::to_string(args.at) + " s is after the end of " +
                                args.scenario + " (" + std::to_string(scenario.duration) + " s)");
  }
  // checked before the simulation, which may run for minutes to reach --at
  engine::prepareOutputFile(args.out, "--out");
  SimLoop loop(scenario);
  loop.enableContactReach();
  const long ticks = std::lround(args.at / scenario.world.dt);
  // reaching --at may take minutes: a signal stops there, and no image is written
  installInterruptHandlers();
  while (loop.ticks() < ticks && !loop.finished()) {
    if (const int signal = interruptSignal(); signal != 0) {
      std::cerr << "pushsim screenshot: interrupted by signal " << signal << " at t = " << loop.time()
                << " s; " << args.out << " is not written\n";
      return interruptExitCode(signal);
    }
    loop.tick();
  }
  const engine::ImageRgb8 image = renderSnapshot(
      loop, chooseCamera(args.video, scenario.camera), args.video.width, args.video.height);
  engine::writePng(args.out, image);
  std::cout << "wrote " << args.out << " (t = " << loop.record().t << " s)\n";
  return 0;
}

}  // namespace

void registerScreenshotCommand(CLI::App& app) {
  auto args = std::make_shared<ScreenshotArgs>();
  CLI::App* cmd = app.add_subcommand("screenshot", "Render one frame of a scenario at a given time");
  cmd->add_option("scenario", args->scenario, "scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--at", args->at, "simulated time of the frame [s]")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--out,-o", args->out, "PNG file")->capture_default_str();
  addVideoOptions(*cmd, args->video, false);
  cmd->callback([args] {
    const int code = screenshot(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace pushsim::app
