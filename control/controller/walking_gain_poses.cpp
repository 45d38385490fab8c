#include "control/controller/walking_gain_poses.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "control/model/weight_shift_posture.hpp"
#include "control/walking/footstep_plan.hpp"

namespace pushsim::control {
namespace {

// n evenly spaced values from -1 to 1; {0} for n = 1
double spread(int i, int n) { return n == 1 ? 0.0 : -1.0 + 2.0 * i / (n - 1); }

std::string label(const char* support, double lateral) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s, CoM %+.3f m lateral", support, lateral);
  return buf;
}

// the double-support stances of a plan that differ from the posture's: the left sole's
// position from the right one's, in their mean heading's frame, minus the posture's own;
// one entry per 1 cm cell (a walk forward has two: left ahead and right ahead)
std::vector<Eigen::Vector2d> stanceOffsets(const FootstepPlan& plan, const Eigen::Vector2d& d0) {
  std::vector<Eigen::Vector2d> out;
  SolePose2 sole[2] = {plan.start[0], plan.start[1]};
  auto add = [&] {
    const double heading = sole[1].yaw + 0.5 * wrapAngle(sole[0].yaw - sole[1].yaw);
    const Eigen::Vector2d d = Eigen::Rotation2Dd(-heading) * (sole[0].p_W - sole[1].p_W) - d0;
    if (d.norm() < 0.01) return;
    for (const Eigen::Vector2d& o : out) {
      if ((o - d).cwiseAbs().maxCoeff() < 0.01) return;
    }
    out.push_back(d);
  };
  for (const Footstep& step : plan.steps) {
    sole[index(step.side)] = step.target;
    add();
  }
  return out;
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

  // double support: the posture's stance, and every other stance of the plan (the feet
  // staggered by a step, each moved half the offset so that their midpoint stays)
  std::vector<Eigen::Vector2d> stances = {Eigen::Vector2d::Zero()};
  if (ctx.walking_plan && def.plan_stances) {
    const Eigen::Vector3d lateral = e;
    const Eigen::Vector3d forward(lateral.y(), -lateral.x(), 0.0);
    const Eigen::Vector3d d_W = p_WL - p_WR;
    const Eigen::Vector2d d0(forward.dot(d_W), lateral.dot(d_W));
    for (const Eigen::Vector2d& d : stanceOffsets(*ctx.walking_plan, d0)) stances.push_back(d);
  }
  std::vector<GainPoseDef> poses;
  for (const Eigen::Vector2d& d : stances) {
    const Eigen::Vector3d forward(e.y(), -e.x(), 0.0);
    const Eigen::Vector3d half_offset_W = 0.5 * (d.x() * forward + d.y() * e);
    const bool posture_stance = d.isZero();
    for (int i = 0; i < n; ++i) {
      const double y = spread(i, n) * def.double_support_lean * half;
      GainPoseDef p;
      p.support = SupportState::Double;
      p.label = label("double", y);
      if (!posture_stance) {
        char buf[64];
        std::snprintf(buf, sizeof buf, ", left sole %+.2f m ahead", d.x());
        p.label += buf;
      }
      p.q = n == 1 && posture_stance ? ctx.q_ref : reach({half_offset_W, -half_offset_W}, comAt(y), p.label);
      p.left_share = std::clamp(0.5 + y / width, 0.0, 1.0);
      poses.push_back(std::move(p));
    }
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
