// The GUI's live view of the walking controller's decisions, read from its telemetry by name.
#include "app/gui/decision_status.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace pushsim::app {
namespace {

control::Telemetry telemetry(const std::vector<std::pair<std::string, double>>& signals) {
  control::Telemetry t;
  for (const auto& [name, v] : signals) t.values[t.add(name)] = v;
  return t;
}

TEST(DecisionStatus, NoneWithoutTheFootstepMpc) {
  EXPECT_FALSE(decisionStatus(telemetry({{"support", 0.0}, {"plan_delay", 0.0}})).has_value());
}

TEST(DecisionStatus, TheMpcAloneShowsItsSlack) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto d = decisionStatus(telemetry({{"mpc_status", 0}, {"mpc_slack", 0.012}, {"mpc_failures", 2},
                                           {"step_timing", nan}, {"retimed_steps", 0}}));
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(mpcDecisionText(*d), "MPC slack 12 mm, 2 failed solves");
  EXPECT_FALSE(d->step_timing);  // fixed timing: NaN and never retimed
  EXPECT_EQ(timingDecisionText(*d), "");
  EXPECT_FALSE(d->hand);
  EXPECT_EQ(handDecisionText(*d), "");
}

TEST(DecisionStatus, TheTimingAndTheHandAsTheyDecide) {
  const auto d = decisionStatus(telemetry({{"mpc_status", 0},
                                           {"mpc_slack", 0.0},
                                           {"mpc_failures", 0},
                                           {"step_timing", 0.5},
                                           {"retimed_steps", 2},
                                           {"hand_phase", 2},
                                           {"hand_contact", 3},
                                           {"hand_force", 35.2},
                                           {"hand_force_ref", 40.0},
                                           {"hand_contacts", 1},
                                           {"hand_slack_free", 2},
                                           {"hand_slack", 0.0125},
                                           {"hand_tip_rate", 0.62}}));
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(mpcDecisionText(*d), "MPC slack 0 mm");
  EXPECT_EQ(timingDecisionText(*d), "next swing 0.5 s (retimed 2x)");
  EXPECT_EQ(handDecisionText(*d), "hand contact, contact 3: slack 12.5 mm, N_D 2, trunk tip 0.62 1/s; wall 35.2 N of 40 N asked; 1 contact made");
  const auto idle = decisionStatus(telemetry({{"mpc_status", 0}, {"hand_phase", 0}, {"hand_contact", -1}}));
  ASSERT_TRUE(idle.has_value());
  EXPECT_EQ(handDecisionText(*idle), "hand idle: slack 0 mm, N_D 0, trunk tip 0 1/s; 0 contacts made");
  // a phase the GUI does not know is said so, not read out of range
  EXPECT_EQ(decisionStatus(telemetry({{"mpc_status", 0}, {"hand_phase", 7}}))->hand_phase, "unknown");
}

}  // namespace
}  // namespace pushsim::app
