#pragma once
// The physics thread of pushsim-gui: it owns the SimSession and ticks it at a fixed rate
// (the scenario's dt, scaled by the chosen speed), applies the GUI's commands between two
// ticks, and publishes a SimSnapshot for the render thread about 60 times a second.
//
// Threads and data: the session is touched only by this thread. The render thread talks to
// it through commands (queued under a mutex, run between ticks) and takes the newest
// snapshot (three buffers rotated under the same mutex, so neither side waits for the
// other's work). Parameter changes are prepared by a ParamTuner thread and queued back.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/gui/param_tuner.hpp"
#include "app/gui/sim_session.hpp"
#include "app/gui/sim_snapshot.hpp"

namespace pushsim::app {

struct PhysicsThreadDef {
  SessionOptions session;
  bool start_running = true;
  double speed = 1.0;          // simulated seconds per wall second; <= 0: as fast as possible
  double publish_rate = 60.0;  // snapshots per second [1/s]
  /// The thread pauses by itself once the session's time reaches this [s] (see pauseAt).
  double pause_at = std::numeric_limits<double>::infinity();
};

class PhysicsThread {
 public:
  /// Builds the session (on the caller's thread, so errors surface here) and starts.
  /// @throws as SimSession.
  PhysicsThread(const engine::Scenario& scenario, const PhysicsThreadDef& def);
  /// Stops the thread and completes the session log.
  ~PhysicsThread();
  PhysicsThread(const PhysicsThread&) = delete;
  PhysicsThread& operator=(const PhysicsThread&) = delete;

  // Commands, from any thread; they run in order on the physics thread between ticks.
  void play();
  void pause();
  /// Pauses by itself at the first tick whose time is at or after `t` [s], or at once if the
  /// session is past it; infinity cancels. A new session (Reset, Open) cancels it.
  void pauseAt(double t);
  /// Pauses and advances `ticks` ticks.
  void step(int ticks);
  void setSpeed(double speed);
  void reset();
  /// Loads the scenario on the physics thread; an error becomes a message.
  void open(const std::filesystem::path& scenario);
  void push(const PushRequest& push);
  /// Prepares `params` in the background and applies them when ready; `serial` (> 0,
  /// increasing) comes back as SimSnapshot::applied_serial.
  void requestParams(const control::ParamValues& params, std::uint64_t serial);
  /// Replaces the torque-loop and sensing parameters between two ticks (cheap, no background
  /// work); `serial` comes back as SimSnapshot::applied_actuation_serial.
  void requestActuation(const control::ParamValues& params, std::uint64_t serial);
  /// The walk goes on with `gait` (or stops) between two ticks; a refusal becomes a message.
  void setGait(const control::GaitDef& gait);
  void stopWalking();
  void saveSession(const std::filesystem::path& path);
  void saveParameters(const std::filesystem::path& path);
  /// Runs `fn` on the physics thread between two ticks (tests, scripted checks).
  void post(std::function<void(SimSession&)> fn);

  // What the snapshots contain.
  void setOverlays(const SceneOverlays& overlays);
  /// Plot channels (PlotHistory indices) and the window [s] copied into each snapshot.
  void setPlotChannels(const std::vector<int>& channels, double window);

  /// Swaps the newest snapshot into `snapshot` if there is one the caller has not seen.
  /// `snapshot` may be null the first time. @returns whether it was swapped.
  bool takeSnapshot(std::unique_ptr<SimSnapshot>& snapshot);
  /// Results of saves and errors since the last call, oldest first.
  std::vector<std::string> takeMessages();
  TunerStatus tunerStatus() const { return tuner_.status(); }
  /// Every command queued so far has run.
  bool idle() const { return pending_commands_.load() == 0; }

 private:
  using Clock = std::chrono::steady_clock;
  void enqueue(std::function<void(SimSession&)> fn);
  void message(std::string text);
  void run();
  void advance();
  /// Pauses if the session has reached pause_at_. @returns whether it did.
  bool pausedAtItsTime();
  void publish();
  void reanchor();

  PhysicsThreadDef def_;
  std::unique_ptr<SimSession> session_;  // physics thread only (after construction)

  // physics-thread state
  bool running_ = true;
  double pause_at_ = std::numeric_limits<double>::infinity();  // [s], session time
  double speed_ = 1.0;
  Clock::time_point anchor_wall_;
  double anchor_sim_ = 0.0;
  Clock::time_point last_publish_;
  std::deque<std::pair<Clock::time_point, double>> rtf_window_;  // (wall, sim) samples
  std::deque<std::pair<Clock::time_point, double>> load_window_; // (wall, busy seconds)
  double busy_seconds_ = 0.0;
  double real_time_factor_ = 0.0;
  double physics_load_ = 0.0;
  std::shared_ptr<const GainMatrix> gains_;
  const void* gains_identity_ = nullptr;
  control::ParamValues gains_params_;
  std::uint64_t gains_generation_ = 0;
  std::unique_ptr<SimSnapshot> back_;

  // shared, under mutex_
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<std::function<void(SimSession&)>> queue_;
  std::unique_ptr<SimSnapshot> shared_;
  bool fresh_ = false;
  std::vector<std::string> messages_;
  SceneOverlays overlays_;
  std::vector<int> plot_channels_;
  double plot_window_ = 10.0;
  bool stop_ = false;
  std::atomic<int> pending_commands_{0};

  ParamTuner tuner_;
  std::thread thread_;
};

}  // namespace pushsim::app
