#include "control/hand/hand_types.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace pushsim::control {
namespace {

std::string throwMessage(const HandDef& def) {
  try {
    validateHandDef(def);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(HandTypes, DefaultsAreValid) {
  EXPECT_NO_THROW(validateHandDef(defaultHandDef()));
  EXPECT_EQ(checkHandDef(defaultHandDef()), nullptr);
  EXPECT_EQ(checkComState(ComState{}), nullptr);
  EXPECT_EQ(checkContact(ContactCandidate{}), nullptr);
  EXPECT_EQ(checkSlackBox(SlackBox{}), nullptr);
}

TEST(HandTypes, ValidationNamesTheField) {
  HandDef d = defaultHandDef();
  d.mass = -1.0;
  EXPECT_NE(throwMessage(d).find("HandDef.mass"), std::string::npos);
  EXPECT_STREQ(checkHandDef(d), "HandDef.mass");
  d = defaultHandDef();
  d.kappa = 0.0;
  EXPECT_NE(throwMessage(d).find("HandDef.kappa"), std::string::npos);
  EXPECT_STREQ(checkHandDef(d), "HandDef.kappa");
  d = defaultHandDef();
  d.gravity = std::nan("");
  EXPECT_NE(throwMessage(d).find("HandDef.gravity"), std::string::npos);
  d = defaultHandDef();
  d.min_foot_load = d.mass * d.gravity;  // the hand would carry the whole robot
  EXPECT_NE(throwMessage(d).find("HandDef.min_foot_load"), std::string::npos);
  EXPECT_STREQ(checkHandDef(d), "HandDef.min_foot_load");
  d = defaultHandDef();
  d.slack_weight = -2.0;
  EXPECT_STREQ(checkHandDef(d), "HandDef.slack_weight");
}

TEST(HandTypes, BadContactsAndStatesAreNamed) {
  ContactCandidate c;
  c.p_WC.z() = 0.0;  // eq. 5.12 divides by p_z
  EXPECT_STREQ(checkContact(c), "ContactCandidate.p_WC");
  c = ContactCandidate{};
  c.R_CW(0, 0) = 2.0;  // not orthonormal
  EXPECT_STREQ(checkContact(c), "ContactCandidate.R_CW");
  c = ContactCandidate{};
  c.R_CW = -Eigen::Matrix3d::Identity();  // orthonormal but a reflection
  EXPECT_STREQ(checkContact(c), "ContactCandidate.R_CW");
  c = ContactCandidate{};
  c.mu = 0.0;
  EXPECT_STREQ(checkContact(c), "ContactCandidate.mu");
  c = ContactCandidate{};
  c.fn_max = std::nan("");
  EXPECT_STREQ(checkContact(c), "ContactCandidate.fn_max");

  ComState s;
  s.p_WCom.z() = -0.1;
  EXPECT_STREQ(checkComState(s), "ComState.p_WCom");
  s = ComState{};
  s.a_WCom_xy.x() = std::nan("");
  EXPECT_STREQ(checkComState(s), "ComState.a_WCom_xy");

  EXPECT_STREQ(checkHandInputs(defaultHandDef(), ComState{}, Eigen::Vector2d(std::nan(""), 0.0),
                               ContactCandidate{}),
               "dZ");
  SlackBox box;
  box.lo.x() = 0.1;  // lo > hi
  EXPECT_STREQ(checkSlackBox(box), "SlackBox");
}

TEST(HandTypes, StatusNames) {
  EXPECT_STREQ(toString(HandStatus::Optimal), "optimal");
  EXPECT_STREQ(toString(HandStatus::Infeasible), "infeasible");
  EXPECT_STREQ(toString(HandStatus::InvalidInput), "invalid input");
  EXPECT_STREQ(toString(HandStatus::SolverFailure), "solver failure");
}

}  // namespace
}  // namespace pushsim::control
