#include "app/runner/contact_reach.hpp"

#include <utility>

namespace pushsim::app {

std::unique_ptr<ContactReach> ContactReach::make(const engine::Scenario& s) {
  const engine::WorldDef& w = s.world;
  if (!w.wall.enabled || w.contact_points.empty()) return nullptr;
  const control::Model& model = *s.model;
  for (const std::string* f : {&w.left_hand_frame, &w.right_hand_frame, &w.trunk_frame}) {
    if (model.findFrame(*f) < 0) return nullptr;
  }
  const engine::HandReachDef def;
  engine::HandReachability left(model, w.wall, control::makeArmChain(model, w.left_hand_frame, w.trunk_frame), def,
                                s.q0);
  engine::HandReachability right(model, w.wall, control::makeArmChain(model, w.right_hand_frame, w.trunk_frame),
                                 def, s.q0);
  return std::unique_ptr<ContactReach>(new ContactReach(s, std::move(left), std::move(right)));
}

ContactReach::ContactReach(const engine::Scenario& scenario, engine::HandReachability left,
                           engine::HandReachability right)
    : candidates_(scenario.world.contact_points),
      lookahead_(scenario.world.contact_reach_lookahead),
      t_WWall_(Eigen::AngleAxisd(scenario.world.wall.yaw, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitX()),
      arms_{std::move(left), std::move(right)} {
  const std::size_t n = candidates_.size();
  state_.arm.assign(n, ReachingArm::None);
  state_.distance.assign(n, 0.0);
}

void ContactReach::update(const Eigen::VectorXd& q_now, const Eigen::VectorXd& v, double t) {
  if (state_.t_checked >= 0.0 && t < state_.t_checked + kPeriod - 1e-9) return;
  state_.t_checked = t;
  state_.reachable = 0;
  const Eigen::VectorXd* pose = &q_now;
  if (lookahead_ > 0.0) {
    // only the motion along the wall: the sway towards and away from it is the gait's own,
    // and the reach's approach takes the rest
    const Eigen::Quaterniond quat_WB(q_now[6], q_now[3], q_now[4], q_now[5]);
    const double speed = t_WWall_.dot(quat_WB * v.head<3>());
    q_ahead_ = q_now;
    q_ahead_.head<3>() += lookahead_ * speed * t_WWall_;
    pose = &q_ahead_;
  }
  const Eigen::VectorXd& q = *pose;
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    // the left arm wins a tie (ReachingArm), so the right is asked only where the left fails
    const engine::CandidateReach l = arms_[0].check(q, candidates_[i]);
    if (l.verdict == engine::ReachVerdict::Reachable) {
      state_.arm[i] = ReachingArm::Left;
      state_.distance[i] = l.distance;
    } else {
      const engine::CandidateReach r = arms_[1].check(q, candidates_[i]);
      const bool right = r.verdict == engine::ReachVerdict::Reachable;
      state_.arm[i] = right ? ReachingArm::Right : ReachingArm::None;
      state_.distance[i] = right ? r.distance : 0.0;
    }
    if (state_.arm[i] != ReachingArm::None) ++state_.reachable;
  }
}

}  // namespace pushsim::app
