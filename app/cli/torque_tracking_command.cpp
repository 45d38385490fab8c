#include "app/cli/torque_tracking_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/actuator/torque_loop_presets.hpp"
#include "control/actuator/torque_loop_response.hpp"
#include "control/actuator/torque_tracking.hpp"
#include "engine/log/csv_writer.hpp"
#include "engine/log/output_path.hpp"
#include "engine/log/plot_png.hpp"

namespace pushsim::app {
namespace {

struct TorqueTrackingArgs {
  std::string out;
  std::string csv;
  double frequency = control::TorqueTrackingDef{}.frequency;
  double amplitude = control::TorqueTrackingDef{}.amplitude;
  double noise = control::JointSensingDef{}.position_noise_std;
  bool locked = false;
};

// thesis Fig. 2.2 colours: red desired, blue measured
constexpr engine::Rgb kDesired{214, 39, 40};
constexpr engine::Rgb kApplied{31, 80, 200};
constexpr double kEffortLimit = 150.0;  // [N m], far above the test amplitude

struct LoopRun {
  const char* name;
  control::TorqueLoopDef loop;
  control::TorqueTrackingResult result;
  double bandwidth = 0.0;  // locked-joint -3 dB bandwidth [Hz]
};

engine::LinePlotDef panelFor(const LoopRun& run, const control::TorqueTrackingDef& def) {
  // the last three periods of the measurement window, in steady state
  const control::TorqueTrackingResult& r = run.result;
  const double shown = 3.0 / def.frequency;
  const double t_end = r.time.back();
  engine::PlotSeries desired, applied;
  desired.label = "desired";
  desired.color = kDesired;
  applied.label = "applied";
  applied.color = kApplied;
  for (std::size_t k = r.window_begin; k < r.time.size(); ++k) {
    if (r.time[k] < t_end - shown) continue;
    desired.x.push_back(r.time[k]);
    desired.y.push_back(r.desired[k]);
    applied.x.push_back(r.time[k]);
    applied.y.push_back(r.applied[k]);
  }
  char title[256];
  std::snprintf(title, sizeof title, "%s: ratio %.3f, lag %.1f deg, RMS error %.2f N m",
                run.name, r.amplitude_ratio, r.phase_lag_deg, r.rms_error);
  engine::LinePlotDef panel;
  panel.title = title;
  panel.x_label = "time [s]";
  panel.y_label = "torque [N m]";
  panel.series = {desired, applied};
  const double span = def.amplitude * 1.25;
  panel.y_range = std::pair{def.offset - span, def.offset + span};
  return panel;
}

void runTorqueTrackingCommand(const TorqueTrackingArgs& args) {
  engine::prepareOutputFile(args.out, "--out");
  if (!args.csv.empty()) engine::prepareOutputFile(args.csv, "--csv");
  control::TorqueTrackingDef def;
  def.frequency = args.frequency;
  def.amplitude = args.amplitude;
  def.sensing.position_noise_std = args.noise;
  def.load.locked = args.locked;
  control::validateTorqueTrackingDef(def);

  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(1, kEffortLimit);
  std::vector<LoopRun> runs;
  runs.push_back({"eq. 2.1 (old: 1 kHz offboard, k_vc)", control::eq21TorqueLoopDef(limit), {}});
  runs.push_back({"eq. 2.2 (new: 5 kHz onboard)", control::eq22TorqueLoopDef(limit), {}});
  control::JointLoad locked;
  locked.locked = true;
  for (LoopRun& run : runs) {
    run.result = control::runTorqueTracking(def, run.loop);
    run.bandwidth = control::bandwidthHz(control::liftTorqueLoop(run.loop, 0, def.sensing, locked));
  }

  engine::FigureDef fig;
  char title[200];
  std::snprintf(title, sizeof title, "Torque tracking, %g Hz sine (thesis Fig. 2.2)", def.frequency);
  fig.title = title;
  fig.width = 1100;
  fig.height = 800;
  for (const LoopRun& run : runs) fig.panels.push_back(panelFor(run, def));
  engine::writePlotPng(args.out, engine::renderFigure(fig).image);

  if (!args.csv.empty()) {
    engine::CsvWriter csv(args.csv, {"time_s", "desired_Nm", "applied_eq21_Nm", "applied_eq22_Nm"});
    Eigen::VectorXd row(4);
    const control::TorqueTrackingResult& a = runs[0].result;
    const control::TorqueTrackingResult& b = runs[1].result;
    for (std::size_t k = 0; k < a.time.size(); ++k) {
      row << a.time[k], a.desired[k], a.applied[k], b.applied[k];
      csv.writeRow(row);
    }
    csv.commit();
  }

  std::printf("torque tracking: %g Hz sine, amplitude %g N m, ", def.frequency, def.amplitude);
  if (def.load.locked) {
    std::printf("joint locked");
  } else {
    std::printf("joint driving J %g kg m^2, c %g N m s/rad, k %g N m/rad", def.load.inertia,
                def.load.damping, def.load.stiffness);
  }
  std::printf(", position noise %g rad\n", def.sensing.position_noise_std);
  std::printf("measured over %d periods after %g s; analytic = lifted closed-loop transfer function\n\n",
              def.periods, def.settle_time);
  std::printf("%-38s %21s %21s %21s %12s\n", "", "amplitude ratio", "phase lag [deg]",
              "RMS error [N m]", "bandwidth");
  std::printf("%-38s %10s %10s %10s %10s %10s %10s %12s\n", "loop", "measured", "analytic",
              "measured", "analytic", "measured", "analytic", "locked [Hz]");
  for (const LoopRun& run : runs) {
    const control::TorqueTrackingResult& r = run.result;
    std::printf("%-38s %10.5f %10.5f %10.3f %10.3f %10.4f %10.4f %12.1f\n", run.name,
                r.amplitude_ratio, r.analytic_ratio, r.phase_lag_deg, r.analytic_phase_lag_deg,
                r.rms_error, r.analytic_rms_error, run.bandwidth);
    if (r.nonfinite_inputs > 0) {
      std::printf("  warning: %lld non-finite desired torques\n",
                  static_cast<long long>(r.nonfinite_inputs));
    }
  }
  std::printf("\nwrote %s", args.out.c_str());
  if (!args.csv.empty()) std::printf(", %s", args.csv.c_str());
  std::printf("\n");
}

}  // namespace

void registerTorqueTrackingCommand(CLI::App& app) {
  auto args = std::make_shared<TorqueTrackingArgs>();
  CLI::App* cmd = app.add_subcommand(
      "torque-tracking",
      "Thesis Fig. 2.2: sine torque tracking of the eq. 2.1 and eq. 2.2 torque loops, "
      "measured vs analytic");
  cmd->add_option("--out,-o", args->out, "PNG plot to write")->required();
  cmd->add_option("--csv", args->csv, "also write the time series to this CSV file");
  cmd->add_option("--freq", args->frequency, "sine frequency [Hz]")
      ->capture_default_str()
      ->check(CLI::Range(1e-3, 499.0));
  cmd->add_option("--amplitude", args->amplitude, "sine amplitude [N m]")
      ->capture_default_str()
      ->check(CLI::Range(1e-6, 140.0));
  cmd->add_option("--noise", args->noise, "potentiometer noise, standard deviation [rad]")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--locked", args->locked, "lock the joint instead of driving a hanging limb");
  cmd->callback([args] { runTorqueTrackingCommand(*args); });
}

}  // namespace pushsim::app
