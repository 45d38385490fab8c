#pragma once
// One interactive session on a scenario: the SimLoop plus what the GUI adds around it
// (live pushes and parameter changes, the plot history, an optional session log), with no
// threads. The physics thread owns it; tests drive it directly.
//
// A session replays exactly: live pushes and parameter changes go through the SimLoop's
// recording API, and sessionScenario() is the scenario `pushsim run` replays to the same
// log.csv as the session's own log (the GUI's --log).
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "app/gui/plot_history.hpp"
#include "app/gui/plot_signals.hpp"
#include "app/runner/sim_loop.hpp"
#include "engine/log/csv_writer.hpp"

namespace pushsim::app {

struct SessionOptions {
  std::filesystem::path log_dir;  // writes log_dir/log.csv of each session; empty: no log
  double plot_window = 10.0;      // seconds of plot history kept [s]
  int plot_every = 5;             // ticks between plot samples
  // run past the scenario's duration until the user stops (a fall still ends the run)
  bool run_past_duration = true;
};

/// A push made in the GUI, before it has a start time.
struct PushRequest {
  std::string link;
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();  // in the link frame [m]
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  // constant force [N], non-zero
  double duration = 0.1;                          // [s]
};

class SimSession {
 public:
  /// @throws as SimLoop (a scenario that cannot be built), std::runtime_error if the log
  ///   cannot be opened.
  SimSession(const engine::Scenario& scenario, const SessionOptions& options);
  ~SimSession();

  /// Advances one tick, unless the run has finished. Logs and samples the plots.
  void tick();
  /// Starts over from the scenario (the session's pushes and changes are dropped, its log
  /// is completed and a new one begins).
  void reset();
  /// Starts over on another scenario.
  void open(const engine::Scenario& scenario);

  /// Schedules `push` from the next tick on. @returns its name (gui1, gui2, ...).
  /// @throws std::invalid_argument for an invalid push.
  std::string push(const PushRequest& push);
  /// Applies a parameter change prepared off this thread, records it, and remembers
  /// `serial` as the last one applied.
  void applyControllerUpdate(std::uint64_t serial, const control::ParamValues& params,
                             const control::Controller::ParamUpdate& update);

  /// Replaces the torque-loop and sensing parameters now (cheap), records the change, and
  /// remembers `serial` as the last actuation change handled (also when refused).
  /// @throws std::invalid_argument (nothing changes) for invalid values.
  void applyActuation(std::uint64_t serial, const control::ParamValues& params);

  /// The walk of a walking controller goes on with `gait`, or stops, now (SimLoop::setGait,
  /// stopWalking), and the change is recorded. @throws std::invalid_argument as those.
  void setGait(const control::GaitDef& gait);
  void stopWalking();

  /// The scenario that replays this session up to now: the live pushes and parameter
  /// changes, and the duration reached. @throws std::logic_error before the first tick.
  engine::Scenario sessionScenario() const;
  /// The scenario as loaded, with the controller and actuation parameters in force now.
  engine::Scenario parameterScenario() const;
  /// Writes sessionScenario() (parameterScenario()) with engine::writeScenario.
  void saveSession(const std::filesystem::path& path) const;
  void saveParameters(const std::filesystem::path& path) const;
  /// Completes the session log now (it is also completed by reset(), open() and the end).
  void commitLog();

  const SimLoop& loop() const { return *loop_; }
  /// The loop, shared with threads that prepare parameter changes (prepareParams is const).
  std::shared_ptr<const SimLoop> sharedLoop() const { return loop_; }
  const engine::Scenario& scenario() const { return base_; }
  /// Counts the loops made by reset() and open(): a change prepared for an older loop is
  /// dropped.
  std::uint64_t generation() const { return generation_; }
  std::uint64_t appliedSerial() const { return applied_serial_; }
  std::uint64_t appliedActuationSerial() const { return applied_actuation_serial_; }
  const PlotHistory& plots() const { return *plots_; }
  int pushesMade() const { return pushes_made_; }

 private:
  void start();

  SessionOptions options_;
  engine::Scenario base_;  // as loaded
  std::shared_ptr<SimLoop> loop_;
  std::unique_ptr<PlotHistory> plots_;
  std::unique_ptr<PlotSampler> sampler_;
  std::optional<engine::CsvWriter> log_;
  Eigen::VectorXd log_row_;
  std::uint64_t generation_ = 0;
  std::uint64_t applied_serial_ = 0;
  std::uint64_t applied_actuation_serial_ = 0;
  int pushes_made_ = 0;
};

}  // namespace pushsim::app
