#include "app/cli/command_list.hpp"

#include "app/cli/bench_hand_command.hpp"
#include "app/cli/gains_command.hpp"
#include "app/cli/maxpush_command.hpp"
#include "app/cli/plot_command.hpp"
#include "app/cli/pose_command.hpp"
#include "app/cli/run_command.hpp"
#include "app/cli/screenshot_command.hpp"
#include "app/cli/sweep_command.hpp"
#include "app/cli/sweep_merge_command.hpp"
#include "app/cli/sweep_plot_command.hpp"
#include "app/cli/torque_tracking_command.hpp"

namespace pushsim::app {

void registerCommands(CLI::App& app) {
  registerRunCommand(app);
  registerScreenshotCommand(app);
  registerTorqueTrackingCommand(app);
  registerBenchHandCommand(app);
  registerMaxPushCommand(app);
  registerGainsCommand(app);
  registerPlotCommand(app);
  registerPoseCommand(app);
  registerSweepCommand(app);
  registerSweepMergeCommand(app);
  registerSweepPlotCommand(app);
}

}  // namespace pushsim::app
