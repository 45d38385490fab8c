#include "control/lqr/lqr_cost.hpp"

#include <gtest/gtest.h>

#include <random>

#include "control/model/configuration.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

PlainLqrWeights zeroWeights(int nj) {
  PlainLqrWeights w;
  w.joint_position = Eigen::VectorXd::Zero(nj);
  w.joint_velocity = Eigen::VectorXd::Zero(nj);
  return w;
}

// x^T Q x of the momentum cost is the task-space cost it stands for (eqs. 3.28, 3.30):
// the CoM displacement from finite differences of centerOfMass along q0 [+] dq, and the
// centroidal momentum from computeCentroidalDynamics at v
TEST(LqrCost, MomentumCostWeightsCoMDisplacementAndCentroidalMomentum) {
  const testing::TreeCase tree = testing::humanoidCase();
  const Model& model = tree.model;
  std::mt19937 rng(5);
  const Eigen::VectorXd q0 = testing::randomConfiguration(model, rng, 0.5);
  MomentumLqrWeights w;
  w.Q_R = zeroWeights(model.nj);
  Eigen::Matrix3d Lc = Eigen::Matrix3d::Random();
  w.Q_com = Lc * Lc.transpose();
  Matrix6d Lg = Matrix6d::Random();
  w.Q_G = Lg * Lg.transpose();
  Data data(model);
  const Eigen::MatrixXd Q = momentumLqrCost(model, data, q0, w);
  ASSERT_EQ(Q.rows(), 2 * model.nv);

  const Eigen::VectorXd dq = testing::randomVector(model.nv, rng, 1.0);
  const Eigen::VectorXd v = testing::randomVector(model.nv, rng, 1.0);
  const double h = 1e-6;
  Data d2(model);
  const Eigen::Vector3d c_plus = centerOfMass(model, d2, integrate(model, q0, dq, h));
  const Eigen::Vector3d c_minus = centerOfMass(model, d2, integrate(model, q0, dq, -h));
  const Eigen::Vector3d dcom = (c_plus - c_minus) / (2.0 * h);
  computeCentroidalDynamics(model, d2, q0, v);
  const Vector6d hG = d2.h_G;

  Eigen::VectorXd x_pos = Eigen::VectorXd::Zero(2 * model.nv);
  x_pos.head(model.nv) = dq;
  Eigen::VectorXd x_vel = Eigen::VectorXd::Zero(2 * model.nv);
  x_vel.tail(model.nv) = v;
  const double want_pos = dcom.dot(w.Q_com * dcom);
  const double want_vel = hG.dot(w.Q_G * hG);
  EXPECT_NEAR(x_pos.dot(Q * x_pos), want_pos, 1e-7 * want_pos);
  EXPECT_NEAR(x_vel.dot(Q * x_vel), want_vel, 1e-10 * want_vel);
  // no cross terms between positions and velocities (3.26)
  EXPECT_EQ(Q.topRightCorner(model.nv, model.nv).norm(), 0.0);
  // positive semidefinite, rank 3 + 6 without regularisation
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Q);
  EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-9 * eig.eigenvalues().maxCoeff());
  int rank = 0;
  for (double l : eig.eigenvalues()) rank += l > 1e-9 * eig.eigenvalues().maxCoeff();
  EXPECT_EQ(rank, 9);
}

TEST(LqrCost, PlainCostIsTheDiagonalInStateOrder) {
  const testing::TreeCase tree = testing::humanoidCase();
  const Model& model = tree.model;
  PlainLqrWeights w = zeroWeights(model.nj);
  w.base_position = Eigen::Vector3d(1, 2, 3);
  w.base_orientation = Eigen::Vector3d(4, 5, 6);
  w.joint_position.setLinSpaced(model.nj, 10, 40);
  w.base_linear_velocity = Eigen::Vector3d(7, 8, 9);
  w.base_angular_velocity = Eigen::Vector3d(0.1, 0.2, 0.3);
  w.joint_velocity.setConstant(0.5);
  const Eigen::MatrixXd Q = plainLqrCost(model, w);
  const int nv = model.nv;
  EXPECT_EQ(Q(1, 1), 2.0);
  EXPECT_EQ(Q(5, 5), 6.0);
  EXPECT_EQ(Q(6, 6), 10.0);
  EXPECT_EQ(Q(nv - 1, nv - 1), 40.0);
  EXPECT_EQ(Q(nv, nv), 7.0);
  EXPECT_EQ(Q(nv + 5, nv + 5), 0.3);
  EXPECT_EQ(Q(2 * nv - 1, 2 * nv - 1), 0.5);
  EXPECT_EQ((Q - Eigen::MatrixXd(Q.diagonal().asDiagonal())).norm(), 0.0);
}

TEST(LqrCost, RejectsNegativeWeightsAndIndefiniteTaskWeights) {
  const testing::TreeCase tree = testing::humanoidCase();
  const Model& model = tree.model;
  PlainLqrWeights w = zeroWeights(model.nj);
  w.joint_position[3] = -1.0;
  EXPECT_THROW(plainLqrCost(model, w), std::invalid_argument);
  w = zeroWeights(model.nj - 1);
  EXPECT_THROW(plainLqrCost(model, w), std::invalid_argument);
  MomentumLqrWeights m;
  m.Q_R = zeroWeights(model.nj);
  m.Q_com(0, 0) = -1.0;
  Data data(model);
  EXPECT_THROW(momentumLqrCost(model, data, neutral(model), m), std::invalid_argument);
}

// x^T Q x of a frame cost is the weighted square of the frame's world displacement and velocity
// along x: finite differences of its pose along q0 [+] h dq, and frameVelocity at v
TEST(LqrCost, FrameCostWeightsTheFramesWorldDisplacementAndVelocity) {
  const testing::TreeCase tree = testing::humanoidCase();
  const Model& model = tree.model;
  const int nv = model.nv;
  std::mt19937 rng(11);
  const Eigen::VectorXd q0 = testing::randomConfiguration(model, rng, 0.5);
  FrameLqrWeights w;
  w.frame = "r_sole";
  w.pose << 1.0, 2.0, 3.0, 0.5, 0.25, 4.0;
  w.rate << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  Data data(model);
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(2 * nv, 2 * nv);
  addFrameLqrCost(model, data, q0, w, Q);

  const int f = model.frameIndex("r_sole");
  const Eigen::VectorXd dq = testing::randomVector(nv, rng, 1.0);
  const Eigen::VectorXd v = testing::randomVector(nv, rng, 1.0);
  const double h = 1e-6;
  Data d2(model);
  forwardKinematics(model, d2, integrate(model, q0, dq, h));
  const Eigen::Isometry3d X_plus = framePlacement(model, d2, f);
  forwardKinematics(model, d2, integrate(model, q0, dq, -h));
  const Eigen::Isometry3d X_minus = framePlacement(model, d2, f);
  Vector6d d;
  d << (X_plus.translation() - X_minus.translation()) / (2.0 * h),
      testing::rotationDifferenceWorld(X_minus.linear(), X_plus.linear()) / (2.0 * h);
  forwardKinematics(model, d2, q0, v);
  const Vector6d V = frameVelocity(model, d2, f, ReferenceFrame::LocalWorldAligned);

  Eigen::VectorXd x_pos = Eigen::VectorXd::Zero(2 * nv);
  x_pos.head(nv) = dq;
  Eigen::VectorXd x_vel = Eigen::VectorXd::Zero(2 * nv);
  x_vel.tail(nv) = v;
  const double want_pos = d.dot(w.pose.asDiagonal() * d);
  const double want_vel = V.dot(w.rate.asDiagonal() * V);
  EXPECT_NEAR(x_pos.dot(Q * x_pos), want_pos, 1e-6 * want_pos);
  EXPECT_NEAR(x_vel.dot(Q * x_vel), want_vel, 1e-10 * want_vel);
  EXPECT_EQ(Q.topRightCorner(nv, nv).norm(), 0.0);
  EXPECT_LE((Q - Q.transpose()).norm(), 1e-12 * Q.norm());

  w.frame = "no_such_frame";
  EXPECT_THROW(addFrameLqrCost(model, data, q0, w, Q), std::invalid_argument);
  w.frame = "r_sole";
  w.rate[2] = -1.0;
  EXPECT_THROW(addFrameLqrCost(model, data, q0, w, Q), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
