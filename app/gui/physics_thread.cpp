#include "app/gui/physics_thread.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "app/gui/number_format.hpp"
#include "control/controller/controller_registry.hpp"
#include "control/walking/walking_plan_view.hpp"
#include "engine/scenario/scenario_loader.hpp"

namespace pushsim::app {
namespace {

// the longest stretch of simulated time the thread catches up on after falling behind;
// beyond it the clock is re-anchored and the time is lost (the measured RTF shows it) [s]
constexpr double kMaxBacklog = 0.1;
// the longest the thread ticks before it looks at commands and publishes again [s]
constexpr double kMaxBatch = 0.012;

}  // namespace

PhysicsThread::PhysicsThread(const engine::Scenario& scenario, const PhysicsThreadDef& def)
    : def_(def),
      session_(std::make_unique<SimSession>(scenario, def.session)),
      running_(def.start_running),
      pause_at_(def.pause_at),
      speed_(def.speed),
      back_(std::make_unique<SimSnapshot>()),
      tuner_([this](PreparedChange change) {
        // back to the physics thread: applied between two ticks, if the loop is still the one
        auto shared = std::make_shared<PreparedChange>(std::move(change));
        enqueue([shared](SimSession& s) {
          if (shared->generation != s.generation()) return;
          s.applyControllerUpdate(shared->serial, shared->params, shared->update);
        });
      }) {
  reanchor();
  last_publish_ = Clock::now() - std::chrono::seconds(1);
  publish();
  thread_ = std::thread([this] { run(); });
}

PhysicsThread::~PhysicsThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
  try {
    session_->commitLog();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pushsim-gui: the session log could not be completed: %s\n", e.what());
  }
}

void PhysicsThread::enqueue(std::function<void(SimSession&)> fn) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(fn));
    ++pending_commands_;
  }
  wake_.notify_all();
}

void PhysicsThread::message(std::string text) {
  std::lock_guard<std::mutex> lock(mutex_);
  messages_.push_back(std::move(text));
}

void PhysicsThread::post(std::function<void(SimSession&)> fn) { enqueue(std::move(fn)); }

void PhysicsThread::play() {
  enqueue([this](SimSession&) {
    running_ = true;
    reanchor();
  });
}

void PhysicsThread::pause() {
  enqueue([this](SimSession&) { running_ = false; });
}

void PhysicsThread::pauseAt(double t) {
  enqueue([this, t](SimSession&) { pause_at_ = t; });
}

void PhysicsThread::step(int ticks) {
  enqueue([this, ticks](SimSession& s) {
    running_ = false;
    for (int i = 0; i < ticks; ++i) s.tick();
  });
}

void PhysicsThread::setSpeed(double speed) {
  enqueue([this, speed](SimSession&) {
    speed_ = speed;
    reanchor();
  });
}

void PhysicsThread::reset() {
  enqueue([this](SimSession& s) {
    s.reset();
    pause_at_ = std::numeric_limits<double>::infinity();
    reanchor();
    message("reset " + s.scenario().name);
  });
}

void PhysicsThread::open(const std::filesystem::path& path) {
  enqueue([this, path](SimSession& s) {
    try {
      s.open(engine::loadScenario(path.string()));
      pause_at_ = std::numeric_limits<double>::infinity();
      reanchor();
      message("opened " + path.string());
    } catch (const std::exception& e) {
      message("cannot open " + path.string() + ": " + e.what());
    }
  });
}

void PhysicsThread::push(const PushRequest& request) {
  enqueue([this, request](SimSession& s) {
    try {
      const std::string name = s.push(request);
      char text[160];
      std::snprintf(text, sizeof(text), "%s: %.0f N on %s for %.3f s at t = %.3f s", name.c_str(),
                    request.f_W.norm(), request.link.c_str(), request.duration, s.loop().time());
      message(text);
    } catch (const std::exception& e) {
      message(std::string("push refused: ") + e.what());
    }
  });
}

void PhysicsThread::requestParams(const control::ParamValues& params, std::uint64_t serial) {
  enqueue([this, params, serial](SimSession& s) {
    tuner_.request(s.sharedLoop(), s.generation(), serial, params);
  });
}

void PhysicsThread::requestActuation(const control::ParamValues& params, std::uint64_t serial) {
  enqueue([this, params, serial](SimSession& s) {
    try {
      s.applyActuation(serial, params);
    } catch (const std::exception& e) {
      message(std::string("actuation change refused: ") + e.what());
    }
  });
}

void PhysicsThread::setGait(const control::GaitDef& gait) {
  enqueue([this, gait](SimSession& s) {
    try {
      s.setGait(gait);
      message("gait " + std::string(control::toString(gait.pattern)) + ", " +
              std::to_string(control::gaitStepCount(gait)) + " steps from t = " + formatNumber(s.loop().time(), 4) + " s");
    } catch (const std::exception& e) {
      message(std::string("gait change refused: ") + e.what());
    }
  });
}

void PhysicsThread::stopWalking() {
  enqueue([this](SimSession& s) {
    try {
      s.stopWalking();
      message("stopping the walk at t = " + formatNumber(s.loop().time(), 4) + " s");
    } catch (const std::exception& e) {
      message(std::string("cannot stop: ") + e.what());
    }
  });
}

void PhysicsThread::saveSession(const std::filesystem::path& path) {
  enqueue([this, path](SimSession& s) {
    try {
      s.saveSession(path);
      message("saved the session (" + std::to_string(s.loop().scenario().pushes.size()) +
              " pushes, " + std::to_string(s.loop().scenario().events.size()) +
              " changes, t = " + formatNumber(s.loop().time(), 4) + " s) to " + path.string());
    } catch (const std::exception& e) {
      message("cannot save the session: " + std::string(e.what()));
    }
  });
}

void PhysicsThread::saveParameters(const std::filesystem::path& path) {
  enqueue([this, path](SimSession& s) {
    try {
      s.saveParameters(path);
      message("saved the parameters to " + path.string());
    } catch (const std::exception& e) {
      message("cannot save the parameters: " + std::string(e.what()));
    }
  });
}

void PhysicsThread::setOverlays(const SceneOverlays& overlays) {
  std::lock_guard<std::mutex> lock(mutex_);
  overlays_ = overlays;
}

void PhysicsThread::setPlotChannels(const std::vector<int>& channels, double window) {
  std::lock_guard<std::mutex> lock(mutex_);
  plot_channels_ = channels;
  plot_window_ = window;
}

bool PhysicsThread::takeSnapshot(std::unique_ptr<SimSnapshot>& snapshot) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!fresh_) return false;
  std::swap(snapshot, shared_);
  if (!shared_) shared_ = std::make_unique<SimSnapshot>();
  fresh_ = false;
  return true;
}

std::vector<std::string> PhysicsThread::takeMessages() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  out.swap(messages_);
  return out;
}

void PhysicsThread::reanchor() {
  anchor_wall_ = Clock::now();
  anchor_sim_ = session_->loop().time();
}

void PhysicsThread::run() {
  std::vector<std::function<void(SimSession&)>> commands;
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (stop_) return;
      commands.swap(queue_);
    }
    for (auto& command : commands) {
      try {
        command(*session_);
      } catch (const std::exception& e) {
        message(std::string("error: ") + e.what());
      }
      --pending_commands_;
    }
    const bool changed = !commands.empty();
    commands.clear();

    advance();
    const Clock::time_point now = Clock::now();
    if (changed || now - last_publish_ >= std::chrono::duration<double>(1.0 / def_.publish_rate)) {
      publish();
    }

    // sleep until the next tick is due, or until a command arrives
    const SimLoop& loop = session_->loop();
    std::chrono::duration<double> wait(1.0 / def_.publish_rate);
    if (running_ && !loop.finished()) {
      if (speed_ <= 0.0) continue;
      const double next_sim = loop.time() + loop.scenario().world.dt;
      const auto due = anchor_wall_ + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>((next_sim - anchor_sim_) / speed_));
      wait = std::min(wait, std::chrono::duration<double>(due - Clock::now()));
    }
    if (wait.count() > 0.0) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, wait, [this] { return stop_ || !queue_.empty(); });
    }
  }
}

bool PhysicsThread::pausedAtItsTime() {
  const SimLoop& loop = session_->loop();
  if (loop.time() < pause_at_ - 0.5 * loop.scenario().world.dt) return false;
  running_ = false;
  pause_at_ = std::numeric_limits<double>::infinity();
  return true;
}

void PhysicsThread::advance() {
  const SimLoop& loop = session_->loop();
  if (!running_ || loop.finished() || pausedAtItsTime()) return;
  const double dt = loop.scenario().world.dt;
  const Clock::time_point start = Clock::now();
  long n = 0;
  if (speed_ > 0.0) {
    const double target =
        anchor_sim_ + speed_ * std::chrono::duration<double>(start - anchor_wall_).count();
    if (target - loop.time() > kMaxBacklog * std::max(speed_, 1.0)) {
      // too far behind (the machine is too slow for this speed): drop the backlog
      anchor_sim_ = loop.time();
      anchor_wall_ = start;
      n = 1;
    } else {
      n = static_cast<long>(std::floor((target - loop.time()) / dt + 0.5));
    }
  } else {
    n = 1L << 30;  // as fast as possible, until the batch time is up
  }
  for (long i = 0; i < n && !loop.finished(); ++i) {
    if (pausedAtItsTime()) break;
    session_->tick();
    if ((i & 7) == 7 &&
        std::chrono::duration<double>(Clock::now() - start).count() > kMaxBatch) {
      break;
    }
  }
  busy_seconds_ += std::chrono::duration<double>(Clock::now() - start).count();
}

void PhysicsThread::publish() {
  const Clock::time_point now = Clock::now();
  last_publish_ = now;
  const SimSession& s = *session_;
  const SimLoop& loop = s.loop();

  // real-time factor and load over the last second
  rtf_window_.emplace_back(now, loop.time());
  load_window_.emplace_back(now, busy_seconds_);
  while (rtf_window_.size() > 2 && now - rtf_window_.front().first > std::chrono::seconds(1)) {
    rtf_window_.pop_front();
    load_window_.pop_front();
  }
  const double wall = std::chrono::duration<double>(now - rtf_window_.front().first).count();
  if (wall > 0.05) {
    real_time_factor_ = (loop.time() - rtf_window_.front().second) / wall;
    physics_load_ = (busy_seconds_ - load_window_.front().second) / wall;
  }

  SceneOverlays overlays;
  std::vector<int> channels;
  double window = 10.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    overlays = overlays_;
    channels = plot_channels_;
    window = plot_window_;
  }

  SimSnapshot& snap = *back_;
  snap.generation = s.generation();
  snap.scenario_name = s.scenario().name;
  snap.scenario_path = s.scenario().path;
  snap.scenario_duration = s.scenario().duration;
  snap.camera = s.scenario().camera;
  snap.model = s.scenario().model;
  snap.trunk_frame = s.scenario().world.trunk_frame;
  snap.dt = s.scenario().world.dt;
  snap.controller_type = s.scenario().controller.type;
  if (const control::ControllerType* type = control::findControllerType(snap.controller_type)) {
    snap.controller_specs = type->params();
  }
  snap.controller_params = loop.controllerParams();
  snap.applied_serial = s.appliedSerial();
  snap.actuation_specs = loop.actuationParamSpecs();
  snap.actuation_params = loop.actuationParams();
  snap.applied_actuation_serial = s.appliedActuationSerial();
  snap.pushes_recorded = static_cast<int>(loop.scenario().pushes.size());
  snap.events_recorded = static_cast<int>(loop.scenario().events.size());
  snap.t = loop.time();
  snap.ticks = loop.ticks();
  snap.status = loop.status();
  snap.fall_reason = loop.fall().fell ? loop.fall().reason : "";
  snap.controller_state = loop.controller().telemetry().state;
  snap.running = running_ && !loop.finished();
  snap.speed = speed_;
  snap.real_time_factor = snap.running ? real_time_factor_ : 0.0;
  snap.physics_load = physics_load_;

  buildScene(loop, s.scenario().camera, overlays, snap.scene);
  const control::Model& model = loop.model();
  snap.X_WB.resize(model.bodies.size());
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    snap.X_WB[b] = loop.world().bodyPose(static_cast<int>(b));
  }
  snap.p_WCom = loop.record().p_WCom;
  snap.plot_channels = s.plots().channelNames();
  snap.walk.reset();
  if (const control::WalkingPlanView* v = loop.controller().walkingPlan()) {
    SimSnapshot::WalkStatus w;
    w.phase = v->phase;
    w.current_step = v->current_step;
    w.steps_started = v->steps_started;
    w.steps_landed = v->steps_landed;
    w.steps_planned = v->plan ? static_cast<int>(v->plan->steps.size()) : 0;
    w.walking = v->walking;
    w.plan_delay = v->plan_delay;
    w.replans = v->replans;
    snap.walk = w;
  }
  snap.decisions = decisionStatus(loop.controller().telemetry());
  snap.gait = loop.gait();
  s.plots().copy(channels, window, snap.plots);

  // the gains change with the parameters, or when a controller swaps them in itself
  const void* identity = gainsIdentity(loop.controller());
  if (!gains_ || gains_generation_ != s.generation() || identity != gains_identity_ ||
      snap.controller_params != gains_params_) {
    gains_ = controllerGains(loop.controller(), model, jointLimbs(loop.scenario()));
    gains_identity_ = identity;
    gains_params_ = snap.controller_params;
    gains_generation_ = s.generation();
  }
  snap.gains = gains_;

  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::swap(back_, shared_);
    fresh_ = true;
  }
  if (!back_) back_ = std::make_unique<SimSnapshot>();
}

}  // namespace pushsim::app
