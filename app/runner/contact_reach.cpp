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
    : candidates_(scenario.world.contact_points), arms_{std::move(left), std::move(right)} {
  const std::size_t n = candidates_.size();
  state_.arm.assign(n, ReachingArm::None);
  state_.distance.assign(n, 0.0);
}

void ContactReach::update(const Eigen::VectorXd& q, double t) {
  if (state_.t_checked >= 0.0 && t < state_.t_checked + kPeriod - 1e-9) return;
  state_.t_checked = t;
  state_.reachable = 0;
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
