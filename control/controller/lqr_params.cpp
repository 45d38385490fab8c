#include "control/controller/lqr_params.hpp"

#include "control/controller/one_foot_recovery.hpp"

#include <stdexcept>

namespace pushsim::control {
namespace {

using PShape = ParamSpec::Shape;

Eigen::Vector3d vec3(const ParamValues& p, const char* key) { return p.at(key).head<3>(); }

}  // namespace

std::vector<ParamSpec> lqrParamSpecs(LqrCost cost) {
  std::vector<ParamSpec> specs;
  if (cost == LqrCost::Momentum) {
    specs = {
        {"Q_com", PShape::Vector, 3, 1e4, 0.0, 1e9, "1/m^2",
         "weight of the CoM displacement x, y, z (diagonal of Q_com, eq. 3.27)"},
        {"Q_G_linear", PShape::Vector, 3, 0.025, 0.0, 1e6, "1/(kg m/s)^2",
         "weight of the linear momentum x, y, z (diagonal of Q_G, eq. 3.29)"},
        {"Q_G_angular", PShape::Vector, 3, 0.04, 0.0, 1e6, "1/(kg m^2/s)^2",
         "weight of the angular momentum about the CoM x, y, z (diagonal of Q_G, eq. 3.29)"},
        {"Q_R_q", PShape::PerJoint, 1, 1.0, 0.0, 1e8, "1/rad^2",
         "joint angle regularisation (Q_R, eq. 3.31); keeps the posture"},
        {"Q_R_v", PShape::PerJoint, 1, 1e-3, 0.0, 1e6, "1/(rad/s)^2",
         "joint rate regularisation (Q_R, eq. 3.31)"},
    };
  } else {
    specs = {
        {"Q_base_position", PShape::Vector, 3, 1e4, 0.0, 1e9, "1/m^2",
         "weight of the base position error x, y, z (base axes)"},
        {"Q_base_orientation", PShape::Vector, 3, 1e3, 0.0, 1e9, "1/rad^2",
         "weight of the base orientation error (rotation vector)"},
        {"Q_joint_position", PShape::PerJoint, 1, 1.0, 0.0, 1e8, "1/rad^2",
         "weight of the joint angle errors"},
        {"Q_base_linear_velocity", PShape::Vector, 3, 10.0, 0.0, 1e8, "1/(m/s)^2",
         "weight of the base linear velocity"},
        {"Q_base_angular_velocity", PShape::Vector, 3, 1.0, 0.0, 1e8, "1/(rad/s)^2",
         "weight of the base angular velocity"},
        {"Q_joint_velocity", PShape::PerJoint, 1, 1e-4, 0.0, 1e6, "1/(rad/s)^2",
         "weight of the joint rates"},
    };
  }
  specs.push_back({"R", PShape::PerJoint, 1, 100.0, 1e-9, 1e9, "-",
                   "torque cost relative to the joint's effort limit: R_jj = R / effort^2"});
  specs.push_back({"R_acc", PShape::Scalar, 1, 1e-5, 0.0, 1e3, "1/(rad/s^2)^2",
                   "cost of the acceleration a joint's torque causes on its own under the contacts: "
                   "R_jj += R_acc Phi_jj^2; bounds the bandwidth of light links"});
  specs.push_back({"left_load_share", PShape::Scalar, 1, 0.5, 0.0, 1.0, "-",
                   "share of the weight on the left foot in double support (feed-forward tau0)"});
  specs.push_back({"cop_guard", PShape::Scalar, 1, 1.0, 0.0, 1.0, "-",
                   "1: guard the supporting feet: in double support the contact wrench guard "
                   "(model-predicted wrenches: each foot pushes with >= min_foot_force, its CoP "
                   "inside the sole shrunk by cop_margin); on one foot, and when the guard is "
                   "infeasible, clamp the ankle torques by the measured CoP"});
  specs.push_back({"cop_margin", PShape::Scalar, 1, 0.01, 0.0, 0.05, "m",
                   "foot guards: the sole shrunk by this on every side"});
  specs.push_back({"wrench_guard", PShape::Scalar, 1, 1.0, 0.0, 1.0, "-",
                   "1: in double support the contact wrench guard; 0: the measured-CoP ankle clamp "
                   "there too (docs/lqr.md)"});
  specs.push_back({"wrench_guard_metric", PShape::Scalar, 1, 1.0, 0.0, 1.0, "-",
                   "contact wrench guard: 1: the smallest change of the joint accelerations it "
                   "causes (inertia-weighted, plus wrench_guard_regularization of the effort-scaled "
                   "torque change); 0: the smallest effort-scaled torque change"});
  specs.push_back({"wrench_guard_regularization", PShape::Scalar, 1, 0.003, 1e-6, 1e3, "-",
                   "contact wrench guard: weight of the effort-scaled torque change in the "
                   "acceleration metric, relative to its mean diagonal"});
  specs.push_back({"min_foot_force", PShape::Scalar, 1, 50.0, 0.0, 1e4, "N",
                   "contact wrench guard: the normal force each foot keeps at least, by the model"});
  specs.push_back({"foot_friction", PShape::Scalar, 1, 0.1, 0.01, 100.0, "-",
                   "contact wrench guard: |f_t| <= foot_friction f_z for each sole, in its axes; "
                   "far below the ground's 1.0: on a foot left with ~50 N the model's tangential "
                   "force differs from the real one by 10-20 N (docs/lqr.md)"});
  specs.push_back({"foot_torsion", PShape::Scalar, 1, 0.01, 0.0, 10.0, "m",
                   "contact wrench guard: |n_z| <= foot_torsion f_z, the yaw moment each sole may take"});
  for (ParamSpec& spec : oneFootRecoveryParamSpecs()) specs.push_back(std::move(spec));
  return specs;
}

LqrProblem lqrProblemFromParams(const ControllerContext& ctx, LqrCost cost,
                                const ParamValues& params) {
  if (ctx.model == nullptr) throw std::invalid_argument("LQR: the context has no model");
  const Model& model = *ctx.model;
  validateParams(lqrParamSpecs(cost), params, model.nj);
  if (!ctx.left_support && !ctx.right_support) {
    throw std::invalid_argument("LQR: the posture has no supporting foot to balance on");
  }
  if (ctx.q_ref.size() != model.nq) {
    throw std::invalid_argument("LQR: the reference posture has the wrong size");
  }
  LqrProblem p;
  p.q0 = ctx.q_ref;
  supportContacts(ctx, params.at("left_load_share")[0], p.contacts, p.load_share);
  p.cost = cost;
  if (cost == LqrCost::Momentum) {
    p.momentum.Q_com = vec3(params, "Q_com").asDiagonal();
    p.momentum.Q_G.setZero();
    p.momentum.Q_G.diagonal() << vec3(params, "Q_G_linear"), vec3(params, "Q_G_angular");
    p.momentum.Q_R.joint_position = params.at("Q_R_q");
    p.momentum.Q_R.joint_velocity = params.at("Q_R_v");
  } else {
    p.plain.base_position = vec3(params, "Q_base_position");
    p.plain.base_orientation = vec3(params, "Q_base_orientation");
    p.plain.joint_position = params.at("Q_joint_position");
    p.plain.base_linear_velocity = vec3(params, "Q_base_linear_velocity");
    p.plain.base_angular_velocity = vec3(params, "Q_base_angular_velocity");
    p.plain.joint_velocity = params.at("Q_joint_velocity");
  }
  const Eigen::VectorXd effort = model.effortLimits();
  if (!(effort.array() > 0.0).all()) {
    throw std::invalid_argument("LQR: every joint needs an effort limit > 0 in the URDF to scale R");
  }
  p.R = params.at("R").cwiseQuotient(effort.cwiseAbs2());
  p.R_acceleration = params.at("R_acc")[0];
  p.control_period = ctx.dt;
  p.sensing = ctx.joint_sensing;
  p.torque_loop = ctx.torque_loop;
  return p;
}

CopGuard copGuardFromParams(const ControllerContext& ctx, const ParamValues& params) {
  CopGuard guard;
  guard.enabled = params.at("cop_guard")[0] >= 0.5;
  guard.margin = params.at("cop_margin")[0];
  // switched off, the guard has no feet: a robot whose ankles it cannot clamp still runs
  if (!guard.enabled) return guard;
  for (int side = 0; side < 2; ++side) {
    if (!(side == 0 ? ctx.left_support : ctx.right_support)) continue;
    const std::string& sole = side == 0 ? ctx.left_sole_frame : ctx.right_sole_frame;
    guard.feet.push_back(makeFootGuard(*ctx.model, ctx.q_ref, sole));
    if (guard.feet.back().pitch_joint < 0 && guard.feet.back().roll_joint < 0) {
      throw std::invalid_argument("CoP guard: no joint of the foot of '" + sole +
                                  "' turns its sole about the ankle centre; set cop_guard: 0");
    }
  }
  return guard;
}

ContactWrenchGuard wrenchGuardFromParams(const ControllerContext& ctx, const ParamValues& params) {
  std::vector<std::string> soles;
  if (ctx.left_support) soles.push_back(ctx.left_sole_frame);
  if (ctx.right_support) soles.push_back(ctx.right_sole_frame);
  ContactWrenchGuard guard = makeContactWrenchGuard(
      *ctx.model, ctx.q_ref, soles,
      ctx.left_support && ctx.right_support && params.at("cop_guard")[0] >= 0.5 &&
          params.at("wrench_guard")[0] >= 0.5,
      {params.at("min_foot_force")[0], params.at("cop_margin")[0], params.at("foot_friction")[0],
       params.at("foot_torsion")[0]});
  guard.acceleration_metric_regularization =
      params.at("wrench_guard_metric")[0] >= 0.5 ? params.at("wrench_guard_regularization")[0] : 0.0;
  return guard;
}

std::shared_ptr<const LqrGains> computeLqrGains(const ControllerContext& ctx, LqrCost cost,
                                                const ParamValues& params) {
  return std::make_shared<const LqrGains>(
      designLqr(*ctx.model, lqrProblemFromParams(ctx, cost, params)));
}

}  // namespace pushsim::control
