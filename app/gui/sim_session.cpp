#include "app/gui/sim_session.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "app/gui/push_gesture.hpp"
#include "app/runner/tick_log.hpp"
#include "control/actuator/actuation_params.hpp"
#include "engine/scenario/scenario_writer.hpp"

namespace pushsim::app {

SimSession::SimSession(const engine::Scenario& scenario, const SessionOptions& options)
    : options_(options), base_(scenario) {
  start();
}

SimSession::~SimSession() {
  try {
    commitLog();
  } catch (const std::exception&) {
    // a log that cannot be completed stays under its temporary name
  }
}

void SimSession::start() {
  engine::Scenario live = base_;
  if (options_.run_past_duration) live.duration = std::numeric_limits<double>::max();
  loop_ = std::make_shared<SimLoop>(live);
  loop_->enableContactReach();
  ++generation_;
  pushes_made_ = 0;
  const control::Model& model = loop_->model();
  const double dt = live.world.dt;
  const auto capacity = static_cast<std::size_t>(
      std::ceil(options_.plot_window / (dt * options_.plot_every))) + 1;
  const control::Telemetry& telemetry = loop_->controller().telemetry();
  plots_ = std::make_unique<PlotHistory>(plotChannels(model, telemetry), capacity);
  sampler_ = std::make_unique<PlotSampler>(model, telemetry, live.world.left_hand_frame, live.world.right_hand_frame);
  if (!options_.log_dir.empty() && base_.output.log) {
    std::filesystem::create_directories(options_.log_dir);
    const std::vector<std::string> columns = logColumns(*loop_);
    log_.emplace(options_.log_dir / "log.csv", columns);
    log_row_.resize(static_cast<Eigen::Index>(columns.size()));
  }
}

void SimSession::commitLog() {
  if (!log_) return;
  log_->commit();
  log_.reset();
}

void SimSession::reset() {
  commitLog();
  start();
}

void SimSession::open(const engine::Scenario& scenario) {
  commitLog();
  base_ = scenario;
  start();
}

void SimSession::tick() {
  if (loop_->finished()) return;
  loop_->tick();
  // as runHeadless: a row every log_every ticks, none after a numerical failure or for the
  // tick a failed event stopped
  if (loop_->status() == RunStatus::NumericalFailure || loop_->status() == RunStatus::EventFailed) return;
  if (log_ && loop_->ticks() % base_.output.log_every == 0) {
    fillLogRow(*loop_, log_row_);
    log_->writeRow(log_row_);
  }
  if (loop_->ticks() % options_.plot_every == 0) sampler_->sample(*loop_, *plots_);
}

std::string SimSession::push(const PushRequest& request) {
  engine::PushDef p = makePush("gui" + std::to_string(pushes_made_ + 1), request.link, request.p_L,
                               request.f_W, loop_->time(), request.duration);
  loop_->addPush(p);
  ++pushes_made_;
  return p.name;
}

void SimSession::applyControllerUpdate(std::uint64_t serial, const control::ParamValues& params,
                                       const control::Controller::ParamUpdate& update) {
  loop_->applyControllerUpdate(params, update);
  applied_serial_ = serial;
}

void SimSession::applyActuation(std::uint64_t serial, const control::ParamValues& params) {
  // handled even when refused, so that the GUI shows the values in force again
  applied_actuation_serial_ = serial;
  loop_->setActuationParams(params);
}

void SimSession::setGait(const control::GaitDef& gait) { loop_->setGait(gait); }

void SimSession::stopWalking() { loop_->stopWalking(); }

engine::Scenario SimSession::sessionScenario() const {
  if (loop_->ticks() == 0) throw std::logic_error("the session has not started: nothing to save");
  engine::Scenario s = loop_->scenario();
  s.duration = loop_->time();
  s.path = base_.path;
  // A live change makes the loop skip the scenario's events still due (SimLoop keeps
  // going from the change), so those never acted: drop every event that a later one in
  // the list precedes in time. What is left is in time order, as the loader requires.
  std::vector<engine::ControllerEvent> acted;
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    bool skipped = false;
    for (std::size_t j = i + 1; j < s.events.size() && !skipped; ++j) {
      skipped = s.events[j].t < s.events[i].t;
    }
    if (!skipped) acted.push_back(s.events[i]);
  }
  s.events = std::move(acted);
  return s;
}

engine::Scenario SimSession::parameterScenario() const {
  engine::Scenario s = base_;
  s.controller.params = loop_->controllerParams();
  s.actuation.params = loop_->actuationParams();
  s.actuation.torque_loop =
      control::torqueLoopFromParams(s.actuation.params, s.model->effortLimits());
  s.actuation.joint_sensing =
      control::jointSensingFromParams(s.actuation.params, 1.0 / s.world.dt, s.actuation.seed);
  return s;
}

namespace {

void writeInto(const engine::Scenario& s, const std::filesystem::path& path) {
  if (path.empty()) throw std::invalid_argument("no file name given");
  const std::filesystem::path dir = std::filesystem::absolute(path).parent_path();
  std::filesystem::create_directories(dir);
  engine::writeScenario(s, path);
}

}  // namespace

void SimSession::saveSession(const std::filesystem::path& path) const {
  writeInto(sessionScenario(), path);
}

void SimSession::saveParameters(const std::filesystem::path& path) const {
  writeInto(parameterScenario(), path);
}

}  // namespace pushsim::app
