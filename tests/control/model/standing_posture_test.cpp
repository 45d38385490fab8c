// control::standingPosture alone (the solve behind `pushsim pose`): our humanoid from its
// zero configuration, by CoM height and by knee bend, each condition checked with forward
// kinematics; and what it refuses.
#include "control/model/standing_posture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "control/model/configuration.hpp"
#include "control/model/data.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

// every joint at 0 rad, the soles' midpoint at the origin
Eigen::VectorXd zeroStanding(const Model& model) {
  Eigen::VectorXd q = neutral(model);
  Data data(model);
  forwardKinematics(model, data, q);
  q.head<3>() -= 0.5 * (framePlacement(model, data, model.frameIndex("l_sole")).translation() +
                        framePlacement(model, data, model.frameIndex("r_sole")).translation());
  return q;
}

StandingPostureDef humanoidDef() {
  StandingPostureDef def;
  def.left_sole = "l_sole";
  def.right_sole = "r_sole";
  def.width = 0.22;
  return def;
}

void expectFlatAndCentred(const Model& model, const Eigen::VectorXd& q, double width) {
  Data data(model);
  forwardKinematics(model, data, q);
  const Eigen::Isometry3d L = framePlacement(model, data, model.frameIndex("l_sole"));
  const Eigen::Isometry3d R = framePlacement(model, data, model.frameIndex("r_sole"));
  EXPECT_LT((L.translation() - Eigen::Vector3d(0, 0.5 * width, 0)).norm(), 1e-9);
  EXPECT_LT((R.translation() - Eigen::Vector3d(0, -0.5 * width, 0)).norm(), 1e-9);
  EXPECT_LT((L.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  EXPECT_LT((R.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  const Eigen::Vector3d com = centerOfMass(model, data, q);
  EXPECT_LT(com.head<2>().norm(), 1e-9);
}

TEST(StandingPosture, OurHumanoidFromItsZeroConfigurationAtAChosenCoMHeight) {
  const Model model = parseUrdfFile(testing::humanoidUrdfPath());
  const Eigen::VectorXd q0 = zeroStanding(model);
  StandingPostureDef def = humanoidDef();
  def.com_height = 0.76;
  const StandingPostureResult r = standingPosture(model, q0, def);
  ASSERT_TRUE(r.converged) << r.residual;
  EXPECT_TRUE(r.outside_limits.empty());
  expectFlatAndCentred(model, r.q, 0.22);
  Data data(model);
  EXPECT_NEAR(centerOfMass(model, data, r.q).z(), 0.76, 1e-9);
  // the knees are the middle pitch joints; the seed's straight knees were bent
  ASSERT_EQ(r.knees.size(), 2u);
  EXPECT_EQ(model.joint_names[static_cast<std::size_t>(r.knees[0])], "l_knee");
  EXPECT_EQ(model.joint_names[static_cast<std::size_t>(r.knees[1])], "r_knee");
  EXPECT_GT(r.q[7 + r.knees[0]], 0.1);
  // the base keeps its orientation, and the joints off the legs their seed angles exactly
  EXPECT_LT((baseQuaternion(r.q).coeffs() - baseQuaternion(q0).coeffs()).norm(), 1e-9);
  for (const char* held : {"torso_fe", "l_shoulder_aa", "r_elbow"}) {
    EXPECT_EQ(r.q[7 + model.jointIndex(held)], q0[7 + model.jointIndex(held)]) << held;
  }
  // the legs mirror each other (the seed and the targets do): pitch joints equal, the roll
  // and rotation joints opposite
  for (const char* j : {"hip_fe", "knee", "ankle_fe"}) {
    EXPECT_NEAR(r.q[7 + model.jointIndex(std::string("l_") + j)], r.q[7 + model.jointIndex(std::string("r_") + j)], 1e-9) << j;
  }
  for (const char* j : {"hip_aa", "hip_rot", "ankle_rot", "ankle_aa"}) {
    EXPECT_NEAR(r.q[7 + model.jointIndex(std::string("l_") + j)], -r.q[7 + model.jointIndex(std::string("r_") + j)], 1e-9) << j;
  }
  // the seventh leg joint is redundant: the solve stays near the seed's 0 rad with it (the
  // nearest posture to the seed turns hip and ankle rotation by a few mrad, not more)
  EXPECT_LT(std::abs(r.q[7 + model.jointIndex("l_ankle_rot")]), 0.01);
  EXPECT_LT(std::abs(r.q[7 + model.jointIndex("l_hip_rot")]), 0.01);
}

TEST(StandingPosture, OurHumanoidByAKneeBend) {
  const Model model = parseUrdfFile(testing::humanoidUrdfPath());
  StandingPostureDef def = humanoidDef();
  def.by_knee_bend = true;
  def.knee_bend = 0.5;
  const StandingPostureResult r = standingPosture(model, zeroStanding(model), def);
  ASSERT_TRUE(r.converged) << r.residual;
  expectFlatAndCentred(model, r.q, 0.22);
  EXPECT_NEAR(r.q[7 + model.jointIndex("l_knee")], 0.5, 1e-9);
  EXPECT_NEAR(r.q[7 + model.jointIndex("r_knee")], 0.5, 1e-9);
  // more bend, lower CoM: the stand posture has 0.406 rad at 0.78 m
  Data data(model);
  const double z05 = centerOfMass(model, data, r.q).z();
  def.knee_bend = 0.7;
  const double z07 = centerOfMass(model, data, standingPosture(model, zeroStanding(model), def).q).z();
  EXPECT_GT(z05, z07 + 0.01);
}

TEST(StandingPosture, RefusesWhatItCannotSolve) {
  const Model model = parseUrdfFile(testing::humanoidUrdfPath());
  const Eigen::VectorXd q0 = zeroStanding(model);
  StandingPostureDef def = humanoidDef();
  def.com_height = 0.76;
  def.width = 0.0;
  EXPECT_THROW(standingPosture(model, q0, def), std::invalid_argument);
  def.width = 0.22;
  def.left_sole = "no_sole";
  EXPECT_THROW(standingPosture(model, q0, def), std::invalid_argument);
  def.left_sole = "l_sole";
  def.com_height = 3.0;  // beyond the legs' reach: no convergence, said so
  const StandingPostureResult far = standingPosture(model, q0, def);
  EXPECT_FALSE(far.converged);
  EXPECT_GT(far.residual, 1e-3);
  // the branched test arm has no leg with hip, knee and ankle pitch: no knee to bend
  const Model arm = parseUrdfString(testing::branchedArmUrdf());
  try {
    legKnee(arm, neutral(arm), "c1_foot");
    ADD_FAILURE() << "a knee was found";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the leg of 'c1_foot' has"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pushsim::control
