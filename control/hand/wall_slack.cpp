#include "control/hand/wall_slack.hpp"

#include <algorithm>

namespace pushsim::control {

double slackTowardsNormal(const Eigen::Ref<const Eigen::Matrix2Xd>& slack_W, const Eigen::Vector3d& normal_W) {
  const Eigen::Vector2d n = normal_W.head<2>();
  const double len = n.norm();
  // a normal within 1e-9 of vertical: no horizontal push, and dividing by it would amplify
  // the slack's rounding
  if (!(len > 1e-9)) return 0.0;
  double best = 0.0;
  for (Eigen::Index i = 0; i < slack_W.cols(); ++i) best = std::max(best, slack_W.col(i).dot(n) / len);
  return best;
}

}  // namespace pushsim::control
