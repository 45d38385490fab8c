// A biped whose legs have no ankle roll (tests/data/biped5) standing on both flat feet: its
// contact Jacobian has rank 11 of 12 (the feet can squeeze each other along the line through
// the hips), which made every LQR design fail with singular_dynamics (issue 17 item 3).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <string>

#include "control/lqr/contact_linearization.hpp"
#include "control/lqr/lqr_design.hpp"
#include "control/model/configuration.hpp"
#include "control/model/contact.hpp"
#include "control/model/data.hpp"
#include "control/model/gravity_compensation.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/urdf_parser.hpp"

namespace pushsim::control {
namespace {

struct Biped {
  Model model;
  Eigen::VectorXd q0;
  std::vector<ContactDef> feet{{"left_sole", ContactType::Flat}, {"right_sole", ContactType::Flat}};
};

// knees bent by `knee`, the feet flat under the hips; `hip_roll` tilts both legs the same way
// (the hips stay on one line along y, so the rank stays 11)
Biped biped(double knee = 0.6) {
  Biped b;
  b.model = parseUrdfFile(PUSHSIM_SOURCE_DIR "/tests/data/biped5/biped5.urdf");
  b.q0 = neutral(b.model);
  for (const char* side : {"left_", "right_"}) {
    const std::string p = side;
    b.q0[7 + b.model.findJoint(p + "hip_pitch")] = -0.5 * knee;
    b.q0[7 + b.model.findJoint(p + "knee")] = knee;
    b.q0[7 + b.model.findJoint(p + "ankle_pitch")] = -0.5 * knee;
  }
  return b;
}

int rankOf(const Eigen::MatrixXd& A, double tolerance) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
  const Eigen::VectorXd s = svd.singularValues();
  int r = 0;
  for (int i = 0; i < s.size(); ++i) r += s[i] > tolerance * s[0] ? 1 : 0;
  return r;
}

TEST(RankDeficientContacts, TwoFlatFeetWithoutAnkleRollHaveRankElevenOfTwelve) {
  const Biped b = biped();
  const ContactSet set = makeContactSet(b.model, b.feet);
  Data data(b.model);
  ContactData cdata(b.model, set);
  forwardKinematics(b.model, data, b.q0);
  contactJacobian(b.model, data, set, cdata);
  ASSERT_EQ(cdata.Jc.rows(), 12);
  EXPECT_EQ(rankOf(cdata.Jc, 1e-10), 11);
  // the left null space is the squeeze: equal and opposite forces along y on the two feet
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(cdata.Jc, Eigen::ComputeFullU);
  const Eigen::VectorXd w = svd.matrixU().col(11);
  EXPECT_LT((cdata.Jc.transpose() * w).norm(), 1e-12);
  EXPECT_NEAR(w[1] + w[7], 0.0, 1e-12);
  EXPECT_GT(std::abs(w[1]), 0.1);
  // and the full-Jc dynamics refuse it: this is what the design stopped at
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(b.model.nj);
  EXPECT_FALSE(contactDynamics(b.model, data, set, cdata, b.q0, Eigen::VectorXd::Zero(b.model.nv), tau));
}

TEST(RankDeficientContacts, LinearizationEnforcesTheRangeAndKeepsTheFeetStill) {
  const Biped b = biped();
  const ContactSet set = makeContactSet(b.model, b.feet);
  Data data(b.model);
  ContactData cdata(b.model, set);
  ASSERT_TRUE(gravityCompensation(b.model, data, set, cdata, b.q0, Eigen::Vector2d(0.5, 0.5)).feasible);
  const ContactLinearization lin = linearizeContactDynamics(b.model, set, b.q0, cdata.tau0);
  ASSERT_TRUE(lin.ok) << lin.message;
  EXPECT_EQ(lin.m, 12);
  EXPECT_EQ(lin.rank, 11);
  const int r = b.model.nv - 11;
  ASSERT_EQ(lin.N.cols(), 2 * r);
  EXPECT_LT((lin.N.transpose() * lin.N - Eigen::MatrixXd::Identity(2 * r, 2 * r)).norm(), 1e-12);
  EXPECT_LT((lin.Jc * lin.N.topRows(b.model.nv)).norm(), 1e-12);
  // the gravity compensation holds the posture: no acceleration at rest
  EXPECT_LT(lin.qdd0.norm(), 1e-9);
  // no torque and no posture perturbation accelerates a foot (to the finite differences)
  EXPECT_LT((lin.Jc * lin.PhiSt).norm(), 1e-10 * lin.PhiSt.norm());
  EXPECT_LT((lin.Jc * lin.Gamma).norm(), 1e-5 * lin.Gamma.norm());
  // Gamma is smooth: halving the step changes it by the truncation error only, not by the
  // O(1/h) jump of an unresolved squeeze force
  ContactLinearizationDef half;
  half.fd_step = 0.5 * ContactLinearizationDef{}.fd_step;
  const ContactLinearization fine = linearizeContactDynamics(b.model, set, b.q0, cdata.tau0, half);
  ASSERT_TRUE(fine.ok) << fine.message;
  EXPECT_LT((fine.A_m - lin.A_m).norm(), 1e-6 * lin.A_m.norm());
}

LqrProblem momentumProblem(const Biped& b) {
  LqrProblem p;
  p.q0 = b.q0;
  p.contacts = b.feet;
  p.load_share = Eigen::Vector2d(0.5, 0.5);
  p.cost = LqrCost::Momentum;
  // the defaults of lqr_momentum (control/controller/lqr_params.cpp)
  p.momentum.Q_com = Eigen::Vector3d::Constant(1e4).asDiagonal();
  p.momentum.Q_G.diagonal() << Eigen::Vector3d::Constant(0.025), Eigen::Vector3d::Constant(0.04);
  p.momentum.Q_R.joint_position = Eigen::VectorXd::Constant(b.model.nj, 1.0);
  p.momentum.Q_R.joint_velocity = Eigen::VectorXd::Constant(b.model.nj, 1e-3);
  p.R = Eigen::VectorXd::Constant(b.model.nj, 100.0 / (200.0 * 200.0));
  p.R_acceleration = 1e-5;
  p.control_period = 1e-3;
  return p;
}

TEST(RankDeficientContacts, DoubleSupportDesignsGainsAndTheSampledLoopIsStable) {
  for (const double knee : {0.4, 0.8}) {
    const Biped b = biped(knee);
    const LqrGains g = designLqr(b.model, momentumProblem(b));
    ASSERT_EQ(g.status, LqrStatus::Ok) << "knee " << knee << ": " << g.message;
    EXPECT_EQ(g.linearization.rank, 11);
    EXPECT_LT(g.care.residual, 1e-9);
    EXPECT_LT(g.care.max_real_eigenvalue, 0.0);
    EXPECT_GT(g.sampled_spectral_radius, 0.0);
    EXPECT_LT(g.sampled_spectral_radius, 1.0);
    // the gains see consistent states only
    const Eigen::MatrixXd& N = g.linearization.N;
    EXPECT_LT((g.K - g.K * N * N.transpose()).norm(), 1e-12 * g.K.norm());
    // the closed loop on the reduced system, recomputed here, is stable
    const Eigen::MatrixXd Acl = g.linearization.A_m - g.linearization.B_m * g.care.K;
    const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(Acl).eigenvalues();
    EXPECT_LT(ev.real().maxCoeff(), 0.0);
  }
}

}  // namespace
}  // namespace pushsim::control
