#include "app/runner/sim_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "control/actuator/actuation_params.hpp"
#include "control/controller/controller_registry.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "control/walking/footstep_checks.hpp"
#include "control/walking/footstep_replan.hpp"
#include "control/walking/walking_plan_view.hpp"
#include "engine/scenario/controller_context.hpp"
#include "engine/scenario/gait_section.hpp"

namespace pushsim::app {
namespace {

double horizontalDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).head<2>().norm();
}

// a number for messages and summaries: "0.45", not "0.450000"
std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", x);
  return buf;
}

}  // namespace

const char* toString(RunStatus status) {
  switch (status) {
    case RunStatus::Running: return "running";
    case RunStatus::Completed: return "completed";
    case RunStatus::Fell: return "fell";
    case RunStatus::NumericalFailure: return "numerical_failure";
    case RunStatus::EventFailed: return "event_failed";
    case RunStatus::Interrupted: return "interrupted";
  }
  return "unknown";
}

SimLoop::SimLoop(const engine::Scenario& scenario)
    : scenario_(scenario),
      joint_sensing_(control::makeJointSensingState(scenario.actuation.joint_sensing,
                                                    scenario.model->nj)),
      torque_loop_(control::makeTorqueLoopState(scenario.actuation.torque_loop)),
      data_(*scenario.model),
      actuation_params_(scenario.actuation.params),
      loop_def_(scenario.actuation.torque_loop),
      sensing_def_(scenario.actuation.joint_sensing) {
  const control::Model& model = *scenario_.model;
  world_ = std::make_unique<engine::PhysicsWorld>(model, scenario_.world);
  world_->setState(scenario_.q0, Eigen::VectorXd::Zero(model.nv));

  const control::ControllerContext ctx = engine::controllerContext(scenario_);
  const control::ControllerType* type = control::findControllerType(scenario_.controller.type);
  if (type == nullptr) {
    throw std::invalid_argument("unknown controller '" + scenario_.controller.type + "'");
  }
  try {
    controller_ = type->make(ctx, scenario_.controller.params);
  } catch (const std::invalid_argument& e) {
    // a design the scenario's parameters cannot give (an LQR that fails): name the file and
    // the posture it was designed at
    throw std::invalid_argument(scenario_.path + ": controller: at posture '" +
                                scenario_.posture_name + "': " + e.what());
  }
  params_ = scenario_.controller.params;
  gait_ = scenario_.gait;

  sensors_.q.resize(model.nq);
  sensors_.v.resize(model.nv);
  command_.tau = Eigen::VectorXd::Zero(model.nj);
  record_.tau_desired = Eigen::VectorXd::Zero(model.nj);
  record_.tau_applied = Eigen::VectorXd::Zero(model.nj);
  record_.active_pushes.reserve(scenario_.pushes.size());
  world_->getState(record_.q, record_.v);

  for (const engine::PushDef& push : scenario_.pushes) resolvePush(push);

  for (int h = 0; h < 2; ++h) {
    const int f = model.findFrame(h == 0 ? scenario_.world.left_hand_frame : scenario_.world.right_hand_frame);
    hand_body_[h] = f >= 0 ? model.frames[static_cast<std::size_t>(f)].body : -2;
  }
  left_sole_frame_ = model.frameIndex(scenario_.world.left_sole_frame);
  right_sole_frame_ = model.frameIndex(scenario_.world.right_sole_frame);
  auto solePosition = [&](int f) {
    const control::Frame& frame = model.frames[f];
    return Eigen::Vector3d(world_->bodyPose(frame.body) * frame.X_BF.translation());
  };
  record_.p_WLeftSole = solePosition(left_sole_frame_);
  record_.p_WRightSole = solePosition(right_sole_frame_);
  p_WSoleAnchor_[0] = record_.p_WLeftSole;
  p_WSoleAnchor_[1] = record_.p_WRightSole;
  sole_on_ground_[0] = scenario_.left_support;
  sole_on_ground_[1] = scenario_.right_support;
  p_WCom0_ = control::centerOfMass(model, data_, record_.q);
  record_.p_WCom = p_WCom0_;
  if (controller_->walkingPlan() != nullptr) {
    walking_metrics_.emplace(*controller_, model.nj, scenario_.world.dt);
  }
  // the reach check costs about 0.7 ms a period: only for a controller that reads it and for
  // what logs or shows it (a maxpush trial writes no log and draws nothing)
  if (scenario_.output.log || controller_->readsContactReach()) enableContactReach();
  if (!scenario_.faults.empty()) {
    const auto footBody = [&](int sole_frame) { return model.frames[static_cast<std::size_t>(sole_frame)].body; };
    faults_ = std::make_unique<FaultInjector>(model, scenario_.faults, footBody(left_sole_frame_),
                                              footBody(right_sole_frame_));
  }
}

void SimLoop::enableContactReach() {
  if (!reach_) reach_ = ContactReach::make(scenario_);
  if (reach_) reach_->update(record_.q, record_.v, world_->time());
}

std::optional<WalkingFigures> SimLoop::walkingFigures() const {
  if (!walking_metrics_) return std::nullopt;
  return walking_metrics_->figures();
}

SimLoop::~SimLoop() = default;

void SimLoop::resolvePush(const engine::PushDef& push) {
  const control::Model& model = *scenario_.model;
  const control::Frame& frame = model.frames[model.frameIndex(push.link)];
  push_body_.push_back(frame.body);
  push_X_BF.push_back(frame.X_BF);
  push_impulse_.push_back(Eigen::Vector3d::Zero());
}

void SimLoop::addPush(const engine::PushDef& push) {
  engine::validatePushDef(push);
  if (scenario_.model->findFrame(push.link) < 0) {
    throw std::invalid_argument("push '" + push.name + "': the robot has no link '" + push.link + "'");
  }
  if (push.start < time() - 0.5 * scenario_.world.dt) {
    throw std::invalid_argument("push '" + push.name + "' starts in the past");
  }
  resolvePush(push);
  scenario_.pushes.push_back(push);
  record_.active_pushes.reserve(scenario_.pushes.size());
}

void SimLoop::applyControllerUpdate(const control::ParamValues& params,
                                    const control::Controller::ParamUpdate& update) {
  update(*controller_);
  params_ = params;
  engine::ControllerEvent e;
  e.t = time();
  e.params = params;
  scenario_.events.push_back(std::move(e));
  next_event_ = scenario_.events.size();
}

void SimLoop::setControllerParams(const control::ParamValues& params) {
  applyControllerUpdate(params, controller_->prepareParams(params));
}

void SimLoop::applyDueEvents() {
  const double t = time() + 0.5 * scenario_.world.dt;
  while (next_event_ < scenario_.events.size() && scenario_.events[next_event_].t <= t) {
    const engine::ControllerEvent& e = scenario_.events[next_event_++];
    // the run ends with a status (summary.json says which event and why), not with an
    // exception out of tick() that leaves no summary; the file is read long before, so the
    // message names the event
    try {
      if (!e.params.empty()) {
        controller_->prepareParams(e.params)(*controller_);
        params_ = e.params;
      }
      if (!e.actuation.empty()) replaceActuation(e.actuation);
      if (e.gait || e.stop_walking) replan(e.gait ? &*e.gait : nullptr);
    } catch (const std::invalid_argument& err) {
      event_failure_ = "the event at t = " + number(e.t) + " s: " + err.what();
      return;
    }
  }
}

// the walk in progress continued with `gait`, or stopped (nullptr), now
void SimLoop::replan(const control::GaitDef* gait) {
  const control::WalkingPlanView* view = controller_->walkingPlan();
  if (view == nullptr || !view->plan) {
    throw std::invalid_argument("the controller '" + scenario_.controller.type + "' does not walk");
  }
  // the plan's clock at the next tick
  const double t_plan = time() - view->plan_delay;
  const control::GaitDef def = gait ? *gait : gait_.value_or(control::defaultGaitDef());
  // the steps inside the preview's window stay: its CoM is planned on them
  const double horizon = view->preview_horizon;
  auto plan = std::make_shared<const control::FootstepPlan>(
      gait ? control::replanFootsteps(*view->plan, view->steps_started, def, t_plan, horizon)
           : control::stopFootsteps(*view->plan, view->steps_started, def, t_plan, horizon));
  const Eigen::Vector2d mid = 0.5 * (plan->start[0].p_W + plan->start[1].p_W);
  control::requireValidFootstepPlan(*plan, control::footstepCheckDef(def),
                                    engine::wallLineFacing(scenario_.world.wall, mid));
  controller_->prepareWalkingPlan(plan)(*controller_);
  if (gait) gait_ = *gait;
}

void SimLoop::setGait(const control::GaitDef& gait) {
  replan(&gait);
  engine::ControllerEvent e;
  e.t = time();
  e.gait = gait;
  scenario_.events.push_back(std::move(e));
  next_event_ = scenario_.events.size();
}

void SimLoop::stopWalking() {
  replan(nullptr);
  engine::ControllerEvent e;
  e.t = time();
  e.stop_walking = true;
  scenario_.events.push_back(std::move(e));
  next_event_ = scenario_.events.size();
}

std::vector<control::ParamSpec> SimLoop::actuationParamSpecs() const {
  return control::actuationParamSpecs(control::loopChoice(actuation_params_),
                                      control::sensingChoice(actuation_params_));
}

void SimLoop::replaceActuation(const control::ParamValues& params) {
  const control::Model& model = *scenario_.model;
  control::validateParams(control::actuationParamSpecs(control::loopChoice(params),
                                                       control::sensingChoice(params)),
                          params, model.nj);
  control::TorqueLoopDef loop = control::torqueLoopFromParams(params, model.effortLimits());
  control::JointSensingDef sensing =
      control::jointSensingFromParams(params, 1.0 / scenario_.world.dt, scenario_.actuation.seed);
  control::TorqueLoopState loop_state = control::makeTorqueLoopState(loop);
  if (ticks_ > 0) control::resetTorqueLoop(loop, loop_state, record_.tau_applied);
  loop_def_ = std::move(loop);
  torque_loop_ = std::move(loop_state);
  sensing_def_ = sensing;
  joint_sensing_ = control::makeJointSensingState(sensing_def_, model.nj);
  actuation_params_ = params;
}

void SimLoop::setActuationParams(const control::ParamValues& params) {
  replaceActuation(params);
  engine::ControllerEvent e;
  e.t = time();
  e.actuation = params;
  scenario_.events.push_back(std::move(e));
  next_event_ = scenario_.events.size();
}

// the base state comes from an ideal estimator; the joints go through the sensing model
void SimLoop::sense() {
  const int nj = scenario_.model->nj;
  sensors_.t = world_->time();
  sensors_.q = record_.q;
  sensors_.v = record_.v;
  control::senseJoints(sensing_def_, joint_sensing_, record_.q.tail(nj),
                       record_.v.tail(nj));
  sensors_.q.tail(nj) = joint_sensing_.q;
  sensors_.v.tail(nj) = joint_sensing_.qdot;
  const engine::ContactReport& c = world_->contacts();
  sensors_.left_foot_normal_force = c.left_foot.normal_force;
  sensors_.right_foot_normal_force = c.right_foot.normal_force;
  sensors_.left_foot_cop_W = c.left_foot.cop_W;
  sensors_.right_foot_cop_W = c.right_foot.cop_W;
  if (reach_) {
    const ContactReachState& r = reach_->state();
    sensors_.contact_reach_arm.resize(r.arm.size());
    for (std::size_t i = 0; i < r.arm.size(); ++i) sensors_.contact_reach_arm[i] = static_cast<int>(r.arm[i]);
    sensors_.contact_reach_distance = r.distance;
  }
  sensors_.left_hand_wall_force_W.setZero();
  sensors_.right_hand_wall_force_W.setZero();
  for (const engine::ContactPoint& p : c.points) {
    if (p.surface != engine::ContactSurface::Wall) continue;
    if (p.body == hand_body_[0]) sensors_.left_hand_wall_force_W += p.f_W;
    if (p.body == hand_body_[1]) sensors_.right_hand_wall_force_W += p.f_W;
  }
}

void SimLoop::applyPushes(double t0, double t1) {
  record_.push_force_W.setZero();
  record_.active_pushes.clear();
  for (std::size_t i = 0; i < scenario_.pushes.size(); ++i) {
    const engine::PushDef& push = scenario_.pushes[i];
    const Eigen::Vector3d f_W = engine::meanPushForce(push, t0, t1);
    if (f_W.isZero(0.0)) continue;
    const int body = push_body_[i];
    const Eigen::Vector3d p_B = push_X_BF[i] * engine::pushPoint(push, 0.5 * (t0 + t1));
    engine::BodyForce force;
    force.body = body;
    force.p_W = world_->bodyPose(body) * p_B;
    force.f_W = f_W;
    world_->addBodyForce(force);
    push_impulse_[i] += f_W * (t1 - t0);
    record_.push_force_W += f_W;
    record_.active_pushes.push_back({static_cast<int>(i), force.p_W, f_W});
  }
}

void SimLoop::tick() {
  if (finished()) return;
  applyDueEvents();
  if (!event_failure_.empty()) return;
  const double t0 = world_->time();
  const double dt = scenario_.world.dt;
  sense();
  if (faults_) faults_->corruptSensors(t0, sensors_);
  const auto c0 = std::chrono::steady_clock::now();
  controller_->step(sensors_, command_);
  record_.controller_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
  if (!command_.tau.allFinite()) {
    numerical_failure_ = "controller '" + scenario_.controller.type +
                         "' returned a non-finite torque at t = " + number(t0) + " s";
    return;
  }
  record_.tau_desired = command_.tau;
  const int nj = scenario_.model->nj;
  const control::TorqueLoopDef& loop = loop_def_;
  // the loop starts in the steady state that holds the first command, without a transient
  if (ticks_ == 0) control::resetTorqueLoop(loop, torque_loop_, command_.tau);
  control::stepTorqueLoop(loop, torque_loop_, command_.tau, record_.v.tail(nj),
                          joint_sensing_.qdot, dt);
  record_.tau_applied = torque_loop_.tau_applied;
  if (faults_) {
    faults_->corruptTorques(t0, record_.tau_applied);
    faults_->applyToWorld(t0, *world_);
  }
  world_->setJointTorques(record_.tau_applied);
  applyPushes(t0, world_->timeAfterStep());
  world_->step();
  ++ticks_;
  measure();
  detectFall();
  // the walk's figures stop at a fall: what follows is not walking
  if (walking_metrics_ && !fall_.fell && numerical_failure_.empty()) {
    walking_metrics_->add(record_.t, record_.tau_desired, world_->contacts().zmp_W, record_.p_WCom);
  }
}

void SimLoop::measure() {
  world_->getState(record_.q, record_.v);
  record_.t = world_->time();
  if (!record_.q.allFinite() || !record_.v.allFinite()) {
    numerical_failure_ = "the physics state became non-finite at t = " + number(record_.t) + " s";
    return;
  }
  if (reach_) reach_->update(record_.q, record_.v, record_.t);
  const Eigen::Matrix3Xd& J_Com = control::jacobianCenterOfMass(*scenario_.model, data_, record_.q);
  record_.p_WCom = data_.p_WCom;
  record_.v_WCom = J_Com * record_.v;
  record_.push_impulse_W.setZero();
  for (const Eigen::Vector3d& j : push_impulse_) record_.push_impulse_W += j;
  max_com_deviation_ = std::max(max_com_deviation_, comDeviation());

  const control::Model& model = *scenario_.model;
  auto solePose = [&](int f) {
    const control::Frame& frame = model.frames[f];
    return Eigen::Isometry3d(world_->bodyPose(frame.body) * frame.X_BF);
  };
  auto tilt = [](const Eigen::Isometry3d& X_WS) {
    return std::acos(std::clamp(X_WS.linear()(2, 2), -1.0, 1.0));
  };
  const Eigen::Isometry3d X_WLeftSole = solePose(left_sole_frame_);
  const Eigen::Isometry3d X_WRightSole = solePose(right_sole_frame_);
  record_.p_WLeftSole = X_WLeftSole.translation();
  record_.p_WRightSole = X_WRightSole.translation();
  record_.left_sole_tilt = tilt(X_WLeftSole);
  record_.right_sole_tilt = tilt(X_WRightSole);
  const engine::ContactReport& c = world_->contacts();
  // a slide is measured while the sole touches the ground, from where it last touched down: a
  // lifted foot's swing is not one, nor is the step of a walk
  const Eigen::Vector3d* p_WSole[2] = {&record_.p_WLeftSole, &record_.p_WRightSole};
  const double sole_force[2] = {c.left_foot.normal_force, c.right_foot.normal_force};
  for (int s = 0; s < 2; ++s) {
    const bool on_ground = sole_force[s] > 0.0;
    if (on_ground && !sole_on_ground_[s]) p_WSoleAnchor_[s] = *p_WSole[s];
    if (on_ground) {
      max_sole_slide_[s] = std::max(max_sole_slide_[s], horizontalDistance(*p_WSole[s], p_WSoleAnchor_[s]));
    }
    sole_on_ground_[s] = on_ground;
  }
  if (c.wall_contact && first_wall_contact_ < 0.0) first_wall_contact_ = record_.t;
  // a short history of the measured ZMP for the overlays
  const long trail_every = std::max(1L, std::lround(0.02 / scenario_.world.dt));
  if (ticks_ % trail_every == 0 && c.zmp_W.allFinite()) {
    const std::size_t capacity = 75;
    if (zmp_trail_.size() < capacity) {
      zmp_trail_.push_back(c.zmp_W.head<2>());
    } else {
      zmp_trail_[zmp_trail_next_] = c.zmp_W.head<2>();
    }
    zmp_trail_next_ = (zmp_trail_next_ + 1) % capacity;
  }
  max_wall_force_ = std::max(max_wall_force_, c.wall_normal_force);
}

void SimLoop::detectFall() {
  if (fall_.fell || !numerical_failure_.empty()) return;
  const double base_z = record_.q[2];
  const engine::ContactReport& c = world_->contacts();
  if (base_z < scenario_.fall.min_base_height) {
    fall_ = {true, record_.t, "base below " + number(scenario_.fall.min_base_height) + " m"};
  } else if (c.non_foot_ground_contact) {
    for (const engine::ContactPoint& p : c.points) {
      if (p.surface == engine::ContactSurface::Ground && p.body != c.left_foot.body &&
          p.body != c.right_foot.body) {
        fall_ = {true, record_.t, model().bodies[p.body].name + " touched the ground"};
        break;
      }
    }
  }
  if (!fall_.fell && scenario_.fall.wall_contact) {
    for (const engine::ContactPoint& p : c.points) {
      if (p.surface == engine::ContactSurface::Wall && p.body != hand_body_[0] && p.body != hand_body_[1]) {
        fall_ = {true, record_.t, model().bodies[p.body].name + " touched the wall"};
        break;
      }
    }
  }
}

std::vector<Eigen::Vector2d> SimLoop::zmpTrail() const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(zmp_trail_.size());
  const std::size_t n = zmp_trail_.size();
  const std::size_t first = n < 75 ? 0 : zmp_trail_next_;
  for (std::size_t i = 0; i < n; ++i) out.push_back(zmp_trail_[(first + i) % n]);
  return out;
}

double SimLoop::comDeviation() const { return horizontalDistance(record_.p_WCom, p_WCom0_); }

bool SimLoop::finished() const {
  if (!numerical_failure_.empty() || !event_failure_.empty()) return true;
  const double t = world_->time();
  if (fall_.fell && t >= fall_.time + scenario_.fall.continue_after - 1e-12) return true;
  return t >= scenario_.duration - 0.5 * scenario_.world.dt;
}

RunStatus SimLoop::status() const {
  if (!numerical_failure_.empty()) return RunStatus::NumericalFailure;
  if (!event_failure_.empty()) return RunStatus::EventFailed;
  if (!finished()) return RunStatus::Running;
  return fall_.fell ? RunStatus::Fell : RunStatus::Completed;
}

}  // namespace pushsim::app
