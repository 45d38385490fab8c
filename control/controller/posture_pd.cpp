#include "control/controller/posture_pd.hpp"

#include <stdexcept>

#include "control/controller/support_contacts.hpp"
#include "control/model/gravity_compensation.hpp"

namespace pushsim::control {

std::vector<ParamSpec> PosturePd::paramSpecs() {
  return {
      {"kp", ParamSpec::Shape::PerJoint, 1, 300.0, 0.0, 1e5, "N m/rad",
       "joint stiffness towards the reference posture"},
      {"kd", ParamSpec::Shape::PerJoint, 1, 10.0, 0.0, 1e4, "N m s/rad", "joint damping"},
      {"gravity_compensation", ParamSpec::Shape::Scalar, 1, 1.0, 0.0, 1.0, "-",
       "weight of the posture's gravity-compensating torque (0 off, 1 on)"},
      {"left_load_share", ParamSpec::Shape::Scalar, 1, 0.5, 0.0, 1.0, "-",
       "share of the weight on the left foot in double support"},
  };
}

PosturePd::PosturePd(const ControllerContext& ctx, const ParamValues& params)
    : ctx_(ctx), model_(*ctx.model) {
  validateParams(paramSpecs(), params, model_.nj);
  if (ctx.q_ref.size() != model_.nq) {
    throw std::invalid_argument("pd_posture: reference posture has the wrong size");
  }
  q0_ = ctx.q_ref;
  motions_ = ctx.motions;
  q_ref_ = q0_;
  v_ref_ = Eigen::VectorXd::Zero(model_.nv);
  kp_ = params.at("kp");
  kd_ = params.at("kd");
  K_ = std::make_shared<const Eigen::MatrixXd>(jointPdGainMatrix(model_, kp_, kd_));
  tau_ff_ = params.at("gravity_compensation")[0] * gravityCompensationTorque(ctx, params.at("left_load_share")[0]);
  sig_max_error_ = telemetry_.add("pd_max_joint_error");
  telemetry_.state = "standing";
}

Controller::ParamUpdate PosturePd::prepareParams(const ParamValues& params) const {
  validateParams(paramSpecs(), params, model_.nj);
  Eigen::VectorXd tau_ff = params.at("gravity_compensation")[0] *
                           gravityCompensationTorque(ctx_, params.at("left_load_share")[0]);
  // made here, while the old matrix lives: the new one has another address (GainsInUse)
  auto K = std::make_shared<const Eigen::MatrixXd>(jointPdGainMatrix(model_, params.at("kp"), params.at("kd")));
  return [kp = params.at("kp"), kd = params.at("kd"), tau_ff, K = std::move(K)](Controller& c) {
    auto& pd = static_cast<PosturePd&>(c);
    pd.kp_ = kp;
    pd.kd_ = kd;
    pd.K_ = K;
    pd.tau_ff_ = tau_ff;
  };
}

void PosturePd::step(const Sensors& s, Command& cmd) {
  if (!motions_.empty()) referenceAt(model_, motions_, q0_, s.t, q_ref_, v_ref_);
  const auto e = q_ref_.tail(model_.nj) - s.q.tail(model_.nj);
  const auto ed = v_ref_.tail(model_.nj) - s.v.tail(model_.nj);
  cmd.tau = kp_.cwiseProduct(e) + kd_.cwiseProduct(ed) + tau_ff_;
  telemetry_.values[sig_max_error_] = e.cwiseAbs().maxCoeff();
}

Eigen::MatrixXd jointPdGainMatrix(const Model& model, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd) {
  if (kp.size() != model.nj || kd.size() != model.nj) {
    throw std::invalid_argument("jointPdGainMatrix: kp and kd need one entry per joint");
  }
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(model.nj, 2 * model.nv);
  for (int j = 0; j < model.nj; ++j) {
    K(j, 6 + j) = kp[j];
    K(j, model.nv + 6 + j) = kd[j];
  }
  return K;
}

Eigen::VectorXd gravityCompensationTorque(const ControllerContext& ctx, double left_share) {
  const Model& model = *ctx.model;
  std::vector<ContactDef> feet;
  Eigen::VectorXd shares;
  supportContacts(ctx, left_share, feet, shares);
  const ContactSet set = makeContactSet(model, feet);
  Data data(model);
  ContactData cdata(model, set);
  const GravityCompensationResult r = gravityCompensation(
      model, data, set, cdata, ctx.q_ref, shares);
  if (!r.feasible) {
    throw std::invalid_argument("the supporting feet cannot hold the reference posture "
                                "(balance residual " + std::to_string(r.residual) + ")");
  }
  return cdata.tau0;
}

}  // namespace pushsim::control
