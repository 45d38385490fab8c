#include "control/controller/walking_gain_poses.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "control/model/weight_shift_posture.hpp"

namespace pushsim::control {
namespace {

// n evenly spaced values from -1 to 1; {0} for n = 1
double spread(int i, int n) { return n == 1 ? 0.0 : -1.0 + 2.0 * i / (n - 1); }

std::string label(const char* support, double lateral) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s, CoM %+.3f m lateral", support, lateral);
  return buf;
}

}  // namespace

std::vector<GainPoseDef> walkingGainPoses(const ControllerContext& ctx, const WalkingControlDef& def) {
  if (!ctx.left_support || !ctx.right_support) {
    throw std::invalid_argument("walking: the posture must stand on both feet");
  }
  const Model& model = *ctx.model;
  Data data(model);
  forwardKinematics(model, data, ctx.q_ref);
  const Eigen::Vector3d p_WL = framePlacement(model, data, model.frameIndex(ctx.left_sole_frame)).translation();
  const Eigen::Vector3d p_WR = framePlacement(model, data, model.frameIndex(ctx.right_sole_frame)).translation();
  const Eigen::Vector3d c0 = centerOfMass(model, data, ctx.q_ref);
  Eigen::Vector3d e = p_WL - p_WR;
  e.z() = 0.0;
  const double width = e.norm();
  if (width < 1e-6) throw std::invalid_argument("walking: the posture's soles are not side by side");
  e /= width;
  const Eigen::Vector3d mid = 0.5 * (p_WL + p_WR);
  const double half = 0.5 * width;
  const int n = def.poses_per_contact;
  const std::vector<std::string> soles = {ctx.left_sole_frame, ctx.right_sole_frame};
  const Eigen::Vector3d none = Eigen::Vector3d::Zero(), lift(0.0, 0.0, def.swing_height);

  // the CoM at lateral offset y from the soles' midpoint, its other coordinates as posed
  auto comAt = [&](double y) { return Eigen::Vector3d(c0 + (y - (c0 - mid).dot(e)) * e); };
  auto reach = [&](const std::vector<Eigen::Vector3d>& offsets, const Eigen::Vector3d& target,
                   const std::string& what) {
    const WeightShiftResult r = weightShiftPosture(model, ctx.q_ref, soles, offsets, target);
    if (!r.converged) {
      throw std::invalid_argument("walking: the gain-library pose '" + what + "' cannot be reached (residual " +
                                  std::to_string(r.residual) + "): lower the lean or the swing height");
    }
    return r.q;
  };

  std::vector<GainPoseDef> poses;
  for (int i = 0; i < n; ++i) {
    const double y = spread(i, n) * def.double_support_lean * half;
    GainPoseDef p;
    p.support = SupportState::Double;
    p.label = label("double", y);
    p.q = n == 1 ? ctx.q_ref : reach({none, none}, comAt(y), p.label);
    p.left_share = std::clamp(0.5 + y / width, 0.0, 1.0);
    poses.push_back(std::move(p));
  }
  for (const Side stance : {Side::Left, Side::Right}) {
    const double sign = stance == Side::Left ? 1.0 : -1.0;
    for (int i = 0; i < n; ++i) {
      const double lean = std::min(1.0, def.single_support_lean * (1.0 + 0.2 * spread(i, n)));
      GainPoseDef p;
      p.support = standingOn(stance);
      p.label = label(stance == Side::Left ? "left" : "right", sign * lean * half);
      p.q = reach({stance == Side::Left ? none : lift, stance == Side::Left ? lift : none},
                  comAt(sign * lean * half), p.label);
      poses.push_back(std::move(p));
    }
  }
  return poses;
}

}  // namespace pushsim::control
