#include "control/walking/whole_body_ik.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control/model/configuration.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "control/model/urdf_parser.hpp"
#include "tests/control/model/postures.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

struct Fixture {
  Model model = parseUrdfFile(testing::humanoidUrdfPath());
  Eigen::VectorXd q0 = testing::loadHumanoidPostures(model).at("stand_centered").q;
  WholeBodyIkModel ik = makeWholeBodyIkModel(model, "l_sole", "r_sole");
  WholeBodyIkData ws{model, ik};
  WholeBodyTargets at_posture;

  Fixture() {
    Data d(model);
    forwardKinematics(model, d, q0);
    for (int s = 0; s < 2; ++s) at_posture.X_WSole[s] = framePlacement(model, d, ik.sole_frame[s]);
    at_posture.p_WCom = centerOfMass(model, d, q0);
    at_posture.quat_WBase = baseQuaternion(q0);
  }
};

// a gait-like motion of the targets: the CoM sways sideways and forwards, the right sole lifts
// and moves forward and turns, the base yaws; all smooth, with exact derivatives
WholeBodyTargets movingTargets(const WholeBodyTargets& base, double t) {
  const double w = 2.0;  // [rad/s]
  WholeBodyTargets x = base;
  const double s = std::sin(w * t), c = std::cos(w * t);
  x.p_WCom += Eigen::Vector3d(0.03 * s, 0.06 * s, 0.0);
  x.v_WCom = Eigen::Vector3d(0.03 * w * c, 0.06 * w * c, 0.0);
  x.a_WCom = Eigen::Vector3d(-0.03 * w * w * s, -0.06 * w * w * s, 0.0);
  const double h = 0.04 * s * s;  // lift [m]
  const double dh = 0.08 * w * s * c, ddh = 0.08 * w * w * (c * c - s * s);
  x.X_WSole[1].translation() += Eigen::Vector3d(0.05 * s, 0.0, h);
  x.V_WSole[1].head<3>() = Eigen::Vector3d(0.05 * w * c, 0.0, dh);
  x.A_WSole[1].head<3>() = Eigen::Vector3d(-0.05 * w * w * s, 0.0, ddh);
  const double yaw = 0.1 * s, dyaw = 0.1 * w * c, ddyaw = -0.1 * w * w * s;
  x.X_WSole[1].linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * base.X_WSole[1].linear();
  x.V_WSole[1].tail<3>() = Eigen::Vector3d(0.0, 0.0, dyaw);
  x.A_WSole[1].tail<3>() = Eigen::Vector3d(0.0, 0.0, ddyaw);
  const double byaw = 0.5 * yaw;
  x.quat_WBase = Eigen::Quaterniond(Eigen::AngleAxisd(byaw, Eigen::Vector3d::UnitZ())) * base.quat_WBase;
  x.w_WBase = Eigen::Vector3d(0.0, 0.0, 0.5 * dyaw);
  x.dw_WBase = Eigen::Vector3d(0.0, 0.0, 0.5 * ddyaw);
  return x;
}

TEST(WholeBodyIk, ReproducesThePostureFromItsOwnTargets) {
  Fixture f;
  Eigen::VectorXd q = f.q0, v(f.model.nv), a(f.model.nv);
  const WholeBodyIkResult r = solveWholeBodyIk(f.model, f.ik, {}, f.ws, f.at_posture, f.q0, q, v, a);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_LT(difference(f.model, f.q0, q).norm(), 1e-12);
  EXPECT_LT(v.norm(), 1e-12);
  EXPECT_LT(a.norm(), 1e-12);
}

TEST(WholeBodyIk, MeetsEveryTaskAndHoldsTheUpperBody) {
  Fixture f;
  WholeBodyTargets t = f.at_posture;
  t.p_WCom += Eigen::Vector3d(0.02, 0.07, -0.01);
  t.X_WSole[1].translation() += Eigen::Vector3d(0.1, -0.02, 0.05);
  t.X_WSole[1].linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.quat_WBase = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()));
  Eigen::VectorXd q = f.q0, v(f.model.nv), a(f.model.nv);
  const WholeBodyIkResult r = solveWholeBodyIk(f.model, f.ik, {}, f.ws, t, f.q0, q, v, a);
  ASSERT_TRUE(r.converged) << r.residual;
  EXPECT_LE(r.iterations, 8);
  EXPECT_LT(wholeBodyIkResidual(f.model, f.ik, t, q).norm(), 1e-10);
  // independent check of the tasks by forward kinematics
  Data d(f.model);
  forwardKinematics(f.model, d, q);
  for (int s = 0; s < 2; ++s) {
    const Eigen::Isometry3d X = framePlacement(f.model, d, f.ik.sole_frame[s]);
    EXPECT_LT((X.translation() - t.X_WSole[s].translation()).norm(), 1e-10);
    EXPECT_LT((X.linear() - t.X_WSole[s].linear()).norm(), 1e-10);
  }
  EXPECT_LT((centerOfMass(f.model, d, q) - t.p_WCom).norm(), 1e-10);
  EXPECT_LT(baseQuaternion(q).angularDistance(t.quat_WBase), 1e-10);
  for (const int j : f.ik.held_joints) EXPECT_EQ(q[7 + j], f.q0[7 + j]) << f.model.joint_names[j];
  EXPECT_EQ(f.ik.held_joints.size(), 17u);  // torso 3 + arms 2 x 7
}

// v and a are the time derivatives of the solved q and v on every task row (central
// differences with h = 1e-4 s have an error O(h^2), about 1e-8 here); off the tasks they differ
// only along the redundancy, where the posture pull moves q slowly: a small share of |v|
TEST(WholeBodyIk, VelocityAndAccelerationAreTheDerivativesOfTheSolutionOnTheTasks) {
  Fixture f;
  const Model& m = f.model;
  const double h = 1e-4;
  Eigen::VectorXd q_prev = f.q0, q = f.q0, q_next = f.q0;
  Eigen::VectorXd v_prev(m.nv), v(m.nv), v_next(m.nv), a(m.nv), scratch(m.nv);
  for (const double t : {0.3, 0.9, 1.7}) {
    solveWholeBodyIk(m, f.ik, {}, f.ws, movingTargets(f.at_posture, t - h), f.q0, q_prev, v_prev, scratch);
    solveWholeBodyIk(m, f.ik, {}, f.ws, movingTargets(f.at_posture, t + h), f.q0, q_next, v_next, scratch);
    const WholeBodyIkResult r = solveWholeBodyIk(m, f.ik, {}, f.ws, movingTargets(f.at_posture, t), f.q0, q, v, a);
    ASSERT_TRUE(r.converged) << t;
    const Eigen::VectorXd v_fd = (difference(m, q, q_next) - difference(m, q, q_prev)) / (2.0 * h);
    const Eigen::VectorXd a_fd = (v_next - v_prev) / (2.0 * h);
    const Eigen::MatrixXd J = wholeBodyIkTaskJacobian(m, f.ik, q);
    EXPECT_LT((J * (v_fd - v)).norm(), 1e-6 * (1.0 + v.norm())) << "t " << t;
    // measured: 0.3 to 1.3 % of |v|, and J (a_fd - a) = -Jdot (v_fd - v) up to 0.2 % of |a|
    EXPECT_LT((v_fd - v).norm(), 0.02 * v.norm()) << "t " << t;
    EXPECT_LT((J * (a_fd - a)).norm(), 5e-3 * (1.0 + a.norm())) << "t " << t;
  }
}

// the redundancy (hip against ankle rotation) is pinned to the posture: after a whole cycle
// of warm-started solves the targets are back where they started and so is q
TEST(WholeBodyIk, TheRedundancyDoesNotDriftAlongAGait) {
  Fixture f;
  const Model& m = f.model;
  Eigen::VectorXd q = f.q0, v(m.nv), a(m.nv);
  const double period = M_PI;  // of movingTargets [s]
  double worst = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    const double t = period * k / 1000.0;
    const WholeBodyTargets target = movingTargets(f.at_posture, t);
    const WholeBodyIkResult r = solveWholeBodyIk(m, f.ik, {}, f.ws, target, f.q0, q, v, a);
    ASSERT_TRUE(r.converged) << t;
    worst = std::max(worst, r.residual);
  }
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(difference(m, f.q0, q).norm(), 1e-8);
}

TEST(WholeBodyIk, RejectsUnknownSoles) {
  const Model model = parseUrdfFile(testing::humanoidUrdfPath());
  EXPECT_THROW(makeWholeBodyIkModel(model, "l_sole", "no_such_frame"), std::invalid_argument);
  EXPECT_THROW(makeWholeBodyIkModel(model, "l_sole", "l_foot"), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
