#include "control/walking/feedforward_torque.hpp"

#include <gtest/gtest.h>

#include "control/model/configuration.hpp"
#include "control/model/dynamics.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "control/model/urdf_parser.hpp"
#include "control/model/weight_shift_posture.hpp"
#include "tests/control/model/postures.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

struct Fixture {
  Model model = parseUrdfFile(testing::humanoidUrdfPath());
  Eigen::VectorXd q0 = testing::loadHumanoidPostures(model).at("stand_centered").q;
  FeedforwardModel ff;
  FeedforwardData ws{model};
  ContactForceDistributionDef def;
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv);

  Fixture() {
    ff.sole_frame[0] = model.frameIndex("l_sole");
    ff.sole_frame[1] = model.frameIndex("r_sole");
    for (int s = 0; s < 2; ++s) ff.p_SCentre[s] = ff.sole[s].center();
  }
  Eigen::Vector3d com(const Eigen::VectorXd& q) const {
    Data d(model);
    return centerOfMass(model, d, q);
  }
  // the posture with the CoM moved sideways by dy [m], both soles kept
  Eigen::VectorXd shifted(double dy) const {
    const WeightShiftResult r = weightShiftPosture(model, q0, {"l_sole", "r_sole"},
                                                   {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()},
                                                   com(q0) + Eigen::Vector3d(0.0, dy, 0.0));
    EXPECT_TRUE(r.converged);
    return r.q;
  }
  // M a + h - S^T tau - sum J^T f: the residual of eq. 3.1 with the wrenches found
  double dynamicsResidual(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                          const Eigen::VectorXd& tau, const bool support[2]) const {
    Data d(model);
    Eigen::VectorXd r = rnea(model, d, q, v, a);
    r.tail(model.nj) -= tau;
    Eigen::MatrixXd J(6, model.nv);
    for (int s = 0; s < 2; ++s) {
      if (!support[s]) continue;
      frameJacobian(model, d, ff.sole_frame[s], ReferenceFrame::LocalWorldAligned, J);
      r -= J.transpose() * ws.f[s];
    }
    return r.norm();
  }
  double cop_x(int s, const Eigen::VectorXd& q) const {  // in the sole frame [m]
    Data d(model);
    forwardKinematics(model, d, q);
    const Eigen::Matrix3d R = framePlacement(model, d, ff.sole_frame[s]).linear();
    return -(R.transpose() * ws.f[s].tail<3>()).y() / (R.transpose() * ws.f[s].head<3>()).z();
  }
};

TEST(FeedforwardTorque, AtRestInDoubleSupportSplitsTheWeightEvenlyWithCentredCops) {
  Fixture f;
  const bool both[2] = {true, true};
  Eigen::VectorXd tau(f.model.nj);
  ASSERT_EQ(computeFeedforwardTorque(f.model, f.ff, f.def, f.ws, both, f.q0, f.zero, f.zero, tau),
            FeedforwardStatus::Ok);
  EXPECT_LT(f.dynamicsResidual(f.q0, f.zero, f.zero, tau, both), 1e-8);
  const double weight = f.model.total_mass * 9.81;
  EXPECT_NEAR(f.ws.f[0].z() + f.ws.f[1].z(), weight, 1e-8);
  EXPECT_NEAR(f.ws.f[0].z(), f.ws.f[1].z(), 0.01 * weight);
  // at rest the ZMP is the CoM's ground projection
  EXPECT_LT((f.ws.p_WZmp - f.com(f.q0).head<2>()).norm(), 1e-9);
  for (int s = 0; s < 2; ++s) EXPECT_NEAR(f.cop_x(s, f.q0), f.ff.p_SCentre[s].x(), 0.005);
}

// the thesis' point: with the ZMP on one sole, the other is unloaded and can lift
TEST(FeedforwardTorque, WithTheCoMOverOneSoleTheOtherCarriesNothing) {
  Fixture f;
  const bool both[2] = {true, true};
  const Eigen::VectorXd q = f.shifted(0.1);  // over the left sole's origin line
  Eigen::VectorXd tau(f.model.nj);
  ASSERT_EQ(computeFeedforwardTorque(f.model, f.ff, f.def, f.ws, both, q, f.zero, f.zero, tau),
            FeedforwardStatus::Ok);
  EXPECT_LT(f.dynamicsResidual(q, f.zero, f.zero, tau, both), 1e-8);
  EXPECT_LT(f.ws.f[1].z(), 1.0);
  EXPECT_GT(f.ws.f[0].z(), f.model.total_mass * 9.81 - 1.0);
  // halfway: a share between the two, the ZMP still at the CoM projection
  const Eigen::VectorXd q_half = f.shifted(0.05);
  computeFeedforwardTorque(f.model, f.ff, f.def, f.ws, both, q_half, f.zero, f.zero, tau);
  EXPECT_GT(f.ws.f[0].z(), f.ws.f[1].z() + 100.0);
  EXPECT_GT(f.ws.f[1].z(), 50.0);
  EXPECT_LT((f.ws.p_WZmp - f.com(q_half).head<2>()).norm(), 1e-9);
}

// a whole robot accelerating sideways at 4 m/s^2 puts the ZMP 0.3 m out, beyond both soles:
// pushing feet cannot do it and the split falls back
TEST(FeedforwardTorque, AnUnsupportableZmpFallsBackToTheLeastSquaresSplit) {
  Fixture f;
  const bool both[2] = {true, true};
  Eigen::VectorXd a = f.zero;
  a[1] = 4.0;  // base linear acceleration along its y axis [m/s^2]
  Eigen::VectorXd tau(f.model.nj);
  EXPECT_EQ(computeFeedforwardTorque(f.model, f.ff, f.def, f.ws, both, f.q0, f.zero, a, tau),
            FeedforwardStatus::LeastSquares);
  EXPECT_LT(f.dynamicsResidual(f.q0, f.zero, a, tau, both), 1e-8);
  EXPECT_LT(f.ws.p_WZmp.y(), -0.25);
}

// in motion the ZMP of the wrenches is that of the centroidal dynamics:
// F = dl/dt - m g, N_O = c x F + dk/dt at the origin; ZMP = (-N_O,y, N_O,x) / F_z
TEST(FeedforwardTorque, TheZmpOfTheWrenchesIsTheZmpOfTheCentroidalDynamics) {
  Fixture f;
  const Model& m = f.model;
  const Eigen::VectorXd q = f.shifted(0.03);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv), a = Eigen::VectorXd::Zero(m.nv);
  for (int k = 0; k < m.nv; ++k) {
    v[k] = 0.05 * std::sin(1.0 + k);
    a[k] = 0.3 * std::cos(2.0 + k);
  }
  for (const bool left_only : {false, true}) {
    const bool support[2] = {true, !left_only};
    Eigen::VectorXd tau(m.nj);
    const FeedforwardStatus st = computeFeedforwardTorque(m, f.ff, f.def, f.ws, support, q, v, a, tau);
    ASSERT_NE(st, FeedforwardStatus::Singular);
    EXPECT_LT(f.dynamicsResidual(q, v, a, tau, support), 1e-8);
    Data d(m);
    computeCentroidalDynamics(m, d, q, v);
    const Vector6d dh = d.A_G * a + d.dA_G_v;
    const Eigen::Vector3d F = dh.head<3>() - m.total_mass * m.gravity_W;
    const Eigen::Vector3d N = d.p_WCom.cross(F) + dh.tail<3>();
    const Eigen::Vector2d zmp(-N.y() / F.z(), N.x() / F.z());
    EXPECT_LT((f.ws.p_WZmp - zmp).norm(), 1e-9) << (left_only ? "one sole" : "both soles");
  }
}

TEST(FeedforwardTorque, DefValidationNamesTheField) {
  ContactForceDistributionDef def;
  def.cop_length = 0.0;
  try {
    validateContactForceDistributionDef(def);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cop_length"), std::string::npos);
  }
  def = {};
  def.margin = -1.0;
  EXPECT_THROW(validateContactForceDistributionDef(def), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
