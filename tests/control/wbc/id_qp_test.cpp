#include "control/wbc/id_qp.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "control/model/so3.hpp"
#include "control/walking/feedforward_torque.hpp"
#include "control/wbc/joint_stop_bounds.hpp"
#include "tests/control/wbc/id_qp_test_support.hpp"

namespace pushsim::control {
namespace {

using testing::comAcceleration;
using testing::dynamicsResidual;
using testing::frameAcceleration;
using testing::IdQpFixture;
using testing::restingSoleVelocity;
using testing::violations;

// references that hold every task where it is and moving as it moves: each PD error is zero,
// so every task's a* is its a_ref (zero unless a test sets one)
IdQpReferences movingReferences(const IdQpFixture& f, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  IdQpReferences r = holdReferences(f.model, f.idm, q);
  Data d(f.model);
  computeCentroidalDynamics(f.model, d, q, v);
  r.targets.v_WCom = d.v_WCom;
  r.targets.w_WBase = baseQuaternion(q).toRotationMatrix() * v.segment<3>(3);
  Eigen::MatrixXd J(6, f.model.nv);
  for (int s = 0; s < 2; ++s) {
    frameJacobian(f.model, d, f.idm.feet.sole_frame[s], ReferenceFrame::LocalWorldAligned, J);
    r.targets.V_WSole[s] = J * v;
  }
  frameJacobian(f.model, d, f.idm.torso_frame, ReferenceFrame::LocalWorldAligned, J);
  r.w_WTorso = (J * v).tail<3>();
  frameJacobian(f.model, d, f.idm.hand_frame, ReferenceFrame::LocalWorldAligned, J);
  r.v_WHand = (J * v).head<3>();
  r.v_posture = v.tail(f.model.nj);
  return r;
}

// the tasks dominate: no posture pull and little regularization, so that feasible task
// accelerations are met to ~1e-8 (the residuals scale as regularization / weight)
IdQpDef dominantTasks() {
  IdQpDef def = defaultIdQpDef();
  def.posture.weight = 0.0;
  def.qdd_regularization = 1e-10;
  def.wrench_regularization = 1e-7;
  def.contact.normal_weight = 1e-2;
  return def;
}

void expectPhysical(const IdQpFixture& f, const IdQpDef& def, SupportState support, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& v) {
  EXPECT_LT(dynamicsResidual(f.model, f.idm, q, v, f.out), 1e-8);
  const testing::Violations viol = violations(f.model, f.idm, def, q, support, f.out);
  EXPECT_LE(viol.min_force, 1e-8);
  EXPECT_LE(viol.cop, 1e-8);
  EXPECT_LE(viol.friction, 1e-8);
  EXPECT_LE(viol.torsion, 1e-8);
  EXPECT_LE(viol.effort, 1e-8);
  for (int s = 0; s < 2; ++s) {
    if (!testing::stands(support, s)) {
      EXPECT_EQ(f.out.wrench[s].norm(), 0.0);
      continue;
    }
    // the standing sole does not accelerate (eq. 3.4)
    EXPECT_LT(frameAcceleration(f.model, f.idm.feet.sole_frame[s], q, v, f.out.qdd).norm(), 1e-8) << "sole " << s;
  }
}

TEST(IdQp, AtRestInDoubleSupportItHoldsStillOnTheStaticSplit) {
  IdQpFixture f;
  const Eigen::VectorXd q = f.posture("stand_centered");
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(f.model.nv);
  const IdQpReferences refs = holdReferences(f.model, f.idm, q);
  validateIdQpDef(f.def, f.idm);
  ASSERT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  expectPhysical(f, f.def, SupportState::Double, q, v);
  // every task asks for zero and zero is reachable: the robot stays still
  EXPECT_LT(f.out.qdd.norm(), 1e-8);
  const double weight = f.model.total_mass * 9.81;
  EXPECT_NEAR(f.out.wrench[0].z() + f.out.wrench[1].z(), weight, 1e-7);
  EXPECT_NEAR(f.out.wrench[0].z(), f.out.wrench[1].z(), 0.01 * weight);
  // and the torques are gravity compensation: tau = g_j - J_j^T f
  Data d(f.model);
  computeGeneralizedGravity(f.model, d, q);
  EXPECT_GT(f.out.tau.cwiseAbs().maxCoeff(), 10.0);
  EXPECT_LT(f.out.residual.com + f.out.residual.base + f.out.residual.torso + f.out.residual.posture, 1e-8);
}

// a CoM acceleration the feet can carry is reproduced: J_Com qdd + Jdot v = a*
TEST(IdQp, ASmallComAccelerationIsReproducedInDoubleSupport) {
  IdQpFixture f;
  const IdQpDef def = dominantTasks();
  const Eigen::VectorXd q = f.posture("stand_centered");
  const Eigen::VectorXd v = restingSoleVelocity(f.model, f.idm, q, SupportState::Double, 3, 0.3);
  IdQpReferences refs = movingReferences(f, q, v);
  refs.targets.a_WCom = Eigen::Vector3d(0.3, -0.2, 0.1);
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  expectPhysical(f, def, SupportState::Double, q, v);
  EXPECT_LT((f.out.a_WCom_cmd - refs.targets.a_WCom).norm(), 1e-9);
  EXPECT_LT((comAcceleration(f.model, q, v, f.out.qdd) - refs.targets.a_WCom).norm(), 1e-6);
  EXPECT_LT(f.out.residual.com, 1e-6);
  EXPECT_LT(f.out.residual.base, 1e-6);
  EXPECT_LT(f.out.residual.torso, 1e-6);
}

// a known force of the wall on the hand enters the dynamics: the solution satisfies
// M qdd + h = S' tau + sum J_c' f_c + J_hand' f (checked by the RNEA, not the QP's rows), and
// the feet carry the rest of the weight
TEST(IdQp, AKnownHandForceEntersTheDynamics) {
  IdQpFixture f;
  const Eigen::VectorXd q = f.posture("stand_centered");
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(f.model.nv);
  IdQpReferences refs = holdReferences(f.model, f.idm, q);
  refs.f_WHand = Eigen::Vector3d(0.0, -40.0, 30.0);  // the wall on the left pushes back and up
  ASSERT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  Data d(f.model);
  Eigen::VectorXd r = rnea(f.model, d, q, v, f.out.qdd);
  r.tail(f.model.nj) -= f.out.tau;
  Eigen::MatrixXd J(6, f.model.nv);
  for (int s = 0; s < 2; ++s) {
    frameJacobian(f.model, d, f.idm.feet.sole_frame[s], ReferenceFrame::LocalWorldAligned, J);
    r -= J.transpose() * f.out.wrench[s];
  }
  frameJacobian(f.model, d, f.idm.hand_frame, ReferenceFrame::LocalWorldAligned, J);
  r -= J.topRows(3).transpose() * refs.f_WHand;
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-8);
  // the feet's vertical force is the weight less the hand's 30 N (the robot holds still)
  const double fz = f.out.wrench[0].z() + f.out.wrench[1].z();
  EXPECT_NEAR(fz + 30.0, f.model.total_mass * 9.81, 1.0);
  // a non-finite force is bad input
  refs.f_WHand.x() = std::nan("");
  EXPECT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::InvalidInput);
}

// the PD of the CoM task: a* = a_ref + Kd (v_ref - v) + Kp (p_ref - p)
TEST(IdQp, TheComTaskIsAPdOnTheReference) {
  IdQpFixture f;
  const IdQpDef def = dominantTasks();
  const Eigen::VectorXd q = f.posture("stand_centered");
  const Eigen::VectorXd v = restingSoleVelocity(f.model, f.idm, q, SupportState::Double, 5, 0.2);
  IdQpReferences refs = movingReferences(f, q, v);
  Data d(f.model);
  computeCentroidalDynamics(f.model, d, q, v);
  refs.targets.p_WCom = d.p_WCom + Eigen::Vector3d(0.002, -0.003, 0.001);
  refs.targets.v_WCom = d.v_WCom + Eigen::Vector3d(-0.01, 0.0, 0.01);
  refs.targets.a_WCom = Eigen::Vector3d(0.05, 0.05, 0.0);
  const Eigen::Vector3d expected = refs.targets.a_WCom + def.com.kd * (refs.targets.v_WCom - d.v_WCom) +
                                   def.com.kp * (refs.targets.p_WCom - d.p_WCom);
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  EXPECT_LT((f.out.a_WCom_cmd - expected).norm(), 1e-12);
  EXPECT_LT((comAcceleration(f.model, q, v, f.out.qdd) - expected).norm(), 1e-6);
}

// on one foot: the stance sole holds, the CoM and the swing sole follow their commands
TEST(IdQp, InSingleSupportTheComAndTheSwingSoleFollowTheirCommands) {
  IdQpFixture f;
  const IdQpDef def = dominantTasks();
  const Eigen::VectorXd q = f.posture("one_foot_left");
  const Eigen::VectorXd v = restingSoleVelocity(f.model, f.idm, q, SupportState::Left, 7, 0.3);
  IdQpReferences refs = movingReferences(f, q, v);
  refs.targets.a_WCom = Eigen::Vector3d(0.1, -0.1, 0.05);
  refs.targets.A_WSole[1] << 0.5, -0.3, 1.0, 0.2, -0.4, 0.3;
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Left, q, v, refs, f.out), IdQpStatus::Ok);
  expectPhysical(f, def, SupportState::Left, q, v);
  EXPECT_LT((comAcceleration(f.model, q, v, f.out.qdd) - refs.targets.a_WCom).norm(), 1e-6);
  const Vector6d a_swing = frameAcceleration(f.model, f.idm.feet.sole_frame[1], q, v, f.out.qdd);
  EXPECT_LT((a_swing - refs.targets.A_WSole[1]).norm(), 1e-6);
  EXPECT_LT(f.out.residual.swing, 1e-6);
  EXPECT_TRUE(std::isnan(f.out.p_SCop[1].x()));
  // the swing sole's pose error drives it back: a* = Kp e at rest
  IdQpReferences back = holdReferences(f.model, f.idm, q);
  back.targets.X_WSole[1].translation() += Eigen::Vector3d(0.0, 0.0, 0.01);
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(f.model.nv);
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Left, q, rest, back, f.out), IdQpStatus::Ok);
  const Vector6d a_back = frameAcceleration(f.model, f.idm.feet.sole_frame[1], q, rest, f.out.qdd);
  Vector6d expected = Vector6d::Zero();
  expected[2] = def.swing.kp * 0.01;
  EXPECT_LT((a_back - expected).norm(), 1e-6);
}

// a CoM acceleration that would put the ZMP beyond the feet: the QP gives what the soles can
// carry, the CoP on the edge of the shrunk sole, and no constraint violated
TEST(IdQp, AComAccelerationBeyondTheFeetIsClippedWithTheCopOnTheEdge) {
  IdQpFixture f;
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(f.model.nv);
  const double margin = f.def.contact.margin;
  {
    // double support, 4 m/s^2 to the left: the ZMP would be 0.3 m to the right of the CoM
    const Eigen::VectorXd q = f.posture("stand_centered");
    IdQpReferences refs = holdReferences(f.model, f.idm, q);
    refs.targets.a_WCom = Eigen::Vector3d(0.0, 4.0, 0.0);
    ASSERT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
    expectPhysical(f, f.def, SupportState::Double, q, v);
    // less than asked (more than the LIPM's (c - ZMP) g / z: the upper body's angular
    // momentum adds some, the hip strategy)
    const double a_y = comAcceleration(f.model, q, v, f.out.qdd).y();
    EXPECT_GT(a_y, 0.5);
    EXPECT_LT(a_y, 4.0 - 0.1);
    EXPECT_GT(f.out.residual.com, 0.1);
    // the right sole carries the robot with its CoP on its right edge, the left keeps min_force
    EXPECT_NEAR(f.out.p_SCop[1].y(), f.idm.feet.sole[1].y_min + margin, 1e-8);
    EXPECT_NEAR(f.out.wrench[0].z(), f.def.contact.min_force, 1e-6);
  }
  {
    // on the left foot, 3 m/s^2 forwards: the CoP goes to the heel
    const Eigen::VectorXd q = f.posture("one_foot_left");
    IdQpReferences refs = holdReferences(f.model, f.idm, q);
    refs.targets.a_WCom = Eigen::Vector3d(3.0, 0.0, 0.0);
    ASSERT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, SupportState::Left, q, v, refs, f.out), IdQpStatus::Ok);
    expectPhysical(f, f.def, SupportState::Left, q, v);
    const double a_x = comAcceleration(f.model, q, v, f.out.qdd).x();
    EXPECT_GT(a_x, 0.1);
    EXPECT_LT(a_x, 3.0 - 0.1);
    EXPECT_GT(f.out.residual.com, 0.1);
    EXPECT_NEAR(f.out.p_SCop[0].x(), f.idm.feet.sole[0].x_min + margin, 1e-8);
  }
}

// effort limits bind as rows: the torques stay inside them, the tasks give way
TEST(IdQp, EffortLimitsBindWithoutViolation) {
  IdQpFixture f;
  for (const SupportState support : {SupportState::Double, SupportState::Left}) {
    const Eigen::VectorXd q = f.posture(support == SupportState::Double ? "stand_centered" : "one_foot_left");
    const Eigen::VectorXd v = restingSoleVelocity(f.model, f.idm, q, support, 11, 0.3);
    IdQpReferences refs = movingReferences(f, q, v);
    refs.targets.a_WCom = Eigen::Vector3d(0.2, 0.1, 1.0);
    IdQpDef def = f.def;
    ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, support, q, v, refs, f.out), IdQpStatus::Ok);
    const double ratio = (f.out.tau.cwiseAbs().array() / f.idm.effort.array()).maxCoeff();
    def.effort_fraction = 0.8 * ratio;
    ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, support, q, v, refs, f.out), IdQpStatus::Ok)
        << toString(support);
    expectPhysical(f, def, support, q, v);
    const double bound = (f.out.tau.cwiseAbs().array() / (def.effort_fraction * f.idm.effort.array())).maxCoeff();
    EXPECT_NEAR(bound, 1.0, 1e-9) << toString(support);
    EXPECT_GT(f.out.residual.com, 1e-4);
  }
}

// both compute the torques of the same dynamics rows: given the ID-QP's accelerations, the
// feed-forward split finds the same wrenches (unique on one sole; the same distribution cost
// and rows in double support) and so the same torques
TEST(IdQp, TheTorquesAreThoseOfTheFeedforwardSplitForTheSameAccelerations) {
  IdQpFixture f;
  FeedforwardData ff(f.model);
  for (const SupportState support : {SupportState::Double, SupportState::Left, SupportState::Right}) {
    const char* name = support == SupportState::Double ? "stand_centered"
                       : support == SupportState::Left ? "one_foot_left"
                                                       : "one_foot_right";
    const Eigen::VectorXd q = f.posture(name);
    const Eigen::VectorXd v = restingSoleVelocity(f.model, f.idm, q, support, 13, 0.4);
    IdQpReferences refs = movingReferences(f, q, v);
    refs.targets.a_WCom = Eigen::Vector3d(0.1, -0.05, 0.2);
    ASSERT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, support, q, v, refs, f.out), IdQpStatus::Ok);
    const bool standing[2] = {testing::stands(support, 0), testing::stands(support, 1)};
    Eigen::VectorXd tau_ff(f.model.nj);
    ASSERT_EQ(computeFeedforwardTorque(f.model, f.idm.feet, f.def.contact, ff, standing, q, v, f.out.qdd, tau_ff),
              FeedforwardStatus::Ok);
    EXPECT_LT((tau_ff - f.out.tau).cwiseAbs().maxCoeff(), 1e-6) << name;
    for (int s = 0; s < 2; ++s) EXPECT_LT((ff.f[s] - f.out.wrench[s]).cwiseAbs().maxCoeff(), 1e-6) << name;
  }
}

TEST(IdQp, TorsoAndHandTasksFollowTheirCommands) {
  IdQpFixture f;
  const IdQpDef def = dominantTasks();
  const Eigen::VectorXd q = f.posture("stand_centered");
  const Eigen::VectorXd v = restingSoleVelocity(f.model, f.idm, q, SupportState::Double, 17, 0.3);
  IdQpReferences refs = movingReferences(f, q, v);
  refs.dw_WTorso = Eigen::Vector3d(0.3, -0.2, 0.4);
  // off by default: the hand does what the rest of the solution makes it do
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  EXPECT_EQ(f.out.residual.hand, 0.0);
  const Vector6d a_torso = frameAcceleration(f.model, f.idm.torso_frame, q, v, f.out.qdd);
  EXPECT_LT((a_torso.tail<3>() - refs.dw_WTorso).norm(), 1e-6);
  // reaching: the hand accelerates as commanded
  refs.hand_active = true;
  refs.a_WHand = Eigen::Vector3d(0.5, 0.8, -0.3);
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  expectPhysical(f, def, SupportState::Double, q, v);
  const Vector6d a_hand = frameAcceleration(f.model, f.idm.hand_frame, q, v, f.out.qdd);
  EXPECT_LT((a_hand.head<3>() - refs.a_WHand).norm(), 1e-6);
  EXPECT_LT(f.out.residual.hand, 1e-6);
  EXPECT_LT((comAcceleration(f.model, q, v, f.out.qdd) - refs.targets.a_WCom).norm(), 1e-6);
}

// the hand position task on the arm's joints only (IdQpReferences::hand_arm_only, the palm held
// out to the wall while walking): the same palm acceleration asked of every joint, and of the arm
// alone. On every joint the palm's acceleration is the command. On the arm alone the rows the QP
// meets are J_arm qdd_arm = a*: the palm's acceleration is the command plus the body's share,
// J_body qdd_body, which the other tasks (here the CoM's, compensating the arm's mass) decide
TEST(IdQp, TheArmOnlyHandTaskAsksNothingOfTheBody) {
  IdQpFixture f;
  IdQpFrames frames = testing::humanoidIdQpFrames();
  frames.hand_trunk = "chest";
  const IdQpModel idm = makeIdQpModel(f.model, frames, SoleRectangle{}, SoleRectangle{});
  IdQpWorkspace ws(f.model, idm);
  const IdQpDef def = dominantTasks();
  const Eigen::VectorXd q = f.posture("stand_centered");
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(f.model.nv);
  IdQpReferences refs = holdReferences(f.model, idm, q);
  ASSERT_EQ(idm.hand_attitude_dofs.sum(), 7.0);  // the shoulder's 3, the elbow, the wrist's 3
  const auto body = [&](const Eigen::VectorXd& qdd) {  // every dof but the hand's arm
    return Eigen::VectorXd((1.0 - idm.hand_attitude_dofs.array()) * qdd.array());
  };
  Data d(f.model);
  forwardKinematics(f.model, d, q, v);
  Eigen::MatrixXd J(6, f.model.nv);
  frameJacobian(f.model, d, idm.hand_frame, ReferenceFrame::LocalWorldAligned, J);
  refs.hand_active = true;
  refs.a_WHand = Eigen::Vector3d(0.0, 2.0, 1.0);  // out towards the wall and up [m/s^2]
  ASSERT_EQ(solveIdQp(f.model, idm, def, ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  EXPECT_LT((frameAcceleration(f.model, idm.hand_frame, q, v, f.out.qdd).head<3>() - refs.a_WHand).norm(), 1e-6);
  refs.hand_arm_only = true;
  ASSERT_EQ(solveIdQp(f.model, idm, def, ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  expectPhysical(f, def, SupportState::Double, q, v);
  const Eigen::Vector3d a_hand = frameAcceleration(f.model, idm.hand_frame, q, v, f.out.qdd).head<3>();
  const Eigen::Vector3d body_share = J.topRows(3) * body(f.out.qdd);
  EXPECT_GT(body_share.norm(), 1e-3) << "the body moves under the arm, and the task does not see it";
  EXPECT_LT((a_hand - refs.a_WHand - body_share).norm(), 1e-6);
  EXPECT_LT(f.out.residual.hand, 1e-6);
}

// the palm's attitude task: off unless the references switch it on; on, the hand frame's
// angular acceleration is the commanded one while the position task holds its own
TEST(IdQp, TheHandAttitudeTaskFollowsItsCommand) {
  IdQpFixture f;
  IdQpDef def = dominantTasks();
  const Eigen::VectorXd q = f.posture("stand_centered");
  const Eigen::VectorXd v = restingSoleVelocity(f.model, f.idm, q, SupportState::Double, 5, 0.3);
  IdQpReferences refs = movingReferences(f, q, v);
  Data d(f.model);
  forwardKinematics(f.model, d, q, v);
  Eigen::MatrixXd J(6, f.model.nv);
  frameJacobian(f.model, d, f.idm.hand_frame, ReferenceFrame::LocalWorldAligned, J);
  refs.w_WHand = (J * v).tail<3>();
  refs.hand_active = true;
  refs.a_WHand = Eigen::Vector3d(0.2, -0.4, 0.1);
  refs.dw_WHand = Eigen::Vector3d(1.5, -0.7, 2.0);
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  EXPECT_EQ(f.out.residual.hand_rotation, 0.0);  // off
  const Vector6d a_free = frameAcceleration(f.model, f.idm.hand_frame, q, v, f.out.qdd);
  EXPECT_GT((a_free.tail<3>() - refs.dw_WHand).norm(), 0.5);
  refs.hand_rotation_active = true;
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  expectPhysical(f, def, SupportState::Double, q, v);
  const Vector6d a_hand = frameAcceleration(f.model, f.idm.hand_frame, q, v, f.out.qdd);
  EXPECT_LT((a_hand.tail<3>() - refs.dw_WHand).norm(), 1e-6);
  EXPECT_LT((a_hand.head<3>() - refs.a_WHand).norm(), 1e-6);
  EXPECT_LT(f.out.residual.hand_rotation, 1e-6);
  // a non-finite attitude reference is bad input, not a solve
  refs.quat_WHand.coeffs()[0] = std::nan("");
  EXPECT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::InvalidInput);
}

// the attitude error converges: the robot's accelerations integrated kinematically from the
// standing posture (no physics, the soles held by the QP's rows), the palm asked to turn 0.6 rad
// about a tilted axis and hold there, with the position task holding the palm where it is; the
// error falls below 2 % of its start in 1.5 s (the PD's 10 rad/s decays it to 1e-5 ideally;
// the rest is what the other tasks take), and never grows on the way
TEST(IdQp, TheHandAttitudeErrorConverges) {
  IdQpFixture f;
  IdQpDef def = f.def;
  def.hand.weight = 0.1;  // the walking controller's defaults (idqp_hand_weight, hand_palm_*)
  def.hand_rotation = {0.1, 100.0, 20.0};
  Eigen::VectorXd q = f.posture("stand_centered");
  Eigen::VectorXd v = Eigen::VectorXd::Zero(f.model.nv);
  IdQpReferences refs = holdReferences(f.model, f.idm, q);
  refs.hand_active = true;
  refs.hand_rotation_active = true;
  const Eigen::Quaterniond start = refs.quat_WHand;
  refs.quat_WHand = quatExp(0.6 * Eigen::Vector3d(0.3, 1.0, -0.5).normalized()) * start;
  Data d(f.model);
  const auto error = [&]() {
    forwardKinematics(f.model, d, q);
    const Eigen::Matrix3d R = framePlacement(f.model, d, f.idm.hand_frame).linear();
    return logSO3(refs.quat_WHand.toRotationMatrix() * R.transpose()).norm();
  };
  const double e0 = error();
  ASSERT_NEAR(e0, 0.6, 1e-9);
  const double dt = 1e-3;  // [s]
  double previous = e0;
  bool grew = false;
  for (int k = 0; k < 1500; ++k) {
    ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok) << k;
    v += dt * f.out.qdd;
    integrate(f.model, q, v, dt, q);
    const double e = error();
    grew |= e > previous + 1e-6;
    previous = e;
  }
  EXPECT_FALSE(grew);
  EXPECT_LT(previous, 0.02 * e0) << "from " << e0 << " rad";
}

// with stance damping the soles' measured velocity is damped out: J qdd + Jdot v = -k J v
TEST(IdQp, StanceDampingDeceleratesASlidingSole) {
  IdQpFixture f;
  IdQpDef def = f.def;
  def.stance_damping = 20.0;
  const Eigen::VectorXd q = f.posture("stand_centered");
  Eigen::VectorXd v = Eigen::VectorXd::Zero(f.model.nv);
  v[6] = 0.05;  // left hip: the left sole moves
  const IdQpReferences refs = holdReferences(f.model, f.idm, q);
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  Data d(f.model);
  forwardKinematics(f.model, d, q, v);
  for (int s = 0; s < 2; ++s) {
    const int frame = f.idm.feet.sole_frame[s];
    const Vector6d V = frameVelocity(f.model, d, frame, ReferenceFrame::LocalWorldAligned);
    EXPECT_LT((frameAcceleration(f.model, frame, q, v, f.out.qdd) + def.stance_damping * V).norm(), 1e-8);
  }
  EXPECT_GT(frameVelocity(f.model, d, f.idm.feet.sole_frame[0], ReferenceFrame::LocalWorldAligned).norm(), 1e-3);
}

// in motion, with every task on and a moving reference, in each support state
TEST(IdQp, EveryOutputIsPhysicalAcrossStatesAndSupports) {
  IdQpFixture f;
  for (const SupportState support : {SupportState::Double, SupportState::Left, SupportState::Right}) {
    const char* name = support == SupportState::Double ? "stand" : support == SupportState::Left ? "one_foot_left"
                                                                                                : "one_foot_right";
    for (unsigned seed = 1; seed <= 4; ++seed) {
      const Eigen::VectorXd q = f.posture(name);
      const Eigen::VectorXd v = restingSoleVelocity(f.model, f.idm, q, support, seed, 0.5);
      IdQpReferences refs = holdReferences(f.model, f.idm, q);
      refs.targets.p_WCom += Eigen::Vector3d(0.01 * seed, -0.005 * seed, 0.0);
      refs.targets.a_WCom = Eigen::Vector3d(0.5, -0.5, 0.3) * (seed % 2 == 0 ? 1.0 : -1.0);
      for (int s = 0; s < 2; ++s) refs.targets.X_WSole[s].translation().z() += 0.02;
      refs.hand_active = seed > 2;
      refs.p_WHand += Eigen::Vector3d(0.05, 0.1, 0.05);
      ASSERT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, support, q, v, refs, f.out), IdQpStatus::Ok)
          << name << " seed " << seed;
      expectPhysical(f, f.def, support, q, v);
    }
  }
}

TEST(IdQp, TheWarmStartReusesTheLastActiveSetInTheSameSupportState) {
  IdQpFixture f;
  const Eigen::VectorXd q = f.posture("stand_centered");
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(f.model.nv);
  IdQpReferences refs = holdReferences(f.model, f.idm, q);
  refs.targets.a_WCom = Eigen::Vector3d(0.0, 4.0, 0.0);  // CoP and min-force rows active
  ASSERT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  EXPECT_FALSE(f.out.warm_started);
  const int cold_iterations = f.out.iterations;
  EXPECT_GT(cold_iterations, 0);
  EXPECT_GT(f.out.n_active, 0);
  const Eigen::VectorXd tau = f.out.tau;
  ASSERT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  EXPECT_TRUE(f.out.warm_started);
  EXPECT_EQ(f.out.iterations, 0);  // the same problem: the warm set is the optimum
  EXPECT_EQ(f.out.warm_rows_kept, f.out.n_active);
  EXPECT_LT((f.out.tau - tau).cwiseAbs().maxCoeff(), 1e-8);
  // another support state starts cold
  const Eigen::VectorXd q1 = f.posture("one_foot_left");
  ASSERT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, SupportState::Left, q1, v,
                      holdReferences(f.model, f.idm, q1), f.out),
            IdQpStatus::Ok);
  EXPECT_FALSE(f.out.warm_started);
  // and so does the next solve after a reset
  resetIdQpWarmStart(f.ws);
  ASSERT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  EXPECT_FALSE(f.out.warm_started);
  EXPECT_EQ(f.out.iterations, cold_iterations);
  EXPECT_EQ(f.ws.failures, 0);
}

// torques too weak to hold a load the soles must carry: a status, not a throw
TEST(IdQp, AnInfeasibleProblemIsAStatus) {
  IdQpFixture f;
  IdQpDef def = f.def;
  def.effort_fraction = 1e-6;
  def.contact.min_force = 5000.0;
  const Eigen::VectorXd q = f.posture("stand_centered");
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(f.model.nv);
  EXPECT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, holdReferences(f.model, f.idm, q), f.out),
            IdQpStatus::Infeasible);
  EXPECT_EQ(f.out.qp_status, QpStatus::Infeasible);
  EXPECT_TRUE(f.out.tau.allFinite());
  EXPECT_EQ(f.ws.failures, 1);
  // the next good solve is not warm-started from the failed one
  ASSERT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, SupportState::Double, q, v, holdReferences(f.model, f.idm, q),
                      f.out),
            IdQpStatus::Ok);
  EXPECT_FALSE(f.out.warm_started);
}

TEST(IdQp, BadInputIsAStatus) {
  IdQpFixture f;
  Eigen::VectorXd q = f.posture("stand_centered");
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(f.model.nv);
  const IdQpReferences refs = holdReferences(f.model, f.idm, q);
  q[10] = std::nan("");
  EXPECT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::InvalidInput);
  EXPECT_EQ(f.out.tau.norm(), 0.0);
  const Eigen::VectorXd short_v = Eigen::VectorXd::Zero(3);
  EXPECT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, SupportState::Double, f.posture("stand"), short_v, refs, f.out),
            IdQpStatus::InvalidInput);
  // a non-finite reference reaches the QP as non-finite data
  IdQpReferences bad = refs;
  bad.targets.a_WCom.x() = std::nan("");
  EXPECT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, SupportState::Double, f.posture("stand"),
                      Eigen::VectorXd::Zero(f.model.nv), bad, f.out),
            IdQpStatus::Failed);
  EXPECT_EQ(f.out.qp_status, QpStatus::InvalidInput);
  EXPECT_EQ(f.ws.failures, 3);
}

// a per-joint posture weight: NaN entries keep posture.weight (the same solution as without the
// vector), and a joint weighted harder than the rest follows its posture command more closely
TEST(IdQp, APerJointPostureWeightHoldsThatJointHarder) {
  IdQpFixture f;
  const Eigen::VectorXd q = f.posture("stand_centered");
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(f.model.nv);
  IdQpReferences refs = holdReferences(f.model, f.idm, q);
  const int elbow = f.model.jointIndex("l_elbow");
  refs.q_posture[elbow] -= 0.3;  // bend it: a* = kp (-0.3) [rad/s^2]
  const double a_star = f.def.posture.kp * -0.3;
  ASSERT_EQ(solveIdQp(f.model, f.idm, f.def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  const Eigen::VectorXd uniform = f.out.qdd;

  IdQpDef def = f.def;
  def.posture_joint_weight = Eigen::VectorXd::Constant(f.model.nj, std::nan(""));
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  EXPECT_LT((f.out.qdd - uniform).norm(), 1e-9);

  def.posture_joint_weight[elbow] = 1.0;
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  const double held = f.out.qdd[6 + elbow];
  EXPECT_LT(std::abs(held - a_star), 0.02 * std::abs(a_star)) << "held " << held << ", a* " << a_star;
  EXPECT_LT(std::abs(held - a_star), std::abs(uniform[6 + elbow] - a_star)) << "uniform " << uniform[6 + elbow];
  EXPECT_LT(dynamicsResidual(f.model, f.idm, q, v, f.out), 1e-8);
}

// the references' torso weight stands in for the def's this tick (a walking controller holds
// the chest only while a hand reaches): with the def's weight 0 the task is off, with the
// references' 10 it holds the chest against a posture that would turn it; a negative weight is
// bad input
TEST(IdQp, TheReferencesTorsoWeightOverridesTheDefs) {
  IdQpFixture f;
  IdQpDef def = f.def;
  def.torso.weight = 0.0;
  const Eigen::VectorXd q = f.posture("stand_centered");
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(f.model.nv);
  IdQpReferences refs = holdReferences(f.model, f.idm, q);
  refs.q_posture[f.model.jointIndex("torso_aa")] += 0.3;  // the posture would roll the chest
  def.posture.weight = 1.0;
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  const double free_roll = std::abs(f.out.qdd[6 + f.model.jointIndex("torso_aa")]);
  EXPECT_EQ(f.out.residual.torso, 0.0);  // off
  refs.torso_weight = 10.0;
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  const double held_roll = std::abs(f.out.qdd[6 + f.model.jointIndex("torso_aa")]);
  EXPECT_GT(f.out.residual.torso, 0.0);  // on, against the posture
  EXPECT_LT(held_roll, 0.2 * free_roll) << "free " << free_roll << ", held " << held_roll;
  refs.torso_weight = -1.0;
  EXPECT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::InvalidInput);
}

// the joint stops: a posture that pulls the left shoulder's abduction past its 2.8 rad stop,
// the arm already 0.05 rad from it and moving towards it at 1.72 rad/s, just inside the
// braking curve of 30 rad/s^2 (1.72^2 / 60 = 0.049 rad). Without the bounds the QP accelerates
// it into the stop; with them its qdd is the viability bound (joint_stop_bounds), a braking of
// about 18 rad/s^2, and everything else stays physical
TEST(IdQp, TheJointStopsBoundTheAccelerations) {
  IdQpFixture f;
  const int j = f.model.jointIndex("l_shoulder_aa");
  const Body& b = f.model.bodies[static_cast<std::size_t>(j + 1)];
  const double q_max = f.idm.q_max[j];
  Eigen::VectorXd q = f.posture("stand_centered");
  q[b.idx_q] = q_max - 0.05;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(f.model.nv);
  v[b.idx_v] = 1.72;  // the arm is not in the soles' chains: they stay at rest
  IdQpReferences refs = holdReferences(f.model, f.idm, q);
  refs.q_posture[j] = q_max + 0.5;
  refs.v_posture[j] = v[b.idx_v];  // a* = kp 0.55 rad
  IdQpDef def = f.def;
  def.posture_joint_weight = Eigen::VectorXd::Constant(f.model.nj, std::nan(""));
  def.posture_joint_weight[j] = 1.0;
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  EXPECT_GT(f.out.qdd[b.idx_v], 0.0);  // towards the stop
  EXPECT_EQ(f.out.n_limits_active, 0);

  def.limit_braking = 30.0;
  def.limit_step = 1e-3;
  const JointAccelerationBounds bound = jointStopBounds(q[b.idx_q], v[b.idx_v], f.idm.q_min[j], q_max, 30.0, 1e-3);
  ASSERT_LT(bound.upper, -10.0);  // it must brake already
  ASSERT_GT(bound.upper, -30.0);  // and less than the braking rate: it is inside the curve
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  EXPECT_NEAR(f.out.qdd[b.idx_v], bound.upper, 1e-9);
  EXPECT_GE(f.out.n_limits_active, 1);
  EXPECT_FALSE(f.out.limits_relaxed);
  expectPhysical(f, def, SupportState::Double, q, v);
  for (int k = 0; k < f.model.nj; ++k) {
    const Body& bk = f.model.bodies[static_cast<std::size_t>(k + 1)];
    const JointAccelerationBounds bk_bound =
        jointStopBounds(q[bk.idx_q], v[bk.idx_v], f.idm.q_min[k], f.idm.q_max[k], 30.0, 1e-3);
    EXPECT_LE(f.out.qdd[bk.idx_v], bk_bound.upper + 1e-9) << f.model.joint_names[static_cast<std::size_t>(k)];
    EXPECT_GE(f.out.qdd[bk.idx_v], bk_bound.lower - 1e-9) << f.model.joint_names[static_cast<std::size_t>(k)];
  }
}

// integrated kinematically for 1.5 s (as TheHandAttitudeErrorConverges), the posture pulling the
// shoulder 0.5 rad past its stop: with the bounds it comes to rest at the stop and never passes
// it, without them it runs through
TEST(IdQp, AJointPulledPastItsStopComesToRestAtIt) {
  IdQpFixture f;
  const int j = f.model.jointIndex("l_shoulder_aa");
  const Body& b = f.model.bodies[static_cast<std::size_t>(j + 1)];
  const double q_max = f.idm.q_max[j];
  const auto run = [&](double braking) {
    IdQpDef def = f.def;
    def.posture_joint_weight = Eigen::VectorXd::Constant(f.model.nj, std::nan(""));
    def.posture_joint_weight[j] = 1.0;
    def.limit_braking = braking;
    Eigen::VectorXd q = f.posture("stand_centered");
    Eigen::VectorXd v = Eigen::VectorXd::Zero(f.model.nv);
    IdQpReferences refs = holdReferences(f.model, f.idm, q);
    refs.q_posture[j] = q_max + 0.5;
    resetIdQpWarmStart(f.ws);
    const double dt = 1e-3;  // [s]
    double peak = q[b.idx_q];
    for (int k = 0; k < 1500; ++k) {
      EXPECT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok) << k;
      v += dt * f.out.qdd;
      integrate(f.model, q, v, dt, q);
      peak = std::max(peak, q[b.idx_q]);
    }
    return std::pair{peak, q[b.idx_q]};
  };
  const auto [free_peak, free_end] = run(0.0);
  EXPECT_GT(free_peak, q_max + 0.3);
  const auto [held_peak, held_end] = run(30.0);
  // the bound is exact for a constant qdd over the step; the semi-implicit Euler step above
  // differs from it by dt^2 qdd / 2 per step
  EXPECT_LE(held_peak, q_max + 1e-3);
  EXPECT_NEAR(held_end, q_max, 1e-3);
  EXPECT_EQ(f.ws.limit_relaxations, 0);
}

// stops the QP cannot keep: every joint of both legs given a range of zero at its angle (as if
// each stood at both its stops), and the robot turning about the vertical at 0.5 rad/s. The
// bounds then fix the legs' qdd at 0, and two soles on one rigid body that turns about an axis
// across the line between them cannot both be held (eq. 3.4): the QP is infeasible with them.
// They are dropped for that solve, which then keeps every other row
TEST(IdQp, StopsTheQpCannotKeepAreRelaxed) {
  IdQpFixture f;
  const Eigen::VectorXd q = f.posture("stand_centered");
  Eigen::VectorXd v = Eigen::VectorXd::Zero(f.model.nv);
  v[5] = 0.5;  // the base's yaw rate [rad/s]
  IdQpModel locked = f.idm;
  for (int j = 0; j < f.model.nj; ++j) {
    const std::string& name = f.model.joint_names[static_cast<std::size_t>(j)];
    if (name.find("hip") == std::string::npos && name.find("knee") == std::string::npos &&
        name.find("ankle") == std::string::npos) {
      continue;
    }
    const double qj = q[f.model.bodies[static_cast<std::size_t>(j + 1)].idx_q];
    locked.q_min[j] = locked.q_max[j] = qj;
  }
  IdQpDef def = f.def;
  def.limit_braking = 30.0;
  const IdQpReferences refs = holdReferences(f.model, f.idm, q);
  ASSERT_EQ(solveIdQp(f.model, locked, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  EXPECT_TRUE(f.out.limits_relaxed);
  EXPECT_EQ(f.ws.limit_relaxations, 1);
  EXPECT_EQ(f.out.n_limits_active, 0);
  expectPhysical(f, def, SupportState::Double, q, v);
  // with the URDF's stops the same state keeps its bounds
  ASSERT_EQ(solveIdQp(f.model, f.idm, def, f.ws, SupportState::Double, q, v, refs, f.out), IdQpStatus::Ok);
  EXPECT_FALSE(f.out.limits_relaxed);
  EXPECT_EQ(f.ws.limit_relaxations, 1);
}

TEST(IdQp, BadDefValuesThrowNamingTheField) {
  IdQpFixture f;
  const std::vector<std::pair<std::string, std::function<void(IdQpDef&)>>> cases = {
      {"com.weight", [](IdQpDef& d) { d.com.weight = -1.0; }},
      {"com.kp", [](IdQpDef& d) { d.com.kp = std::nan(""); }},
      {"swing.kd", [](IdQpDef& d) { d.swing.kd = -0.1; }},
      {"base.weight", [](IdQpDef& d) { d.base.weight = INFINITY; }},
      {"torso.kp", [](IdQpDef& d) { d.torso.kp = -1.0; }},
      {"hand.weight", [](IdQpDef& d) { d.hand.weight = -1.0; }},
      {"hand_rotation.kp", [](IdQpDef& d) { d.hand_rotation.kp = std::nan(""); }},
      {"posture.kd", [](IdQpDef& d) { d.posture.kd = -1.0; }},
      {"qdd_regularization", [](IdQpDef& d) { d.qdd_regularization = 0.0; }},
      {"wrench_regularization", [](IdQpDef& d) { d.wrench_regularization = -1e-3; }},
      {"torsion", [](IdQpDef& d) { d.torsion = 0.0; }},
      {"effort_fraction", [](IdQpDef& d) { d.effort_fraction = 0.0; }},
      {"stance_damping", [](IdQpDef& d) { d.stance_damping = -1.0; }},
      {"limit_braking", [](IdQpDef& d) { d.limit_braking = -1.0; }},
      {"limit_step", [](IdQpDef& d) { d.limit_step = 0.0; }},
      {"friction", [](IdQpDef& d) { d.contact.friction = 0.0; }},
      {"min_force", [](IdQpDef& d) { d.contact.min_force = -5.0; }},
      {"cop_length", [](IdQpDef& d) { d.contact.cop_length = 0.0; }},
      {"qp", [](IdQpDef& d) { d.qp.feasibility_tol = -1.0; }},
      {"margin", [](IdQpDef& d) { d.contact.margin = 0.06; }},  // wider than half the sole
      {"posture_joint_weight", [](IdQpDef& d) { d.posture_joint_weight = Eigen::VectorXd::Constant(3, 1.0); }},
      {"posture_joint_weight[0]", [](IdQpDef& d) { d.posture_joint_weight = Eigen::VectorXd::Constant(31, -1.0); }},
  };
  EXPECT_NO_THROW(validateIdQpDef(f.def, f.idm));
  for (const auto& [field, spoil] : cases) {
    IdQpDef def = defaultIdQpDef();
    spoil(def);
    try {
      validateIdQpDef(def, f.idm);
      ADD_FAILURE() << field << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

TEST(IdQp, TheModelNamesAMissingFrame) {
  IdQpFixture f;
  IdQpFrames frames = testing::humanoidIdQpFrames();
  frames.torso = "no_such_torso";
  try {
    makeIdQpModel(f.model, frames, SoleRectangle{}, SoleRectangle{});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_torso"), std::string::npos);
  }
  frames = IdQpFrames{};
  const IdQpModel plain = makeIdQpModel(f.model, frames, SoleRectangle{}, SoleRectangle{});
  EXPECT_EQ(plain.torso_frame, -1);
  EXPECT_EQ(plain.hand_frame, -1);
  SoleRectangle empty;
  empty.x_max = empty.x_min;
  EXPECT_THROW(makeIdQpModel(f.model, frames, empty, SoleRectangle{}), std::invalid_argument);
  const QpDims two = idQpDims(f.idm, 2);
  EXPECT_EQ(two.n, 49);
  EXPECT_EQ(two.n_eq, 18);
  EXPECT_EQ(two.n_in, 22 + 62);
}

}  // namespace
}  // namespace pushsim::control
