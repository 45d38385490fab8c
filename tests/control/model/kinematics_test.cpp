#include "control/model/kinematics.hpp"

#include <gtest/gtest.h>

#include <random>

#include "control/model/configuration.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

class KinematicsTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    tree_ = testing::loadCase(GetParam());
    for (const std::string& name : tree_.frames) frames_.push_back(tree_.model.frameIndex(name));
  }
  testing::TreeCase tree_;
  std::vector<int> frames_;
};

TEST_P(KinematicsTest, BodyPosesComposeJointTransforms) {
  const Model& model = tree_.model;
  Data data(model);
  std::mt19937 rng(10);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
  forwardKinematics(model, data, q);
  updateFramePlacements(model, data);
  // independent composition with Eigen's Isometry and AngleAxis
  std::vector<Eigen::Isometry3d> X(model.bodies.size());
  X[0] = Eigen::Translation3d(q.head<3>()) * Eigen::Quaterniond(q[6], q[3], q[4], q[5]);
  for (std::size_t b = 1; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    X[b] = X[body.parent] * body.X_PB * Eigen::AngleAxisd(q[body.idx_q], body.axis_B);
    EXPECT_LT((X[b].matrix() - data.X_WB[b].matrix()).norm(), 1e-13) << body.name;
  }
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    const Eigen::Isometry3d expected = X[model.frames[f].body] * model.frames[f].X_BF;
    EXPECT_LT((expected.matrix() - data.X_WF[f].matrix()).norm(), 1e-13) << model.frames[f].name;
    EXPECT_LT((framePlacement(model, data, static_cast<int>(f)).matrix() - expected.matrix()).norm(),
              1e-13);
  }
}

TEST_P(KinematicsTest, FrameJacobiansAreDerivativesOfThePose) {
  const Model& model = tree_.model;
  Data data(model);
  Data probe(model);
  std::mt19937 rng(11);
  const double eps = 1e-6;
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
    forwardKinematics(model, data, q);
    for (int frame : frames_) {
      Eigen::MatrixXd J_world(6, model.nv), J_local(6, model.nv);
      frameJacobian(model, data, frame, ReferenceFrame::LocalWorldAligned, J_world);
      frameJacobian(model, data, frame, ReferenceFrame::Local, J_local);
      const Eigen::Isometry3d X = framePlacement(model, data, frame);
      for (int k = 0; k < model.nv; ++k) {
        const Eigen::VectorXd dv = Eigen::VectorXd::Unit(model.nv, k);
        forwardKinematics(model, probe, integrate(model, q, dv, eps));
        const Eigen::Isometry3d Xp = framePlacement(model, probe, frame);
        forwardKinematics(model, probe, integrate(model, q, dv, -eps));
        const Eigen::Isometry3d Xm = framePlacement(model, probe, frame);
        Vector6d fd;
        fd.head<3>() = (Xp.translation() - Xm.translation()) / (2 * eps);
        fd.tail<3>() = testing::rotationDifferenceWorld(Xm.linear(), Xp.linear()) / (2 * eps);
        EXPECT_LT((J_world.col(k) - fd).norm(), 1e-7) << model.frames[frame].name << " dof " << k;
        Vector6d fd_local;
        fd_local.head<3>() = X.linear().transpose() * fd.head<3>();
        fd_local.tail<3>() = X.linear().transpose() * fd.tail<3>();
        EXPECT_LT((J_local.col(k) - fd_local).norm(), 1e-7) << model.frames[frame].name << " dof " << k;
      }
    }
  }
}

TEST_P(KinematicsTest, PointJacobianIsTheDerivativeOfThePoint) {
  const Model& model = tree_.model;
  Data data(model);
  Data probe(model);
  std::mt19937 rng(12);
  const double eps = 1e-6;
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
  forwardKinematics(model, data, q);
  const Eigen::Vector3d p_B(0.07, -0.03, 0.11);
  for (int body = 0; body < data.nb; ++body) {
    Eigen::MatrixXd J(3, model.nv);
    pointJacobian(model, data, body, p_B, J);
    for (int k = 0; k < model.nv; ++k) {
      const Eigen::VectorXd dv = Eigen::VectorXd::Unit(model.nv, k);
      forwardKinematics(model, probe, integrate(model, q, dv, eps));
      const Eigen::Vector3d pp = probe.X_WB[body] * p_B;
      forwardKinematics(model, probe, integrate(model, q, dv, -eps));
      const Eigen::Vector3d pm = probe.X_WB[body] * p_B;
      EXPECT_LT((J.col(k) - (pp - pm) / (2 * eps)).norm(), 1e-7) << "body " << body << " dof " << k;
    }
  }
}

TEST_P(KinematicsTest, VelocitiesAreJacobianTimesV) {
  const Model& model = tree_.model;
  Data data(model);
  std::mt19937 rng(13);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
  const Eigen::VectorXd v = testing::randomVector(model.nv, rng, 2.0);
  forwardKinematics(model, data, q, v);
  for (int frame : frames_) {
    for (ReferenceFrame rf : {ReferenceFrame::LocalWorldAligned, ReferenceFrame::Local}) {
      Eigen::MatrixXd J(6, model.nv);
      frameJacobian(model, data, frame, rf, J);
      EXPECT_LT((frameVelocity(model, data, frame, rf) - J * v).norm(), 1e-12);
    }
  }
  const Eigen::Vector3d p_B(-0.02, 0.05, 0.01);
  Eigen::MatrixXd Jp(3, model.nv);
  pointJacobian(model, data, data.nb - 1, p_B, Jp);
  EXPECT_LT((pointVelocity(model, data, data.nb - 1, p_B) - Jp * v).norm(), 1e-12);
}

TEST_P(KinematicsTest, JdotVIsTheDriftOfTheFrameAcceleration) {
  // along the flow at constant v (qdd = 0): d/dt (J v) = Jdot v, and for the world-aligned
  // linear part also the second derivative of the frame origin's position
  const Model& model = tree_.model;
  Data data(model);
  Data probe(model);
  std::mt19937 rng(14);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
    const Eigen::VectorXd v = testing::randomVector(model.nv, rng, 2.0);
    forwardKinematics(model, data, q, v);
    const double eps = 1e-6;
    const Eigen::VectorXd qp = testing::flowConstantVelocity(model, q, v, eps);
    const Eigen::VectorXd qm = testing::flowConstantVelocity(model, q, v, -eps);
    for (int frame : frames_) {
      for (ReferenceFrame rf : {ReferenceFrame::LocalWorldAligned, ReferenceFrame::Local}) {
        forwardKinematics(model, probe, qp, v);
        const Vector6d Vp = frameVelocity(model, probe, frame, rf);
        forwardKinematics(model, probe, qm, v);
        const Vector6d Vm = frameVelocity(model, probe, frame, rf);
        const Vector6d fd = (Vp - Vm) / (2 * eps);
        const Vector6d jdv = frameJdotV(model, data, frame, rf);
        EXPECT_LT((jdv - fd).norm(), 1e-6 * (1.0 + fd.norm())) << model.frames[frame].name;
      }
      // position second difference, independent of the velocity code
      const double h = 1e-4;
      forwardKinematics(model, probe, testing::flowConstantVelocity(model, q, v, h));
      const Eigen::Vector3d p1 = framePlacement(model, probe, frame).translation();
      forwardKinematics(model, probe, testing::flowConstantVelocity(model, q, v, -h));
      const Eigen::Vector3d p_1 = framePlacement(model, probe, frame).translation();
      const Eigen::Vector3d p0 = framePlacement(model, data, frame).translation();
      const Eigen::Vector3d acc = (p1 - 2 * p0 + p_1) / (h * h);
      const Vector6d jdv = frameJdotV(model, data, frame, ReferenceFrame::LocalWorldAligned);
      EXPECT_LT((jdv.head<3>() - acc).norm(), 1e-4 * (1.0 + acc.norm())) << model.frames[frame].name;
    }
    // a point on the last body
    const Eigen::Vector3d p_B(0.04, -0.02, 0.09);
    const int body = data.nb - 1;
    const double h = 1e-4;
    forwardKinematics(model, probe, testing::flowConstantVelocity(model, q, v, h));
    const Eigen::Vector3d p1 = probe.X_WB[body] * p_B;
    forwardKinematics(model, probe, testing::flowConstantVelocity(model, q, v, -h));
    const Eigen::Vector3d p_1 = probe.X_WB[body] * p_B;
    const Eigen::Vector3d acc = (p1 - 2 * (data.X_WB[body] * p_B) + p_1) / (h * h);
    EXPECT_LT((pointJdotV(model, data, body, p_B) - acc).norm(), 1e-4 * (1.0 + acc.norm()));
  }
}

TEST_P(KinematicsTest, BadArgumentsThrow) {
  const Model& model = tree_.model;
  Data data(model);
  forwardKinematics(model, data, neutral(model));
  Eigen::MatrixXd J(6, model.nv);
  EXPECT_THROW(frameJacobian(model, data, -1, ReferenceFrame::Local, J), std::out_of_range);
  EXPECT_THROW(frameJacobian(model, data, static_cast<int>(model.frames.size()), ReferenceFrame::Local, J),
               std::out_of_range);
  Eigen::MatrixXd wrong(6, model.nv + 1);
  EXPECT_THROW(frameJacobian(model, data, 0, ReferenceFrame::Local, wrong), std::invalid_argument);
  EXPECT_THROW(forwardKinematics(model, data, Eigen::VectorXd::Zero(model.nq - 1)), std::invalid_argument);
  EXPECT_THROW(pointJacobian(model, data, data.nb, Eigen::Vector3d::Zero(), J), std::out_of_range);
}

INSTANTIATE_TEST_SUITE_P(Trees, KinematicsTest, ::testing::Values("arm", "generated", "humanoid"));

}  // namespace
}  // namespace pushsim::control
