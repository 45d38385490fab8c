#include "app/runner/walking_metrics.hpp"

#include "control/walking/footstep_plan.hpp"
#include "control/walking/walking_plan_view.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pushsim::app {
namespace {

int signalIndex(const control::Telemetry& tm, const char* name) {
  const auto it = std::find(tm.names.begin(), tm.names.end(), name);
  if (it == tm.names.end()) {
    throw std::invalid_argument(std::string("walking metrics: the controller publishes no '") + name + "'");
  }
  return static_cast<int>(it - tm.names.begin());
}

// -1 when the controller does not publish it (the MPC's and the ID-QP's signals)
int optionalSignal(const control::Telemetry& tm, const char* name) {
  const auto it = std::find(tm.names.begin(), tm.names.end(), name);
  return it == tm.names.end() ? -1 : static_cast<int>(it - tm.names.begin());
}

}  // namespace

WalkingMetrics::WalkingMetrics(const control::Controller& controller, int nj, double dt, double switch_window)
    : controller_(&controller), tm_(&controller.telemetry()), window_(switch_window) {
  if (controller.walkingPlan() == nullptr) {
    throw std::invalid_argument("walking metrics: the controller publishes no walking plan");
  }
  const control::Telemetry& tm = *tm_;
  sig_support_ = signalIndex(tm, "support");
  sig_zmp_x_ = signalIndex(tm, "zmp_ref_x");
  sig_zmp_y_ = signalIndex(tm, "zmp_ref_y");
  sig_com_x_ = signalIndex(tm, "com_ref_x");
  sig_com_y_ = signalIndex(tm, "com_ref_y");
  sig_ik_ = signalIndex(tm, "ik_residual");
  sig_ff_ = signalIndex(tm, "ff_status");
  sig_landed_ = signalIndex(tm, "steps_landed");
  sig_landing_ = signalIndex(tm, "max_landing_error");
  sig_early_ = signalIndex(tm, "early_touchdowns");
  sig_late_ = signalIndex(tm, "late_touchdowns");
  sig_missing_ = signalIndex(tm, "missing_touchdowns");
  sig_unexpected_ = signalIndex(tm, "unexpected_liftoffs");
  sig_delay_ = signalIndex(tm, "plan_delay");
  sig_mpc_status_ = optionalSignal(tm, "mpc_status");
  sig_mpc_slack_ = optionalSignal(tm, "mpc_slack");
  sig_mpc_failures_ = optionalSignal(tm, "mpc_failures");
  sig_recoveries_ = optionalSignal(tm, "recovery_walks");
  sig_retimed_ = optionalSignal(tm, "retimed_steps");
  sig_idqp_fallbacks_ = optionalSignal(tm, "idqp_fallbacks");
  f_.mpc = sig_mpc_status_ >= 0;
  f_.id_qp = sig_idqp_fallbacks_ >= 0;
  sig_hand_phase_ = optionalSignal(tm, "hand_phase");
  f_.hand = sig_hand_phase_ >= 0;
  if (f_.hand) {
    sig_hand_contact_ = signalIndex(tm, "hand_contact");
    sig_hand_force_ = signalIndex(tm, "hand_force");
    sig_hand_force_ref_ = signalIndex(tm, "hand_force_ref");
    sig_hand_let_go_ = optionalSignal(tm, "hand_let_go");
    f_.hand_contacts.reserve(WalkingFigures::kMaxHandContacts);
  }
  tau_last_ = Eigen::VectorXd::Zero(nj);
  const std::size_t n = static_cast<std::size_t>(std::ceil(switch_window / dt)) + 2;
  pending_jump_.assign(n, 0.0);
  pending_t_.assign(n, 0.0);
  last_support_ = tm.values[sig_support_];
}

void WalkingMetrics::add(double t, const Eigen::VectorXd& tau_desired, const Eigen::Vector3d& p_WZmp,
                         const Eigen::Vector3d& p_WCom) {
  const Eigen::VectorXd& v = tm_->values;
  const int cap = static_cast<int>(pending_jump_.size());
  if (v[sig_support_] != last_support_) {
    ++f_.contact_changes;
    last_support_ = v[sig_support_];
    t_switch_ = t;
    // the jumps just before the switch belong to it
    for (int i = 0; i < pending_count_; ++i) {
      const int k = (pending_first_ + i) % cap;
      if (t - pending_t_[k] <= window_) {
        f_.max_torque_jump_at_switch = std::max(f_.max_torque_jump_at_switch, pending_jump_[k]);
      } else {
        f_.max_torque_jump_elsewhere = std::max(f_.max_torque_jump_elsewhere, pending_jump_[k]);
      }
    }
    pending_count_ = 0;
  }
  if (have_last_) {
    const double jump = (tau_desired - tau_last_).cwiseAbs().maxCoeff();
    if (t_switch_ >= 0.0 && t - t_switch_ <= window_) {
      f_.max_torque_jump_at_switch = std::max(f_.max_torque_jump_at_switch, jump);
    } else {
      // older jumps leave the window unclaimed by a switch
      while (pending_count_ > 0 && (t - pending_t_[pending_first_] > window_ || pending_count_ == cap)) {
        f_.max_torque_jump_elsewhere = std::max(f_.max_torque_jump_elsewhere, pending_jump_[pending_first_]);
        pending_first_ = (pending_first_ + 1) % cap;
        --pending_count_;
      }
      const int k = (pending_first_ + pending_count_) % cap;
      pending_jump_[k] = jump;
      pending_t_[k] = t;
      ++pending_count_;
    }
  }
  tau_last_ = tau_desired;
  have_last_ = true;

  const control::WalkingPlanView& view = *controller_->walkingPlan();
  f_.steps_planned = view.steps_planned;
  if (view.walking) {
    const Eigen::Vector2d e_com = p_WCom.head<2>() - Eigen::Vector2d(v[sig_com_x_], v[sig_com_y_]);
    com_sq_ += e_com.cwiseAbs2();
    if (p_WZmp.allFinite()) {
      const Eigen::Vector2d e_zmp = p_WZmp.head<2>() - Eigen::Vector2d(v[sig_zmp_x_], v[sig_zmp_y_]);
      zmp_sq_ += e_zmp.cwiseAbs2();
      ++zmp_samples_;
    }
    ++f_.samples;
    f_.max_ik_residual = std::max(f_.max_ik_residual, v[sig_ik_]);
    if (v[sig_ff_] != 0.0) ++f_.feedforward_fallbacks;
  }
  f_.max_plan_delay = std::max(f_.max_plan_delay, v[sig_delay_]);
  f_.steps_landed = static_cast<int>(v[sig_landed_]);
  if (f_.mpc) {
    f_.max_mpc_slack = std::max(f_.max_mpc_slack, v[sig_mpc_slack_]);
    f_.mpc_failures = static_cast<int>(v[sig_mpc_failures_]);
    f_.recovery_walks = static_cast<int>(v[sig_recoveries_]);
    if (sig_retimed_ >= 0) f_.retimed_steps = static_cast<int>(v[sig_retimed_]);
  }
  if (f_.id_qp) f_.idqp_fallbacks = static_cast<int>(v[sig_idqp_fallbacks_]);
  if (f_.hand) addHand(t, v);
  f_.max_landing_error = v[sig_landing_];
  f_.early_touchdowns = static_cast<int>(v[sig_early_]);
  f_.late_touchdowns = static_cast<int>(v[sig_late_]);
  f_.missing_touchdowns = static_cast<int>(v[sig_missing_]);
  f_.unexpected_liftoffs = static_cast<int>(v[sig_unexpected_]);
}

// the hand's phases as control/hand/hand_phase.hpp numbers them: 1 reaching, 2 contact
void WalkingMetrics::addHand(double t, const Eigen::VectorXd& v) {
  const double phase = v[sig_hand_phase_];
  const bool in_contact = phase == 2.0, was_in_contact = last_hand_phase_ == 2.0;
  if (phase == 1.0 && last_hand_phase_ != 1.0) ++f_.hand_reaches;
  if (in_contact && !was_in_contact) {
    ++f_.hand_contacts_made;
    if (static_cast<int>(f_.hand_contacts.size()) < WalkingFigures::kMaxHandContacts) {
      WalkingFigures::HandContact c;
      c.point = static_cast<int>(v[sig_hand_contact_]);
      c.start = t;
      f_.hand_contacts.push_back(c);  // within the reserved capacity: no allocation
    }
  }
  const bool recording = f_.hand_contacts_made > 0 && f_.hand_contacts_made == static_cast<int>(f_.hand_contacts.size());
  if (recording && in_contact) {
    WalkingFigures::HandContact& c = f_.hand_contacts.back();
    c.peak_force = std::max(c.peak_force, v[sig_hand_force_]);
    c.peak_force_ref = std::max(c.peak_force_ref, v[sig_hand_force_ref_]);
  }
  if (recording && was_in_contact && !in_contact) {
    WalkingFigures::HandContact& c = f_.hand_contacts.back();
    c.end = t;
    // the controller's hand_let_go (walking_controller.cpp), set on the tick the phase changes
    const double why = sig_hand_let_go_ >= 0 ? v[sig_hand_let_go_] : 0.0;
    c.ended_by = why == 1.0 ? "calm" : why == 2.0 ? "off_the_wall" : why == 3.0 ? "out_of_reach" : "";
  }
  last_hand_phase_ = phase;
}

WalkingFigures WalkingMetrics::figures() const {
  WalkingFigures f = f_;
  const int cap = static_cast<int>(pending_jump_.size());
  for (int i = 0; i < pending_count_; ++i) {
    f.max_torque_jump_elsewhere = std::max(f.max_torque_jump_elsewhere, pending_jump_[(pending_first_ + i) % cap]);
  }
  if (f.samples > 0) {
    const double n = static_cast<double>(f.samples);
    f.com_rmse = (com_sq_ / n).cwiseSqrt();
  }
  if (zmp_samples_ > 0) {
    const double n = static_cast<double>(zmp_samples_);
    f.zmp_rmse = (zmp_sq_ / n).cwiseSqrt();
    f.zmp_rmse_norm = std::sqrt(zmp_sq_.sum() / n);
  }
  return f;
}

}  // namespace pushsim::app
