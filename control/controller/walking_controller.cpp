#include "control/controller/walking_controller.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "control/controller/cop_guard.hpp"
#include "control/controller/walking_gain_poses.hpp"
#include "control/model/configuration.hpp"
#include "control/hand/arm_reach.hpp"
#include "control/hand/force_qp1.hpp"
#include "control/hand/trunk_tip.hpp"
#include "control/hand/wall_slack.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "control/model/so3.hpp"
#include "control/walking/footstep_checks.hpp"
#include "control/walking/stance_box.hpp"

namespace pushsim::control {
namespace {

SolePose2 flatPose(const Eigen::Isometry3d& X) {
  SolePose2 p;
  p.p_W = X.translation().head<2>();
  p.yaw = std::atan2(X.linear()(1, 0), X.linear()(0, 0));
  return p;
}

SoleRectangle rectangleOf(const FootGuard& g) { return {g.x_min, g.x_max, g.y_min, g.y_max}; }

// the standing posture's soles as a plan without steps
FootstepPlan standingPlan(const Model& model, const ControllerContext& ctx) {
  Data d(model);
  forwardKinematics(model, d, ctx.q_ref);
  FootstepPlan plan;
  plan.start[0] = flatPose(framePlacement(model, d, model.frameIndex(ctx.left_sole_frame)));
  plan.start[1] = flatPose(framePlacement(model, d, model.frameIndex(ctx.right_sole_frame)));
  return plan;
}

const char* supportName(SupportState s) {
  switch (s) {
    case SupportState::Double: return "double support";
    case SupportState::Left: return "on the left foot";
    case SupportState::Right: return "on the right foot";
  }
  return "?";
}

// a wall point as the force QPs see it: its friction pyramid in the frame (b, t, n), n out of
// the wall, b horizontal along the wall
ContactCandidate handContactCandidate(const ControllerContext::HandContactPoint& c, double fn_max) {
  ContactCandidate cand;
  cand.p_WC = c.p_W;
  const Eigen::Vector3d n = c.normal_W;
  Eigen::Vector3d b = n.cross(Eigen::Vector3d::UnitZ());
  b = b.norm() > 1e-9 ? b.normalized() : Eigen::Vector3d::UnitX();
  cand.R_CW.row(0) = b.transpose();
  cand.R_CW.row(1) = n.cross(b).transpose();
  cand.R_CW.row(2) = n.transpose();
  cand.mu = c.friction;
  cand.fn_max = fn_max;
  return cand;
}

}  // namespace

std::shared_ptr<const WalkingDesign> makeWalkingDesign(const ControllerContext& ctx,
                                                       const ParamValues& params) {
  if (ctx.model == nullptr) throw std::invalid_argument("walking_lqr: the context has no model");
  const Model& model = *ctx.model;
  auto d = std::make_shared<WalkingDesign>();
  d->def = walkingControlDef(params, model.nj);
  d->def.idqp.limit_step = ctx.dt;  // the joint stops look one control period ahead
  if (d->def.arm_posture_weight != d->def.idqp.posture.weight) {
    // the arms' own posture weight: the joints of each hand's chain to the trunk
    Eigen::VectorXd w = Eigen::VectorXd::Constant(model.nj, std::numeric_limits<double>::quiet_NaN());
    for (const std::string* hand : {&ctx.left_hand_frame, &ctx.right_hand_frame}) {
      if (model.findFrame(*hand) < 0 || model.findFrame(ctx.trunk_frame) < 0) continue;
      for (int j : makeArmChain(model, *hand, ctx.trunk_frame).joints) w[j] = d->def.arm_posture_weight;
    }
    d->def.idqp.posture_joint_weight = w;
  }
  const ParamValues lqr = stabilizerParams(params, model.nj);
  d->library = designGainLibrary(ctx, LqrCost::Momentum, lqr, walkingGainPoses(ctx, d->def));
  for (const GainSet& set : d->library->sets) d->pd.push_back(pdDiagGains(model, *set.gains));

  Data data(model);
  forwardKinematics(model, data, ctx.q_ref);
  const Eigen::Isometry3d X_WL = framePlacement(model, data, model.frameIndex(ctx.left_sole_frame));
  const Eigen::Isometry3d X_WR = framePlacement(model, data, model.frameIndex(ctx.right_sole_frame));
  const Eigen::Vector3d p_WCom = centerOfMass(model, data, ctx.q_ref);
  const double com_height = p_WCom.z() - 0.5 * (X_WL.translation().z() + X_WR.translation().z());

  ZmpPreviewDef pd = defaultZmpPreviewDef();
  pd.com_height = com_height;
  pd.period = d->def.preview_period;
  pd.preview_samples = previewSamplesFor(d->def.preview_horizon, pd.period);
  pd.zmp_error_weight = d->def.preview_Qe;
  pd.jerk_change_weight = d->def.preview_R;
  pd.gravity = model.gravity_W.norm();
  d->preview = designZmpPreview(pd);
  if (d->preview.status != ZmpPreviewStatus::Ok) {
    throw std::invalid_argument("walking_lqr: the ZMP preview design failed (" +
                                std::string(toString(d->preview.status)) + "): " + d->preview.message);
  }
  d->preview_ticks = static_cast<int>(std::lround(pd.period / ctx.dt));
  if (d->preview_ticks < 1 || std::abs(d->preview_ticks * ctx.dt - pd.period) > 1e-9) {
    throw std::invalid_argument("walking_lqr: preview_period " + std::to_string(pd.period) +
                                " s must be a multiple of the control period " + std::to_string(ctx.dt) + " s");
  }

  // the ZMP rests at the sole's centre plus the offset (the right sole mirrored)
  const FootGuard left = makeFootGuard(model, ctx.q_ref, ctx.left_sole_frame);
  d->zmp.p_SZmp = rectangleOf(left).center() + d->def.zmp_offset_S;
  validateZmpReferenceDef(d->zmp, rectangleOf(left));

  d->contacts = defaultContactEstimatorDef();
  d->contacts.touchdown_force = d->def.touchdown_force;
  d->contacts.liftoff_force = d->def.liftoff_force;
  d->contacts.missing_timeout = d->def.touchdown_timeout;
  d->contacts.min_touchdown_fraction = d->def.min_swing_fraction;
  validateContactEstimatorDef(d->contacts);

  d->targets.com_height = com_height;
  d->targets.swing = defaultSwingDef();
  d->targets.swing.lift_height = d->def.swing_height;
  d->targets.swing.touchdown_velocity = d->def.touchdown_velocity;
  validateSwingDef(d->targets.swing);
  d->targets.quat_BaseLevel = withoutHeading(baseQuaternion(ctx.q_ref));
  if (d->def.stabilizer == WalkingStabilizer::IdQp) {
    try {
      validateIdQpDef(d->def.idqp);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("walking_lqr: the ID-QP: ") + e.what());
    }
  }

  if (d->def.planner == WalkingPlanner::Mpc) {
    const WalkingControlDef& w = d->def;
    WalkingMpcPlannerDef m;
    m.mpc.samples = w.mpc_samples;
    m.mpc.period = w.mpc_period;
    m.mpc.com_height = com_height;
    m.mpc.gravity = model.gravity_W.norm();
    m.mpc.max_steps = w.mpc_max_steps;
    m.mpc.velocity_weight = w.mpc_velocity_weight;
    m.mpc.zmp_weight = w.mpc_zmp_weight;
    m.mpc.jerk_weight = w.mpc_jerk_weight;
    m.mpc.slack_weight = w.mpc_slack_weight;
    m.mpc.step_weight = w.mpc_step_weight;
    m.mpc.support = rectangleOf(left);
    m.mpc.support_scale = w.mpc_support_scale;
    m.mpc.double_support_scale = w.mpc_double_support_scale;
    // the robot's own reach inside the gait's
    m.mpc.reach.forward = std::min(w.mpc_reach.forward, ctx.reach.forward);
    m.mpc.reach.backward = std::min(w.mpc_reach.backward, ctx.reach.backward);
    m.mpc.reach.width_min = std::max(w.mpc_reach.width_min, ctx.reach.width_min);
    m.mpc.reach.width_max = std::min(w.mpc_reach.width_max, ctx.reach.width_max);
    m.mpc.reach.yaw_max = std::min(w.mpc_reach.yaw_max, ctx.reach.yaw_max);
    m.mpc.wall_clearance = ctx.wall_clearance;
    m.freeze_before = w.mpc_freeze_before;
    m.state_feedback = w.mpc_state_feedback;
    m.feedback_horizon = w.mpc_feedback_horizon;
    try {
      validateWalkingMpcPlannerDef(m);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("walking_lqr: the MPC: ") + e.what());
    }
    d->mpc = m;
    d->mpc_ticks = static_cast<int>(std::lround(w.mpc_period / ctx.dt));
    if (d->mpc_ticks < 1 || std::abs(d->mpc_ticks * ctx.dt - w.mpc_period) > 1e-9) {
      throw std::invalid_argument("walking_lqr: mpc_period " + formatNumber(w.mpc_period) +
                                  " s must be a multiple of the control period " + formatNumber(ctx.dt) + " s");
    }
  }
  return d;
}

WalkingController::WalkingController(const ControllerContext& ctx, const ParamValues& params)
    : ctx_(ctx),
      model_(*ctx.model),
      plan_(ctx.walking_plan ? ctx.walking_plan
                             : std::make_shared<const FootstepPlan>(standingPlan(*ctx.model, ctx))),
      live_(*plan_),
      timeline_(makeGaitTimeline(*plan_)),
      data_(*ctx.model),
      ik_(makeWholeBodyIkModel(*ctx.model, ctx.left_sole_frame, ctx.right_sole_frame)),
      ik_ws_(*ctx.model, ik_),
      q_ref_(ctx.q_ref),
      v_ref_(Eigen::VectorXd::Zero(ctx.model->nv)),
      a_ref_(Eigen::VectorXd::Zero(ctx.model->nv)),
      ff_ws_(*ctx.model),
      tau_ff_(Eigen::VectorXd::Zero(ctx.model->nj)),
      law_ws_(*ctx.model),
      tau_old_(Eigen::VectorXd::Zero(ctx.model->nj)) {
  idqp_result_ = makeIdQpResult(*ctx.model);
  phase_ = initialWalkingPhase(*plan_);
  givenTimings();
  const std::string soles[2] = {ctx.left_sole_frame, ctx.right_sole_frame};
  for (int s = 0; s < 2; ++s) {
    ff_.sole_frame[s] = model_.frameIndex(soles[s]);
    ff_.sole[s] = rectangleOf(makeFootGuard(model_, ctx.q_ref, soles[s]));
    ff_.p_SCentre[s] = ff_.sole[s].center();
  }
  install(makeWalkingDesign(ctx, params));
  if (design_->def.stabilizer == WalkingStabilizer::IdQp) {
    IdQpFrames frames;
    frames.left_sole = ctx.left_sole_frame;
    frames.right_sole = ctx.right_sole_frame;
    if (design_->def.idqp.torso.weight > 0.0 ||
        (design_->def.hand_contact && (design_->def.hand_torso_weight > 0.0 || design_->def.hand_ready_torso_weight > 0.0))) {
      frames.torso = ctx.trunk_frame;
    }
    if (design_->def.hand_contact && !ctx.contacts.empty()) {
      // the hand on the side of the contacts: their mean point in the start frame's y
      const SolePose2 M = startFrame(plan_->start);
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (const ControllerContext::HandContactPoint& c : ctx.contacts) mean += c.p_W.head<2>();
      mean /= static_cast<double>(ctx.contacts.size());
      hand_side_ = (Eigen::Rotation2Dd(-M.yaw) * (mean - M.p_W)).y() >= 0.0 ? 0 : 1;
      frames.hand = hand_side_ == 0 ? ctx.left_hand_frame : ctx.right_hand_frame;
      if (model_.findFrame(ctx.trunk_frame) >= 0) frames.hand_trunk = ctx.trunk_frame;
      hand_frame_ = model_.frameIndex(frames.hand);
      hand_trunk_frame_ = model_.findFrame(ctx.trunk_frame);
      if (hand_trunk_frame_ >= 0) {  // built whatever the parameter: it may be turned on live
        hand_arm_ = makeArmChain(model_, frames.hand, ctx.trunk_frame);
        hand_reach_data_ = std::make_unique<Data>(model_);
      }
      hand_candidates_.resize(ctx.contacts.size());
      for (size_t i = 0; i < ctx.contacts.size(); ++i) hand_candidates_[i].p_W = ctx.contacts[i].p_W;
      for (const ControllerContext::HandContactPoint& c : ctx.contacts) {
        hand_pyramids_.push_back(handContactCandidate(c, design_->def.hand_max_force));
      }
      const int samples = design_->mpc ? design_->mpc->mpc.samples : 1;
      hand_steps_.resize(static_cast<size_t>(samples));
      hand_selection_ = makeContactSelection(samples);
    }
    idqp_model_ = std::make_unique<IdQpModel>(makeIdQpModel(model_, frames, ff_.sole[0], ff_.sole[1]));
    validateIdQpDef(design_->def.idqp, *idqp_model_);
    idqp_ws_ = std::make_unique<IdQpWorkspace>(model_, *idqp_model_);
    idqp_refs_ = holdReferences(model_, *idqp_model_, ctx.q_ref);
    if (idqp_model_->torso_frame >= 0) {
      // the chest keeps its standing attitude relative to the pelvis' target heading
      q_BaseTorso_ = baseQuaternion(ctx.q_ref).conjugate() * idqp_refs_.quat_WTorso;
    }
  }
  Data d(model_);
  preview_ = initialZmpPreviewState(design_->preview, centerOfMass(model_, d, ctx.q_ref).head<2>());
  com_.p_WCom = centerOfMass(model_, d, ctx.q_ref).head<2>();
  com_.p_WZmp = com_.p_WCom;

  planFootstepsView();
  view_.sole = ff_.sole[0];
  view_.phase.reserve(32);
  view_.gain_set.reserve(64);

  Signals& g = sig_;
  g.support = telemetry_.add("support");  // SupportState: 0 double, 1 left, 2 right
  g.gain_set = telemetry_.add("gain_set");
  g.blend = telemetry_.add("gain_blend");  // weight of the new set's law, 1 outside a blend
  g.zmp_ref_x = telemetry_.add("zmp_ref_x");
  g.zmp_ref_y = telemetry_.add("zmp_ref_y");
  g.zmp_cart_x = telemetry_.add("zmp_cart_x");
  g.zmp_cart_y = telemetry_.add("zmp_cart_y");
  g.com_ref_x = telemetry_.add("com_ref_x");
  g.com_ref_y = telemetry_.add("com_ref_y");
  g.com_ref_z = telemetry_.add("com_ref_z");
  g.swing_x = telemetry_.add("swing_ref_x");
  g.swing_y = telemetry_.add("swing_ref_y");
  g.swing_z = telemetry_.add("swing_ref_z");
  g.plan_delay = telemetry_.add("plan_delay");
  g.steps = telemetry_.add("steps_landed");
  g.landing_error = telemetry_.add("landing_error");
  g.max_landing_error = telemetry_.add("max_landing_error");
  g.early = telemetry_.add("early_touchdowns");
  g.late = telemetry_.add("late_touchdowns");
  g.missing = telemetry_.add("missing_touchdowns");
  g.unexpected_liftoffs = telemetry_.add("unexpected_liftoffs");
  g.ik_residual = telemetry_.add("ik_residual");
  g.ik_iterations = telemetry_.add("ik_iterations");
  g.ff_status = telemetry_.add("ff_status");  // FeedforwardStatus: 0 ok, 1 least squares, 2 singular
  g.ff_zmp_x = telemetry_.add("ff_zmp_x");
  g.ff_zmp_y = telemetry_.add("ff_zmp_y");
  g.wrench = telemetry_.add("wrench_guard");
  g.clamps = telemetry_.add("cop_guard_clamps");
  g.feedback = telemetry_.add("lqr_feedback_torque");
  g.updates = telemetry_.add("gain_updates");
  if (planner_) {
    g.mpc_status = telemetry_.add("mpc_status");  // FootstepMpcStatus: 0 optimal, 1 infeasible, ...
    g.mpc_slack = telemetry_.add("mpc_slack");    // max |S_i| of the last solve [m]
    g.mpc_iterations = telemetry_.add("mpc_iterations");
    g.mpc_failures = telemetry_.add("mpc_failures");
    g.mpc_steps = telemetry_.add("mpc_steps");    // previewed steps in the last solve
    g.mpc_step_x = telemetry_.add("mpc_step_x");  // where it puts the next landing [m]
    g.mpc_step_y = telemetry_.add("mpc_step_y");
    g.recoveries = telemetry_.add("recovery_walks");
    // mpc_step_timing adapt: the next step's single support [s] (NaN: none to retime), the
    // slack the MPC needs from the measured state with its given one [m], the changes made
    g.step_timing = telemetry_.add("step_timing");
    g.step_timing_slack = telemetry_.add("step_timing_slack");
    g.retimed_steps = telemetry_.add("retimed_steps");
  }
  if (hand_side_ >= 0) {
    g.hand_phase = telemetry_.add("hand_phase");      // HandPhase: 0 idle, 1 reaching, 2 contact, 3 releasing
    g.hand_contact = telemetry_.add("hand_contact");  // the candidate reached for, -1 none
    g.hand_force = telemetry_.add("hand_force");      // the wall's force on the hand [N]
    g.hand_force_ref = telemetry_.add("hand_force_ref");  // the force asked of the wall [N]
    g.hand_contacts = telemetry_.add("hand_contacts");
    // the same forces per axis, world frame [N] (thesis Fig. 5.7), and N_D of the last solve
    g.hand_force_x = telemetry_.add("hand_force_x");
    g.hand_force_y = telemetry_.add("hand_force_y");
    g.hand_force_z = telemetry_.add("hand_force_z");
    g.hand_force_ref_x = telemetry_.add("hand_force_ref_x");
    g.hand_force_ref_y = telemetry_.add("hand_force_ref_y");
    g.hand_force_ref_z = telemetry_.add("hand_force_ref_z");
    g.hand_slack_free = telemetry_.add("hand_slack_free");
    g.hand_slack = telemetry_.add("hand_slack");  // the slack the hand decides on (hand_slack_axis) [m]
    // the palm and its task's reference (while the task is on; NaN otherwise), world [m]
    g.hand_y = telemetry_.add("hand_y");
    g.hand_ref_y = telemetry_.add("hand_ref_y");
    g.hand_palm_tilt = telemetry_.add("hand_palm_tilt");
    // why the hand last let go the wall: 0 not yet, 1 the slack's calm, 2 the wall's force
    // gone, 3 the held point out of the arm's reach
    g.hand_let_go = telemetry_.add("hand_let_go");
    // the trunk's tip towards the wall at the last period (trunk_tip.hpp): rate [1/s], lean [rad]
    g.hand_tip_rate = telemetry_.add("hand_tip_rate");
    g.hand_tip_angle = telemetry_.add("hand_tip_angle");
    g.mpc_slack_free_fallbacks = telemetry_.add("mpc_slack_free_fallbacks");
  }
  if (idqp_model_) {
    g.idqp_status = telemetry_.add("idqp_status");  // IdQpStatus: 0 ok, 1 infeasible, ...
    g.idqp_iterations = telemetry_.add("idqp_iterations");
    g.idqp_fallbacks = telemetry_.add("idqp_fallbacks");
    g.idqp_limits_active = telemetry_.add("idqp_limits_active");    // joint-stop bounds holding
    g.idqp_limits_relaxed = telemetry_.add("idqp_limits_relaxed");  // ticks solved without them
  }
  telemetry_.state.reserve(64);
  telemetry_.state = supportName(phase_.support);
}

// the plan's footsteps in the view: the start soles, then every step at its touchdown
void WalkingController::planFootstepsView() {
  const FootstepPlan& plan = *plan_;
  view_.footsteps.resize(2 + plan.steps.size());
  for (int s = 0; s < 2; ++s) {
    view_.footsteps[static_cast<size_t>(s)] = {s == 0 ? Side::Left : Side::Right, plan.start[s],
                                               FootstepStatus::Start, 0.0};
  }
  int k = 0;
  for (const GaitPhase& p : timeline_.phases) {
    if (p.type == GaitPhaseType::DoubleSupport || p.step < 0) continue;
    const Footstep& step = plan.steps[static_cast<size_t>(p.step)];
    view_.footsteps[static_cast<size_t>(2 + k++)] = {step.side, step.target, FootstepStatus::Planned, p.t_end};
  }
  view_.plan = plan_;
  view_.replans = replans_;
}

void WalkingController::givenTimings() {
  given_single_support_.resize(plan_->steps.size());
  for (size_t k = 0; k < plan_->steps.size(); ++k) given_single_support_[k] = plan_->steps[k].single_support;
  if (timing_ws_) {
    timing_ws_->live = live_;
    timing_ws_->timeline = timeline_;
  }
}

int WalkingController::stepsStarted() const {
  return phase_.support != SupportState::Double ? phase_.swing_step + 1 : phase_.next_step;
}

namespace {

bool samePose(const SolePose2& a, const SolePose2& b) {
  return (a.p_W - b.p_W).norm() <= 1e-9 && std::abs(wrapAngle(a.yaw - b.yaw)) <= 1e-9;
}

std::string poseText(const SolePose2& p) {
  return "(" + formatNumber(p.p_W.x()) + ", " + formatNumber(p.p_W.y()) + ") m, yaw " +
         formatNumber(p.yaw) + " rad";
}

std::string phaseText(const GaitPhase& p) {
  std::string out = toString(p.type);
  if (p.standing) out = p.step < 0 ? "standing before the walk" : "standing after the walk";
  else if (p.step >= 0 && p.type != GaitPhaseType::DoubleSupport) out += " of step " + std::to_string(p.step);
  else if (p.step >= 0) out += " after step " + std::to_string(p.step);
  else out = "the initial double support";
  if (std::isfinite(p.t_begin)) out += " from " + formatNumber(p.t_begin) + " s";
  if (std::isfinite(p.t_end)) out += " to " + formatNumber(p.t_end) + " s";
  return out;
}

}  // namespace

Controller::ParamUpdate WalkingController::prepareWalkingPlan(std::shared_ptr<const FootstepPlan> plan) const {
  if (!plan) throw std::invalid_argument("walking_lqr: no footstep plan given");
  GaitTimeline timeline;
  try {
    timeline = makeGaitTimeline(*plan);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("walking_lqr: the new plan's timing: ") + e.what());
  }
  const FootstepPlan& old = *plan_;
  const int k = stepsStarted();
  const int n_old = static_cast<int>(old.steps.size());
  const double t_plan = t_next_ - phase_.plan_delay;
  // the soles the feet stand on once the started steps have landed
  SolePose2 soles[2] = {old.start[0], old.start[1]};
  for (int i = 0; i < k; ++i) soles[index(old.steps[static_cast<size_t>(i)].side)] = old.steps[static_cast<size_t>(i)].target;

  // a new walk once nothing swings and nothing is left of the old one (or nothing began): it
  // starts from where the feet stand, later than now, and its steps count from 0
  const bool restart = phase_.support == SupportState::Double && (k == 0 || k == n_old) && plan->t_start >= t_plan;
  if (restart) {
    for (const Side side : {Side::Left, Side::Right}) {
      if (!samePose(plan->start[index(side)], soles[index(side)])) {
        throw std::invalid_argument("walking_lqr: the new walk starts the " + std::string(toString(side)) +
                                    " sole at " + poseText(plan->start[index(side)]) +
                                    ", but it stands at " + poseText(soles[index(side)]));
      }
    }
  } else {
    // a continuation: every step that lifted off stays, with the walk's timing so far
    if (static_cast<int>(plan->steps.size()) < k) {
      throw std::invalid_argument("walking_lqr: " + std::to_string(k) + " steps have lifted off, the new plan has " +
                                  std::to_string(plan->steps.size()));
    }
    if (plan->lift_feet != old.lift_feet) {
      throw std::invalid_argument(std::string("walking_lqr: the walk ") +
                                  (old.lift_feet ? "steps, the new plan only shifts the weight"
                                                 : "only shifts the weight, the new plan steps"));
    }
    for (const Side side : {Side::Left, Side::Right}) {
      if (!samePose(plan->start[index(side)], old.start[index(side)])) {
        throw std::invalid_argument("walking_lqr: the walk started with the " + std::string(toString(side)) +
                                    " sole at " + poseText(old.start[index(side)]) + ", the new plan at " +
                                    poseText(plan->start[index(side)]));
      }
    }
    for (int i = 0; i < k; ++i) {
      const Footstep& was = old.steps[static_cast<size_t>(i)];
      const Footstep& is = plan->steps[static_cast<size_t>(i)];
      const std::string step = "step " + std::to_string(i) + " (" + toString(was.side) + ") has lifted off";
      if (is.side != was.side) {
        throw std::invalid_argument("walking_lqr: " + step + ", the new plan steps with the " +
                                    toString(is.side) + " foot instead");
      }
      if (!samePose(is.target, was.target)) {
        throw std::invalid_argument("walking_lqr: " + step + " towards " + poseText(was.target) +
                                    ", the new plan lands it at " + poseText(is.target));
      }
    }
    const GaitPhase& now_old = timeline_.phases[static_cast<size_t>(phaseIndexFrom(timeline_, phase_.phase_hint, t_plan))];
    const GaitPhase& now_new = timeline.phases[static_cast<size_t>(phaseIndexAt(timeline, t_plan))];
    const auto same = [](double a, double b) { return a == b || std::abs(a - b) <= 1e-9; };
    if (now_old.type != now_new.type || now_old.step != now_new.step || !same(now_old.t_begin, now_new.t_begin) ||
        !same(now_old.t_end, now_new.t_end)) {
      throw std::invalid_argument("walking_lqr: at " + formatNumber(t_plan) + " s the walk is in " +
                                  phaseText(now_old) + ", the new plan in " + phaseText(now_new));
    }
  }
  // the preview's jerk answers a change of the reference inside its window at once: refuse a
  // plan that would throw the CoM planned on the old one off (footstep_replan.hpp)
  // (the MPC replans from the measured state anyway)
  const ReferenceChange change = planner_ ? ReferenceChange{} : referenceChange(timeline, t_plan);
  if (change.zmp_jump > kMaxReplanZmpJump) {
    throw std::invalid_argument(
        "walking_lqr: the new plan changes the ZMP reference from " + formatNumber(change.t_first) + " s on, " +
        formatNumber(change.t_first - t_plan) + " s ahead inside the preview's " +
        formatNumber(view_.preview_horizon) + " s: the CoM planned on the old one would move its ZMP by " +
        formatNumber(change.zmp_jump) + " m at once (more than " + formatNumber(kMaxReplanZmpJump) +
        " m). Change the walk earlier, or start a new one once the robot stands");
  }
  auto shared = std::make_shared<const GaitTimeline>(std::move(timeline));
  return [plan = std::move(plan), shared, restart, tick = tick_](Controller& c) {
    auto& w = static_cast<WalkingController&>(c);
    // checked against the walk of this tick: a tick in between may have lifted a foot off
    if (w.tick_ != tick) {
      throw std::logic_error("walking_lqr: a plan prepared before tick " + std::to_string(tick) +
                             " applied before tick " + std::to_string(w.tick_));
    }
    w.usePlan(plan, *shared, restart);
  };
}

WalkingController::ReferenceChange WalkingController::referenceChange(const GaitTimeline& timeline,
                                                                      double t_plan) const {
  const WalkingDesign& d = *design_;
  const ZmpPreviewGains& g = d.preview;
  const Eigen::Index n = zmp_window_.cols();
  Eigen::Matrix2Xd was(2, n), will(2, n);
  zmpReferenceWindow(timeline_, d.zmp, t_plan, g.def.period, was);
  zmpReferenceWindow(timeline, d.zmp, t_plan, g.def.period, will);
  // u = -Gi E - Gx x - sum_j Gd(j) p_ref(j), E taking the error at sample 0: the change of u
  // per axis, and the cart-table ZMP's answer over one period, h/g T du
  Eigen::Vector2d du = g.Gi * (will.col(0) - was.col(0));
  ReferenceChange out;
  for (Eigen::Index j = 0; j < n; ++j) {
    const bool differs = (will.col(j) - was.col(j)).cwiseAbs().maxCoeff() > 1e-9;
    if (differs && !std::isfinite(out.t_first)) out.t_first = t_plan + static_cast<double>(j) * g.def.period;
    if (j > 0) du -= g.Gd[j - 1] * (will.col(j) - was.col(j));
  }
  out.zmp_jump = g.def.com_height / g.def.gravity * g.def.period * du.norm();
  return out;
}

void WalkingController::usePlan(std::shared_ptr<const FootstepPlan> plan, GaitTimeline timeline, bool restart) {
  // the steps that have lifted off keep where the MPC put them
  const int started = restart ? 0 : stepsStarted();
  FootstepPlan live = *plan;
  for (int i = 0; i < started && i < static_cast<int>(live.steps.size()); ++i) {
    live.steps[static_cast<size_t>(i)].target = live_.steps[static_cast<size_t>(i)].target;
  }
  live_ = std::move(live);
  plan_ = std::move(plan);
  timeline_ = std::move(timeline);
  givenTimings();
  solve_now_ = true;
  recovering_ = false;  // startRecovery sets it again for its own plan
  if (restart) {
    landed_before_plan_ = phase_.steps_landed;
    retarget_.active = false;
    if (planner_) planner_->frozen_step = -1;
  }
  // the phase state indexes the plan's steps: a new walk's count from 0; the hint is only a
  // search start (phaseIndexFrom gives the same answer from any)
  if (restart) phase_.next_step = 0;
  phase_.phase_hint = 0;
  ++replans_;
  planFootstepsView();
}

void WalkingController::install(std::shared_ptr<const WalkingDesign> design) {
  design_ = std::move(design);
  const GainLibrary& lib = *design_->library;
  cop_guards_.clear();
  wrench_guards_.clear();
  wrench_data_.clear();
  for (const GainSet& set : lib.sets) {
    cop_guards_.push_back(set.cop_guard);
    wrench_guards_.push_back(set.wrench_guard);
    wrench_data_.push_back(std::make_unique<ContactWrenchGuardData>(model_, set.wrench_guard));
  }
  zmp_window_.setZero(2, design_->preview.def.preview_samples + 1);
  view_.preview_dt = design_->preview.def.period;
  view_.preview_horizon = design_->preview.def.period * design_->preview.def.preview_samples;
  view_.zmp_ref_W.resize(static_cast<size_t>(zmp_window_.cols() / 8 + 1));
  set_ = -1;
  blend_from_ = -1;
  if (design_->mpc) {
    // a new MPC solves at the next tick; the walk's counters carry on
    auto planner = std::make_unique<WalkingMpcPlanner>(makeWalkingMpcPlanner(*design_->mpc));
    if (planner_) {
      planner->solves = planner_->solves;
      planner->failures = planner_->failures;
      planner->frozen_step = planner_->frozen_step;
      planner->frozen_p_W = planner_->frozen_p_W;
      // the last plan carries over to the next solve if it has the new MPC's sizes (then the
      // tick that copies results into it does not allocate)
      const FootstepMpcResult& was = planner_->plan;
      if (planner_->has_plan && was.jerk_W.cols() == planner->plan.jerk_W.cols() &&
          was.p_WStep.cols() == planner->plan.p_WStep.cols()) {
        planner->plan = was;
        planner->has_plan = true;
        planner->t_plan_solved = planner_->t_plan_solved;
      }
    }
    planner_ = std::move(planner);
    solve_now_ = true;
    timing_ws_.reset();
    timing_ = StepTimingChoice{};
    if (design_->def.mpc_step_timing) {
      timing_ws_ = std::make_unique<StepTimingWorkspace>(
          makeStepTimingWorkspace(design_->def.mpc_timing, design_->mpc->mpc));
      timing_ws_->live = live_;  // sized for the plan: the candidates' copies do not allocate
      timing_ws_->timeline = timeline_;
    }
    const int N = design_->mpc->mpc.samples;
    view_.mpc = true;
    view_.mpc_com_W.assign(static_cast<size_t>(N), Eigen::Vector2d::Zero());
    view_.mpc_zmp_W.assign(static_cast<size_t>(N), Eigen::Vector2d::Zero());
    view_.mpc_slack_W.assign(static_cast<size_t>(N), Eigen::Vector2d::Zero());
    view_.mpc_steps.reserve(static_cast<size_t>(design_->mpc->mpc.max_steps));
  }
  // the guards' soles stand where the feet really are
  for (const Side side : {Side::Left, Side::Right}) {
    if (!supports(phase_.support, side)) continue;
    landed(side);
  }
}

Controller::ParamUpdate WalkingController::prepareParams(const ParamValues& params) const {
  std::shared_ptr<const WalkingDesign> design = makeWalkingDesign(ctx_, params);
  if (design->def.planner != design_->def.planner) {
    throw std::invalid_argument("walking_lqr: planner is fixed once the run starts");
  }
  if (design->def.hand_contact != design_->def.hand_contact) {
    throw std::invalid_argument("walking_lqr: hand_contact is fixed once the run starts");
  }
  if (design->def.stabilizer != design_->def.stabilizer) {
    throw std::invalid_argument("walking_lqr: stabilizer is fixed once the run starts");
  }
  if (idqp_model_) validateIdQpDef(design->def.idqp, *idqp_model_);
  return [design = std::move(design)](Controller& c) {
    auto& w = static_cast<WalkingController&>(c);
    w.install(design);
    ++w.updates_;
  };
}

GainsInUse WalkingController::gainsInUse() const {
  if (set_ < 0) return {};
  const GainSet& set = design_->library->sets[static_cast<size_t>(set_)];
  return {&set.gains->K, set.label};
}

void WalkingController::measureSoles(const Sensors& s) {
  forwardKinematics(model_, data_, s.q);
  for (int i = 0; i < 2; ++i) measured_[i] = flatPose(framePlacement(model_, data_, ff_.sole_frame[i]));
  if (hand_frame_ >= 0) {  // telemetry
    const Eigen::Isometry3d X_WPalm = framePlacement(model_, data_, hand_frame_);
    hand_p_W_ = X_WPalm.translation();
    hand_normal_P_W_ = X_WPalm.linear().col(2);
  }
}

void WalkingController::landed(Side side) {
  const int frame = ff_.sole_frame[index(side)];
  const std::string& name = model_.frames[static_cast<size_t>(frame)].name;
  const Eigen::Isometry3d X_WS = phase_.stance[index(side)].isometry();
  for (CopGuard& g : cop_guards_) {
    for (FootGuard& foot : g.feet) {
      if (foot.sole_frame == name) foot.X_WS = X_WS;
    }
  }
  for (ContactWrenchGuard& g : wrench_guards_) {
    for (FootGuard& foot : g.soles) {
      if (foot.sole_frame == name) foot.X_WS = X_WS;
    }
  }
}

void WalkingController::stabilize(const Sensors& s, Eigen::VectorXd& tau) {
  const WalkingDesign& d = *design_;
  if (idqp_model_) {
    // the ID-QP tracks what the walking layers want: the targets and the IK's joints as the
    // posture; a failed solve hands this tick to the LQR library below
    const int nj = model_.nj;
    idqp_refs_.targets = targets_;
    if (idqp_model_->torso_frame >= 0) idqp_refs_.quat_WTorso = targets_.quat_WBase * q_BaseTorso_;
    if (hand_side_ >= 0) {
      const Eigen::Vector3d& f = hand_side_ == 0 ? s.left_hand_wall_force_W : s.right_hand_wall_force_W;
      const double along = hand_.contact >= 0 ? f.dot(ctx_.contacts[static_cast<size_t>(hand_.contact)].normal_W) : f.norm();
      hand_force_peak_ = std::max(hand_force_peak_, along);
      handReference(s);
    }
    idqp_refs_.q_posture = q_ref_.tail(nj);
    idqp_refs_.v_posture = v_ref_.tail(nj);
    idqp_refs_.a_posture = a_ref_.tail(nj);
    idqp_status_ = solveIdQp(model_, *idqp_model_, d.def.idqp, *idqp_ws_, phase_.support, s.q, s.v,
                             idqp_refs_, idqp_result_);
    if (idqp_status_ == IdQpStatus::Ok) {
      tau = idqp_result_.tau;
      telemetry_.values[sig_.feedback] = (tau - tau_ff_).norm();
      blend_weight_ = 1.0;
      set_ = -1;
      guarded_ = FootGuardsOutcome{};
      return;
    }
    ++idqp_fallbacks_;
  }
  const GainLibrary& lib = *d.library;
  const int support = static_cast<int>(phase_.support);
  const int set = nearestGainSet(lib, phase_.support, q_ref_);
  if (set != set_) {
    blend_from_ = set_;
    t_blend_ = s.t;
    set_ = set;
    guards_state_[support].cop.has_prev = false;
  }
  const GainSet& g = lib.sets[static_cast<size_t>(set_)];
  lqrLaw(model_, g.gains->K, tau_ff_, q_ref_, v_ref_, s.q, s.v, law_ws_, tau);
  telemetry_.values[sig_.feedback] = (tau - tau_ff_).norm();
  blend_weight_ = 1.0;
  if (blend_from_ >= 0) {
    const double a = (s.t - t_blend_) / d.def.blend_time;
    if (a >= 1.0) {
      blend_from_ = -1;
    } else {
      blend_weight_ = a;
      const GainSet& old = lib.sets[static_cast<size_t>(blend_from_)];
      if (d.def.blend == GainBlend::Direct) {
        lqrLaw(model_, old.gains->K, tau_ff_, q_ref_, v_ref_, s.q, s.v, law_ws_, tau_old_);
        tau = a * tau + (1.0 - a) * tau_old_;
      } else {
        // old LQR -> the new set's independent-joint PD -> new LQR (thesis sec. 4.4)
        const PdDiagGains& pd = d.pd[static_cast<size_t>(set_)];
        const int nj = model_.nj;
        if (a < 0.5) {
          lqrLaw(model_, old.gains->K, tau_ff_, q_ref_, v_ref_, s.q, s.v, law_ws_, tau_old_);
          const double b = 2.0 * a;
          tau = (1.0 - b) * tau_old_ +
                b * (tau_ff_ + pd.kp.cwiseProduct(q_ref_.tail(nj) - s.q.tail(nj)) +
                     pd.kd.cwiseProduct(v_ref_.tail(nj) - s.v.tail(nj)));
        } else {
          const double b = 2.0 * a - 1.0;
          tau = b * tau + (1.0 - b) * (tau_ff_ + pd.kp.cwiseProduct(q_ref_.tail(nj) - s.q.tail(nj)) +
                                       pd.kd.cwiseProduct(v_ref_.tail(nj) - s.v.tail(nj)));
        }
      }
    }
  }
  guarded_ = applyFootGuards(model_, g.ctx, wrench_guards_[static_cast<size_t>(set_)],
                             *wrench_data_[static_cast<size_t>(set_)], cop_guards_[static_cast<size_t>(set_)],
                             guards_state_[support], s, tau);
}

void WalkingController::step(const Sensors& s, Command& cmd) {
  const WalkingDesign& d = *design_;
  measureSoles(s);
  const double f[2] = {s.left_foot_normal_force, s.right_foot_normal_force};
  const SupportState before = phase_.support;
  const WalkingPhaseEvents ev = advanceWalkingPhase(d.contacts, live_, timeline_, phase_, s.t, ctx_.dt, f, measured_);
  if (ev.touchdown) landed(swingFoot(before));
  if (ev.liftoff) retarget_.active = false;

  // plan: the preview steps at its own period, on tick multiples; the MPC every MPC period
  if (planner_) {
    checkRecovery(s, s.t - phase_.plan_delay);  // a recovery walk is planned this tick
    if (solve_now_ || tick_ - mpc_tick_ >= d.mpc_ticks) planMpc(s, s.t - phase_.plan_delay);
    if (planner_->has_plan) com_ = walkingMpcReferenceAt(*planner_, s.t);
  } else {
    if (tick_ % d.preview_ticks == 0) {
      zmpReferenceWindow(timeline_, d.zmp, s.t - phase_.plan_delay, d.preview.def.period, zmp_window_);
      stepZmpPreview(d.preview, preview_, zmp_window_);
      preview_tick_ = tick_;
    }
    com_ = zmpPreviewReferenceAt(d.preview, preview_, static_cast<double>(tick_ - preview_tick_) * ctx_.dt);
  }

  // reference
  walkingTargets(d.targets, live_, phase_, com_, s.t, targets_, swing_, retarget_.active ? &retarget_ : nullptr);
  ik_result_ = solveWholeBodyIk(model_, ik_, ik_def_, ik_ws_, targets_, ctx_.q_ref, q_ref_, v_ref_, a_ref_);
  const bool support[2] = {supports(phase_.support, Side::Left), supports(phase_.support, Side::Right)};
  ff_status_ = computeFeedforwardTorque(model_, ff_, d.def.distribution, ff_ws_, support, q_ref_, v_ref_,
                                        a_ref_, tau_ff_);

  stabilize(s, cmd.tau);
  publish(s);
  ++tick_;
  t_next_ = s.t + ctx_.dt;
}

// standing with nothing left to walk: every step landed and the plan's final double support
// over (the final double support still recentres the weight, with the MPC's tighter box)
bool WalkingController::standingStill(double t_plan) const {
  if (phase_.support != SupportState::Double || phase_.next_step < static_cast<int>(live_.steps.size())) {
    return false;
  }
  return timeline_.phases[static_cast<size_t>(phaseIndexFrom(timeline_, phase_.phase_hint, t_plan))].standing;
}

void WalkingController::planMpc(const Sensors& s, double t_plan) {
  const WalkingDesign& d = *design_;
  WalkingMpcPlanner& planner = *planner_;
  const Eigen::Matrix3Xd& J = jacobianCenterOfMass(model_, data_, s.q);
  WalkingMpcState st;
  st.t = s.t;
  st.t_plan = t_plan;
  st.p_WCom = data_.p_WCom.head<2>();
  st.v_WCom.noalias() = J.topRows<2>() * s.v;
  st.reference = com_;
  st.v_WComRef = nominalPlanVelocity(timeline_, t_plan, planner.mpc->def.samples * planner.mpc->def.period);
  if (recovering_) st.state_feedback = d.def.recovery_state_feedback;
  if (hand_side_ >= 0) {
    refreshHandCandidates(s);
    const int n_d = d.def.hand_slack_delay ? handSlackDelay(s.t) : 0;
    if (d.def.hand_measured_slack) {
      st.probe_measured = true;
      st.probe_slack_free_samples = n_d;
    } else {
      st.slack_free_samples = n_d;
    }
  }

  const bool swinging = phase_.support != SupportState::Double;
  const int swing = phase_.swing_step;
  const SolePose2 was = swinging ? live_.steps[static_cast<size_t>(swing)].target : SolePose2{};
  if (timing_ws_) adaptStepTiming(st);
  planWalkingMpc(planner, *plan_, live_, timeline_, phase_, st, ctx_.wall);
  mpc_tick_ = tick_;
  solve_now_ = false;
  publishMpcPlan();
  if (hand_side_ >= 0) stepHand(s);

  // the swing in flight follows its moved target smoothly (swing_retarget.hpp)
  if (swinging) {
    Footstep& step = live_.steps[static_cast<size_t>(swing)];
    if ((step.target.p_W - was.p_W).norm() > 1e-9) {
      const SwingTiming timing = swingTiming(d.targets.swing, step.single_support);
      const double t_swing = s.t - phase_.t_liftoff;
      if (t_swing >= timing.t_horizontal_end - 0.02) {
        // too late to move it without a jump: it stays, and stays frozen
        step.target = was;
        planner.frozen_step = swing;
        planner.frozen_p_W = was.p_W;
      } else if (t_swing >= timing.t_horizontal_begin) {
        const int side = index(swingFoot(phase_.support));
        SwingReference now = swingReference(d.targets.swing, phase_.stance[side], was, step.single_support, t_swing);
        applySwingRetarget(retarget_, t_swing, now);
        retarget_ = retargetSwing(now, t_swing, step.target, timing.t_horizontal_end);
      }
    }
  }

}

// the next step's swing from the MPC solved at its candidate timings (step_timing.hpp); a new
// duration is a new plan, like a replan: the given plan with that step retimed, and the rest
// of the walk moved with it
void WalkingController::adaptStepTiming(const WalkingMpcState& st) {
  const int k = stepsStarted();
  if (k >= static_cast<int>(given_single_support_.size())) {
    timing_ = StepTimingChoice{};
    return;
  }
  timing_ = chooseStepTiming(design_->def.mpc_timing, *planner_, *timing_ws_, *plan_, live_, timeline_, phase_, st,
                             ctx_.wall, given_single_support_[static_cast<size_t>(k)]);
  if (timing_.step < 0) return;
  Footstep& step = live_.steps[static_cast<size_t>(timing_.step)];
  if (timing_.single_support == step.single_support) return;
  auto retimed = std::make_shared<FootstepPlan>(*plan_);
  retimed->steps[static_cast<size_t>(timing_.step)].single_support = timing_.single_support;
  step.single_support = timing_.single_support;
  retimeGaitTimeline(*retimed, timeline_);
  plan_ = std::move(retimed);
  ++retimed_steps_;
  planFootstepsView();
}

// standing, a push the ankles cannot hold starts a recovery walk: the measured DCM outside the
// soles' box scaled about its centre (the capture point criterion). Checked every tick, not
// with the MPC: a push of 0.1 s takes the DCM out within the period, and the 0.1 s the check
// used to wait was a sixth of the time a forward fall leaves
void WalkingController::checkRecovery(const Sensors& s, double t_plan) {
  const WalkingDesign& d = *design_;
  if (d.def.recovery_steps <= 0 || !standingStill(t_plan)) return;
  recovering_ = false;
  const Eigen::Matrix3Xd& J = jacobianCenterOfMass(model_, data_, s.q);
  Eigen::Vector2d v_WCom;
  v_WCom.noalias() = J.topRows<2>() * s.v;
  const Eigen::Vector2d dcm_W = data_.p_WCom.head<2>() + v_WCom / planner_->mpc->omega;
  if (!insideStanceBox(stanceBox(phase_.stance, ff_.sole[0], 1.0), dcm_W, d.def.recovery_dcm_scale)) {
    startRecovery(t_plan, dcm_W);
  }
}

// the MPC's horizon in the view: it changes with a solve only (the input is the one that gave
// the plan, so the previewed steps and their sides agree)
void WalkingController::publishMpcPlan() {
  const WalkingMpcPlanner& planner = *planner_;
  view_.mpc_failures = planner.failures;
  if (planner.result.status != FootstepMpcStatus::Optimal) return;
  const FootstepMpcResult& r = planner.plan;
  for (size_t i = 0; i < view_.mpc_com_W.size(); ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    view_.mpc_com_W[i] = r.p_WCom.col(k);
    view_.mpc_zmp_W[i] = r.p_WZmp.col(k);
    view_.mpc_slack_W[i] = r.slack_W.col(k);
  }
  view_.mpc_steps.clear();
  for (int j = 0; j < r.num_steps; ++j) {
    const FootstepMpcStep& st = planner.input.steps[static_cast<size_t>(j)];
    view_.mpc_steps.push_back({st.side, SolePose2{r.p_WStep.col(j), st.yaw}, FootstepStatus::Planned, 0.0});
  }
  view_.mpc_max_slack = r.max_slack;
}

void WalkingController::startRecovery(double t_plan, const Eigen::Vector2d& dcm_W) {
  const WalkingDesign& d = *design_;
  // the first foot to step is the one on the side the DCM runs to
  const SolePose2 M = startFrame(phase_.stance);
  const Eigen::Vector2d dcm_M = Eigen::Rotation2Dd(-M.yaw) * (dcm_W - M.p_W);
  const Side first = dcm_M.y() >= 0.0 ? Side::Left : Side::Right;
  GaitTiming timing;
  timing.single_support = d.def.recovery_single_support;
  timing.double_support = d.def.recovery_double_support;
  timing.t_start = t_plan;
  timing.initial_double_support = d.def.recovery_shift;
  timing.final_double_support = 1.0;
  // an event, like a replan: the new plan and its timeline are the allocations of this tick
  auto plan = std::make_shared<const FootstepPlan>(walkInPlace(phase_.stance, d.def.recovery_steps, first, timing));
  usePlan(plan, makeGaitTimeline(*plan), true);
  recovering_ = true;
  ++recoveries_;
}

// the MIQP of eqs. 5.19-5.20 (Alg. 1, not in contact): among the candidates the hand reaches as
// soon as the nearest one (within the same MPC sample: N_D = ceil(t_reach / T) of the nearest),
// the point whose forces realize the MPC's slack from sample N_D on at the least cost; -1 if
// none can, or no slack is left by then (the caller then takes the nearest)
int WalkingController::selectHandContact() {
  const WalkingDesign& d = *design_;
  const FootstepMpcResult& r = handPlan();
  const double T = planner_->mpc->def.period;
  const int N = static_cast<int>(r.slack_W.cols());
  const int k = nearestHandCandidate();
  if (k < 0) return -1;
  HandPhaseState idle;
  const int n_d = handSlackFreeSamples(d.def.hand, idle, hand_candidates_[static_cast<size_t>(k)].distance, T, N);
  const double z = planner_->mpc->def.com_height;
  HandDef hd;
  hd.mass = model_.total_mass;
  hd.gravity = model_.gravity_W.norm();
  int n = 0;
  for (int i = std::max(n_d - 1, 0); i < N; ++i) {
    if (r.slack_W.col(i).norm() <= 1e-4) continue;  // below a tenth of a millimetre: the penalty's residue
    HorizonStep& st = hand_steps_[static_cast<size_t>(n++)];
    st.com.p_WCom = Eigen::Vector3d(r.p_WCom(0, i), r.p_WCom(1, i), z);
    st.com.a_WCom_xy = hd.gravity / z * (r.p_WCom.col(i) - r.p_WZmp.col(i));
    st.dZ = r.slack_W.col(i);
  }
  if (n == 0) return -1;
  const auto in_time = [&](int i) {
    const HandCandidate& c = hand_candidates_[static_cast<size_t>(i)];
    return c.arm >= 0 && handSlackFreeSamples(d.def.hand, idle, c.distance, T, N) <= n_d;
  };
  selectContact(hd, ContactSelectionDef{}, std::span<const HorizonStep>(hand_steps_.data(), static_cast<size_t>(n)),
                hand_pyramids_, in_time, hand_selection_);
  return hand_selection_.status == HandStatus::Optimal ? hand_selection_.best : -1;
}

// the solve the hand decides on: the probe from the measured state when there is one
const FootstepMpcResult& WalkingController::handPlan() const {
  return planner_->has_probe ? planner_->probe : planner_->result;
}

// the candidates the hand on our side reaches now (the app's check, through Sensors)
void WalkingController::refreshHandCandidates(const Sensors& s) {
  const bool known = s.contact_reach_arm.size() == hand_candidates_.size() &&
                     s.contact_reach_distance.size() == hand_candidates_.size();
  for (size_t i = 0; i < hand_candidates_.size(); ++i) {
    const bool ours = known && s.contact_reach_arm[i] == hand_side_;
    hand_candidates_[i].arm = ours ? hand_side_ : -1;
    hand_candidates_[i].distance = ours ? s.contact_reach_distance[i] : 0.0;
  }
}

// Alg. 1 step 2, N_D: the MPC samples before the hand can push. Idle (or letting go), the
// reach-time model's to the nearest candidate within reach; reaching, what is left of the
// reach under way; in contact none. With nothing within reach, 0: the slack is then the soft
// bound it is without a hand (N_D = N would make every push the steps cannot capture an
// infeasible plan)
int WalkingController::handSlackDelay(double t) const {
  const double T = planner_->mpc->def.period;
  const int N = planner_->mpc->def.samples;
  switch (hand_.phase) {
    case HandPhase::Contact: return 0;
    case HandPhase::Reaching: {
      const double left = std::max(hand_t0_ + hand_T_ - t, 0.0);
      return std::clamp(static_cast<int>(std::ceil(left / T - 1e-9)), 0, N);
    }
    case HandPhase::Idle:
    case HandPhase::Releasing: break;
  }
  const int k = nearestHandCandidate();
  if (k < 0) return 0;
  return handSlackFreeSamples(design_->def.hand, HandPhaseState{}, hand_candidates_[static_cast<size_t>(k)].distance, T, N);
}

// the candidate our palm reaches with the least travel (the app's check), -1: none within reach
int WalkingController::nearestHandCandidate() const {
  int nearest = -1;
  for (size_t i = 0; i < hand_candidates_.size(); ++i) {
    const HandCandidate& c = hand_candidates_[i];
    if (c.arm >= 0 && (nearest < 0 || c.distance < hand_candidates_[static_cast<size_t>(nearest)].distance)) {
      nearest = static_cast<int>(i);
    }
  }
  return nearest;
}

// the slack Alg. 1 decides on: all of it, or what a push on the wall can give (wall_slack.hpp)
double WalkingController::handSlack(const FootstepMpcResult& plan) const {
  if (!design_->def.hand_slack_along_normal) return plan.max_slack;
  double s = 0.0;
  for (const ControllerContext::HandContactPoint& c : ctx_.contacts) {
    s = std::max(s, slackTowardsNormal(plan.slack_W, c.normal_W));
  }
  return s;
}

// the trunk's tip towards the wall (trunk_tip.hpp), for the tip trigger and the telemetry
// @pre data_ posed at s.q
void WalkingController::measureTrunkTip(const Sensors& s) {
  trunk_tip_rate_ = 0.0;
  trunk_tip_angle_ = 0.0;
  if (hand_trunk_frame_ < 0 || ctx_.contacts.empty()) return;
  const TrunkTip tip = trunkTip(model_, data_, hand_trunk_frame_, s.v, ctx_.contacts.front().normal_W);
  trunk_tip_rate_ = tip.rate;
  trunk_tip_angle_ = tip.angle;
}

// thesis Alg. 1 after the MPC: its slack decides, the reach comes from the app's check
void WalkingController::stepHand(const Sensors& s) {
  const WalkingDesign& d = *design_;
  const FootstepMpcResult& plan = handPlan();
  HandPhaseInput in;
  in.t = s.t;
  hand_slack_ = plan.status == FootstepMpcStatus::Optimal ? handSlack(plan) : 0.0;
  in.max_slack = hand_slack_;
  in.candidates = hand_candidates_;
  in.hand_force = hand_force_peak_;  // the largest since the last period: a touch between two
                                     // solves counts
  hand_force_peak_ = 0.0;
  // in contact: the force that shifts the ZMP by the first sample's slack (QP1, eqs.
  // 5.12-5.15). When the wall cannot give it (the slack asks for a pull: the body moves away
  // from the wall), the slack is none of the hand's business, and its calm lets go
  hand_f_W_.setZero();
  if (hand_.phase == HandPhase::Contact && plan.status == FootstepMpcStatus::Optimal) {
    HandDef hd;
    hd.mass = model_.total_mass;
    hd.gravity = model_.gravity_W.norm();
    ComState com;
    com.p_WCom = data_.p_WCom;
    const double z = planner_->mpc->def.com_height;
    com.p_WCom.z() = z;
    com.a_WCom_xy = hd.gravity / z * (plan.p_WCom.col(0) - plan.p_WZmp.col(0));
    const HandForce f = solveQp1(hd, com, plan.slack_W.col(0), hand_pyramids_[static_cast<size_t>(hand_.contact)]);
    if (f.status == HandStatus::Optimal) {
      if (d.def.hand_force) hand_f_W_ = f.f_W;
    } else if (d.def.hand_measured_slack) {
      in.max_slack = 0.0;
    }
  }
  if (hand_.phase == HandPhase::Contact && hand_reach_data_ && d.def.hand_release_out_of_reach) {
    // the arm's own IK from the body's pose now, to the point it holds (arm_reach.hpp): it
    // starts at the arm's angles, where the palm already is, so a point still in reach takes
    // an iteration or two
    in.held_in_reach = solveArmReach(model_, *hand_reach_data_, hand_arm_, ArmReachDef{}, s.q,
                                     ctx_.contacts[static_cast<size_t>(hand_.contact)].p_W)
                           .reached;
  }
  // one pass for the tip, and for the palm's and the trunk's poses a reach or a release takes
  forwardKinematics(model_, data_, s.q);
  measureTrunkTip(s);
  in.tipping = (d.def.hand_tip_rate > 0.0 && trunk_tip_rate_ > d.def.hand_tip_rate) ||
               (d.def.hand_tip_angle > 0.0 && trunk_tip_angle_ > d.def.hand_tip_angle);
  if (in.tipping && d.def.hand_tip_reach > 0.0) {
    // a long reach tips the walk more than the push it answers (docs/hand.md sec. 14)
    const int k = nearestHandCandidate();
    in.tipping = k >= 0 && hand_candidates_[static_cast<size_t>(k)].distance <= d.def.hand_tip_reach;
  }
  if (hand_.phase == HandPhase::Idle && in.max_slack > d.def.hand.slack_threshold) in.preferred = selectHandContact();
  const HandPhaseEvents ev = stepHandPhase(d.def.hand, hand_, in);
  if (ev.release) hand_let_go_ = ev.out_of_reach ? 3 : ev.lost ? 2 : 1;
  if (ev.reach) {
    hand_p0_ = framePlacement(model_, data_, hand_frame_).translation();
    if (hand_trunk_frame_ >= 0) {
      hand_p_TrunkRest_ = framePlacement(model_, data_, hand_trunk_frame_).inverse() * hand_p0_;
    }
    const ControllerContext::HandContactPoint& c = ctx_.contacts[static_cast<size_t>(hand_.contact)];
    // the quintic ends hand_approach_gap off the wall, and the palm goes in from there at
    // hand_approach_speed: a quintic into the wall meets it at speed, and the touch was an
    // impact of up to 3 kN for a millisecond (docs/hand.md sec. 11)
    hand_goal_ = c.p_W + d.def.hand_approach_gap * c.normal_W;
    hand_normal_W_ = c.normal_W;
    // the palm turned to face the wall: the smallest rotation that takes its normal (the hand
    // frame's z, robot.yaml's convention) from where it points now to within hand_palm_tilt of
    // -n, so that the palm and not an edge of the 8 x 3.5 x 10 cm hand meets the wall; the
    // wrist's stops (l_wrist_fe 1.2 rad) leave a palm flat on the wall only with the forearm
    // beside it (docs/hand.md sec. 12)
    const Eigen::Matrix3d R_W0 = framePlacement(model_, data_, hand_frame_).linear();
    hand_quat_W0_ = Eigen::Quaterniond(R_W0);
    const Eigen::AngleAxisd turn(Eigen::Quaterniond::FromTwoVectors(R_W0.col(2), -c.normal_W.normalized()));
    hand_turn_W_ = std::max(turn.angle() - d.def.hand_palm_tilt, 0.0) * turn.axis();
    hand_approach_ = d.def.hand_approach_gap + d.def.hand_press;
    hand_t0_ = s.t;
    hand_T_ = hand_.t_reach;
    hand_.t_reach += hand_approach_ / d.def.hand_approach_speed;  // the reach's timeout counts it
  } else if (ev.release && hand_trunk_frame_ >= 0 && d.def.hand_return_path) {
    // the arm back to where the palm was before the reach, in the trunk's frame: left to the
    // posture alone, a palm let go beside the wall swung into it as the body came back
    hand_p0_ = framePlacement(model_, data_, hand_frame_).translation();
    hand_goal_ = framePlacement(model_, data_, hand_trunk_frame_) * hand_p_TrunkRest_;
    hand_approach_ = 0.0;
    hand_t0_ = s.t;
    hand_T_ = d.def.hand.return_time;
  }
  if (ev.contact) ++hand_contacts_;
  if (hand_.phase != HandPhase::Contact) hand_f_W_.setZero();
  updateHandReady(s);
}

// idle, the palm held hand_ready_gap off the nearest candidate it reaches, so that the reach is a
// few centimetres when it comes: hanging at the side, the forearm is what the chest's fold towards
// the wall puts on it first (docs/hand.md secs. 14, 16). The point is chosen again each period
// (walking along the wall moves it). The palm goes out only to a candidate within
// hand_ready_reach of it, and comes back (the hand task off, the posture's) when the reach check
// finds none: held out at its full stretch to a far wall, the arm tipped the trunk into it.
void WalkingController::updateHandReady(const Sensors& s) {
  const WalkingDesign& d = *design_;
  if (hand_.phase != HandPhase::Idle || d.def.hand_ready_gap <= 0.0) {
    hand_ready_on_ = false;
    return;
  }
  const int nearest = nearestHandCandidate();
  if (nearest < 0) {
    hand_ready_on_ = false;
    return;
  }
  if (!hand_ready_on_ && hand_candidates_[static_cast<size_t>(nearest)].distance > d.def.hand_ready_reach) return;
  const ControllerContext::HandContactPoint& c = ctx_.contacts[static_cast<size_t>(nearest)];
  hand_ready_target_W_ = c.p_W + d.def.hand_ready_gap * c.normal_W;
  if (!hand_ready_on_) {
    hand_ready_on_ = true;
    hand_ready_p_W_ = framePlacement(model_, data_, hand_frame_).translation();
    hand_ready_v_W_.setZero();
    hand_ready_t_ = s.t;
  }
}

// the hand task: a quintic from where the reach began to hand_approach_gap off the point, then
// straight in at hand_approach_speed to hand_press inside the wall, held there in contact; after
// letting go a quintic back to the palm's place before the reach (hand_return: path); off
// otherwise (the posture holds the arm)
void WalkingController::handReference(const Sensors& sensors) {
  const double t = sensors.t;
  const bool active = hand_.phase == HandPhase::Reaching || hand_.phase == HandPhase::Contact ||
                      (hand_.phase == HandPhase::Releasing && hand_trunk_frame_ >= 0 &&
                       design_->def.hand_return_path);
  const bool ready = hand_.phase == HandPhase::Idle && hand_ready_on_ && design_->def.hand_ready_gap > 0.0;
  idqp_refs_.hand_active = active || ready;
  idqp_refs_.hand_arm_only = ready && hand_trunk_frame_ >= 0;
  idqp_refs_.torso_weight = active && design_->def.hand_torso_weight > 0.0 ? design_->def.hand_torso_weight
                            : ready && design_->def.hand_ready_torso_weight > 0.0
                                ? design_->def.hand_ready_torso_weight
                                : std::numeric_limits<double>::quiet_NaN();
  idqp_refs_.f_WHand.setZero();  // no force once the hand lets go
  // the palm's attitude is held while it goes to the wall and on it; on the way back it is free
  idqp_refs_.hand_rotation_active =
      active && hand_.phase != HandPhase::Releasing && design_->def.idqp.hand_rotation.weight > 0.0;
  if (ready) {
    // the held-out palm's reference: a critically damped filter to the point off the wall,
    // stepped semi-implicitly over the time since its last step (none on the tick it starts);
    // the step is bounded to keep rate * dt below 0.5, where that stepping is stable
    const double w = design_->def.hand_ready_rate;
    const double dt = std::clamp(t - hand_ready_t_, 0.0, 0.5 / w);
    hand_ready_t_ = t;
    const Eigen::Vector3d a = w * w * (hand_ready_target_W_ - hand_ready_p_W_) - 2.0 * w * hand_ready_v_W_;
    hand_ready_v_W_ += dt * a;
    hand_ready_p_W_ += dt * hand_ready_v_W_;
    idqp_refs_.p_WHand = hand_ready_p_W_;
    idqp_refs_.v_WHand = hand_ready_v_W_;
    idqp_refs_.a_WHand = a;
    return;
  }
  if (!active) return;
  const double T = std::max(hand_T_, 1e-3);
  const double u = std::clamp((t - hand_t0_) / T, 0.0, 1.0);
  const double u2 = u * u, u3 = u2 * u;
  const double s = u3 * (10.0 - 15.0 * u + 6.0 * u2);
  const double ds = 30.0 * u2 * (1.0 - u) * (1.0 - u) / T;
  const double dds = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (T * T);
  const Eigen::Vector3d e = hand_goal_ - hand_p0_;
  idqp_refs_.p_WHand = hand_p0_ + s * e;
  idqp_refs_.v_WHand = ds * e;
  idqp_refs_.a_WHand = dds * e;
  if (idqp_refs_.hand_rotation_active) {
    // R(t) = exp(s(t) r) R_0 about the fixed world axis of r: w = ds r, dw = dds r; after the
    // quintic s = 1 and the attitude is held through the approach and the contact
    idqp_refs_.quat_WHand = quatExp(s * hand_turn_W_) * hand_quat_W0_;
    idqp_refs_.hand_normal_only = design_->def.hand_palm_normal_only;
    idqp_refs_.w_WHand = ds * hand_turn_W_;
    idqp_refs_.dw_WHand = dds * hand_turn_W_;
  }
  if (hand_approach_ > 0.0 && hand_.phase != HandPhase::Releasing && t > hand_t0_ + T) {
    // the approach: straight in along the normal at a constant speed, to hand_press inside
    const double v = design_->def.hand_approach_speed;
    const double depth = std::min(v * (t - hand_t0_ - T), hand_approach_);
    idqp_refs_.p_WHand = hand_goal_ - depth * hand_normal_W_;
    idqp_refs_.v_WHand = depth < hand_approach_ ? Eigen::Vector3d(-v * hand_normal_W_) : Eigen::Vector3d::Zero();
    idqp_refs_.a_WHand.setZero();
  }
  if (hand_.phase == HandPhase::Contact) {
    // eq. 5.21's force, with its measured-force feedback, as a known force in the dynamics
    const WalkingDesign& d = *design_;
    const Eigen::Vector3d& f_meas = hand_side_ == 0 ? sensors.left_hand_wall_force_W : sensors.right_hand_wall_force_W;
    idqp_refs_.f_WHand = hand_f_W_ + d.def.hand_force_gain * (hand_f_W_ - f_meas);
  }
}

void WalkingController::publish(const Sensors& s) {
  const Signals& g = sig_;
  Eigen::VectorXd& v = telemetry_.values;
  const double t_plan = s.t - phase_.plan_delay;
  const Eigen::Vector2d zmp_ref = planner_ ? com_.p_WZmp : Eigen::Vector2d(zmp_window_.col(0));
  v[g.support] = static_cast<double>(phase_.support);
  v[g.gain_set] = set_;
  v[g.blend] = blend_weight_;
  v[g.zmp_ref_x] = zmp_ref.x();
  v[g.zmp_ref_y] = zmp_ref.y();
  v[g.zmp_cart_x] = com_.p_WZmp.x();
  v[g.zmp_cart_y] = com_.p_WZmp.y();
  v[g.com_ref_x] = targets_.p_WCom.x();
  v[g.com_ref_y] = targets_.p_WCom.y();
  v[g.com_ref_z] = targets_.p_WCom.z();
  const bool swinging = phase_.support != SupportState::Double;
  const double nan = std::nan("");
  v[g.swing_x] = swinging ? swing_.p_W.x() : nan;
  v[g.swing_y] = swinging ? swing_.p_W.y() : nan;
  v[g.swing_z] = swinging ? swing_.p_W.z() : nan;
  v[g.plan_delay] = phase_.plan_delay;
  v[g.steps] = phase_.steps_landed;
  v[g.landing_error] = phase_.last_landing_error;
  v[g.max_landing_error] = phase_.max_landing_error;
  v[g.early] = phase_.early_touchdowns;
  v[g.late] = phase_.late_touchdowns;
  v[g.missing] = phase_.missing_touchdowns;
  v[g.unexpected_liftoffs] = phase_.unexpected_liftoffs;
  v[g.ik_residual] = ik_result_.residual;
  v[g.ik_iterations] = ik_result_.iterations;
  v[g.ff_status] = static_cast<double>(ff_status_);
  v[g.ff_zmp_x] = ff_ws_.p_WZmp.x();
  v[g.ff_zmp_y] = ff_ws_.p_WZmp.y();
  v[g.wrench] = static_cast<double>(guarded_.wrench);
  v[g.clamps] = guarded_.ankle_clamps;
  v[g.updates] = updates_;
  if (planner_) {
    const FootstepMpcResult& r = planner_->result;
    v[g.mpc_status] = static_cast<double>(r.status);
    v[g.mpc_slack] = r.max_slack;
    v[g.mpc_iterations] = r.iterations;
    v[g.mpc_failures] = planner_->failures;
    v[g.mpc_steps] = r.num_steps;
    v[g.mpc_step_x] = r.num_steps > 0 ? r.p_WStep(0, 0) : nan;
    v[g.mpc_step_y] = r.num_steps > 0 ? r.p_WStep(1, 0) : nan;
    v[g.recoveries] = recoveries_;
    const bool timed = timing_ws_ && timing_.step >= 0;
    v[g.step_timing] = timed ? live_.steps[static_cast<size_t>(timing_.step)].single_support : nan;
    v[g.step_timing_slack] = timed ? timing_.given_slack : nan;
    v[g.retimed_steps] = retimed_steps_;
  }
  if (hand_side_ >= 0) {
    v[g.hand_phase] = static_cast<double>(hand_.phase);
    v[g.hand_contact] = hand_.contact;
    const Eigen::Vector3d& f_W = hand_side_ == 0 ? s.left_hand_wall_force_W : s.right_hand_wall_force_W;
    v[g.hand_force] = f_W.norm();
    v[g.hand_force_ref] = idqp_refs_.f_WHand.norm();
    v[g.hand_contacts] = hand_contacts_;
    v[g.hand_force_x] = f_W.x();
    v[g.hand_force_y] = f_W.y();
    v[g.hand_force_z] = f_W.z();
    v[g.hand_force_ref_x] = idqp_refs_.f_WHand.x();
    v[g.hand_force_ref_y] = idqp_refs_.f_WHand.y();
    v[g.hand_force_ref_z] = idqp_refs_.f_WHand.z();
    v[g.hand_slack_free] = (planner_->has_probe ? planner_->probe_input : planner_->input).fixed_slack_samples;
    v[g.hand_slack] = hand_slack_;
    v[g.hand_y] = hand_p_W_.y();
    v[g.hand_ref_y] = idqp_refs_.hand_active ? idqp_refs_.p_WHand.y() : nan;
    v[g.hand_let_go] = hand_let_go_;
    v[g.hand_tip_rate] = trunk_tip_rate_;
    v[g.hand_tip_angle] = trunk_tip_angle_;
    // the angle between the palm's normal and the reached point's -n, while reaching or on it
    const bool at_wall = hand_.phase == HandPhase::Reaching || hand_.phase == HandPhase::Contact;
    v[g.hand_palm_tilt] =
        at_wall ? std::acos(std::clamp(-hand_normal_P_W_.dot(hand_normal_W_.normalized()), -1.0, 1.0)) : nan;
    v[g.mpc_slack_free_fallbacks] = planner_->slack_free_fallbacks;
  }
  if (idqp_model_) {
    v[g.idqp_status] = static_cast<double>(idqp_status_);
    v[g.idqp_iterations] = idqp_result_.iterations;
    v[g.idqp_fallbacks] = idqp_fallbacks_;
    v[g.idqp_limits_active] = idqp_result_.n_limits_active;
    v[g.idqp_limits_relaxed] = static_cast<double>(idqp_ws_->limit_relaxations);
  }
  telemetry_.state = supportName(phase_.support);
  if (hand_side_ >= 0 && hand_.phase != HandPhase::Idle) {
    telemetry_.state += ", hand ";  // within the reserved capacity: no allocation
    telemetry_.state += toString(hand_.phase);
  }

  // the plan, for the renderer and the GUI
  for (size_t k = 0; k < plan_->steps.size(); ++k) {
    const int step = static_cast<int>(k);
    FootstepStatus status = FootstepStatus::Planned;
    if (step == phase_.swing_step || (!swinging && step == phase_.next_step)) {
      status = FootstepStatus::Current;
    } else if (step < phase_.next_step) {
      status = FootstepStatus::Done;
    }
    view_.footsteps[2 + k].status = status;
    view_.footsteps[2 + k].pose = live_.steps[k].target;
  }
  view_.current_step = swinging ? phase_.swing_step : phase_.next_step;
  const Eigen::Index stride = 8;
  for (size_t i = 0; i < view_.zmp_ref_W.size(); ++i) {
    if (planner_ && planner_->has_plan) {
      // the MPC's plan at the same spacing
      const double tau = s.t - planner_->t_plan_solved + static_cast<double>(i * stride) * view_.preview_dt;
      view_.zmp_ref_W[i] = footstepMpcPlanAt(*planner_->mpc, planner_->plan, tau).p_WZmp;
    } else {
      view_.zmp_ref_W[i] = zmp_window_.col(std::min<Eigen::Index>(static_cast<Eigen::Index>(i) * stride, zmp_window_.cols() - 1));
    }
  }
  view_.p_WCom_ref = targets_.p_WCom;
  view_.p_WZmp_ref = zmp_ref;
  view_.swinging = swinging;
  if (swinging) {
    view_.swing_side = swingFoot(phase_.support);
    view_.p_WSwingRef = swing_.p_W;
  }
  view_.plan_delay = phase_.plan_delay;
  const GaitPhase& now = timeline_.phases[static_cast<size_t>(phaseIndexFrom(timeline_, phase_.phase_hint, t_plan))];
  view_.phase = toString(now.type);
  // (assigned, not built: a conditional expression would copy the label every tick)
  if (set_ >= 0) {
    view_.gain_set = design_->library->sets[static_cast<size_t>(set_)].label;
  } else {
    view_.gain_set = "id_qp";
  }
  view_.steps_started = stepsStarted();
  view_.steps_landed = phase_.steps_landed;
  view_.steps_planned = landed_before_plan_ + static_cast<int>(live_.steps.size());
  view_.walking = !now.standing && now.step < static_cast<int>(plan_->steps.size());
}

}  // namespace pushsim::control
