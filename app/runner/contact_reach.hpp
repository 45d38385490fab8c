#pragma once
// Which of the wall's candidate contact points each hand can reach, refreshed every planning
// period (thesis Alg. 1, line 1). The SimLoop owns one when the scenario has a wall, contact
// points and a robot with both palms and a trunk; the renderer colours the spheres from it and
// log.csv counts them. engine/hand/hand_reachability does the geometry.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "engine/hand/hand_reachability.hpp"
#include "engine/scenario/scenario_def.hpp"

namespace pushsim::app {

/// The arm that reaches a candidate: the left if both do (the wall is on the left in the
/// default scenes; a tie breaks one way, always).
enum class ReachingArm { None = -1, Left = 0, Right = 1 };

struct ContactReachState {
  std::vector<ReachingArm> arm;              // per candidate of world.contact_points
  std::vector<double> distance;              // the reaching arm's palm travel [m] (0: none)
  int reachable = 0;                         // candidates some arm reaches
  double t_checked = -1.0;                   // simulated time of the last check [s]
};

class ContactReach {
 public:
  static constexpr double kPeriod = 0.1;  // [s]: the thesis' MPC period

  /// None when the scenario has no wall, no contact points, or a robot without the frames
  /// (world.left_hand_frame, right_hand_frame, trunk_frame).
  static std::unique_ptr<ContactReach> make(const engine::Scenario& scenario);

  /// Checks again if a period has passed since the last check (or none was made). With
  /// world.contact_points.lookahead, from the body moved that long ahead at v's velocity
  /// along the wall (v: Model conventions, the base's in the base frame).
  void update(const Eigen::VectorXd& q, const Eigen::VectorXd& v, double t);
  const ContactReachState& state() const { return state_; }

 private:
  ContactReach(const engine::Scenario& scenario, engine::HandReachability left, engine::HandReachability right);
  std::vector<engine::ContactPointDef> candidates_;
  double lookahead_ = 0.0;                            // [s]
  Eigen::Vector3d t_WWall_ = Eigen::Vector3d::UnitX();  // along the wall's face, horizontal
  Eigen::VectorXd q_ahead_;
  engine::HandReachability arms_[2];
  ContactReachState state_;
};

}  // namespace pushsim::app
