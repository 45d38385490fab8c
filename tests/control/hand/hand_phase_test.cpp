// The hand's phases around the MPC (control/hand/hand_phase): reach when the slack asks for
// it and a candidate is within reach, contact on the wall's force, give up after the reach
// time, let go after a calm spell, and the reach-time model's N_D.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "control/hand/hand_phase.hpp"

namespace pushsim::control {
namespace {

std::vector<HandCandidate> wall() {
  // three points: the left arm reaches the first two (0.30 and 0.25 m away), none the third
  return {{Eigen::Vector3d(0.0, 0.6, 1.0), 0, 0.30}, {Eigen::Vector3d(0.2, 0.6, 1.0), 0, 0.25},
          {Eigen::Vector3d(0.4, 0.6, 0.7), -1, 0.50}};
}

HandPhaseInput at(double t, double slack, const std::vector<HandCandidate>& c, double force = 0.0) {
  HandPhaseInput in;
  in.t = t;
  in.max_slack = slack;
  in.candidates = c;
  in.hand_force = force;
  return in;
}

TEST(HandPhase, ReachesForTheNearestCandidateWhenTheSlackAsks) {
  const HandPhaseDef def;
  HandPhaseState s;
  const std::vector<HandCandidate> c = wall();
  EXPECT_FALSE(stepHandPhase(def, s, at(0.0, 0.004, c)).reach);  // below the 5 mm threshold
  EXPECT_EQ(s.phase, HandPhase::Idle);
  const HandPhaseEvents ev = stepHandPhase(def, s, at(0.1, 0.02, c));
  EXPECT_TRUE(ev.reach);
  EXPECT_EQ(s.phase, HandPhase::Reaching);
  EXPECT_EQ(s.contact, 1);
  EXPECT_EQ(s.arm, 0);
  EXPECT_DOUBLE_EQ(s.t_reach, 0.25);  // 0.25 m at 1 m/s
}

TEST(HandPhase, APreferredCandidateOutOfReachIsNotTaken) {
  const HandPhaseDef def;
  HandPhaseState s;
  const std::vector<HandCandidate> c = wall();
  HandPhaseInput in = at(0.0, 0.02, c);
  in.preferred = 2;  // unreachable: the nearest reachable instead
  stepHandPhase(def, s, in);
  EXPECT_EQ(s.contact, 1);
  s = HandPhaseState{};
  in.preferred = 0;
  stepHandPhase(def, s, in);
  EXPECT_EQ(s.contact, 0);
}

TEST(HandPhase, WithNothingWithinReachItStaysIdle) {
  const HandPhaseDef def;
  HandPhaseState s;
  std::vector<HandCandidate> c = wall();
  for (HandCandidate& k : c) k.arm = -1;
  EXPECT_FALSE(stepHandPhase(def, s, at(0.0, 0.05, c)).reach);
  EXPECT_EQ(s.phase, HandPhase::Idle);
  EXPECT_EQ(s.contact, -1);
}

// the trunk tipping towards the wall (trunk_tip.hpp) needs the hand as a slack does: it sends
// the hand with no slack at all, and while it lasts the hand's calm spell does not begin
TEST(HandPhase, TippingSendsTheHandAndKeepsItOnTheWall) {
  const HandPhaseDef def;
  HandPhaseState s;
  const std::vector<HandCandidate> c = wall();
  EXPECT_FALSE(stepHandPhase(def, s, at(0.0, 0.0, c)).reach);
  HandPhaseInput tipping = at(0.1, 0.0, c);
  tipping.tipping = true;
  EXPECT_TRUE(stepHandPhase(def, s, tipping).reach);
  EXPECT_EQ(s.contact, 1);  // the nearest, as without a selection
  tipping.t = 0.2;
  tipping.hand_force = 30.0;
  EXPECT_TRUE(stepHandPhase(def, s, tipping).contact);
  // still tipping (or leaning) 1 s on: no calm, no release
  for (double t = 0.3; t < 1.35; t += 0.1) {
    tipping.t = t;
    EXPECT_FALSE(stepHandPhase(def, s, tipping).release) << t;
  }
  // upright again: the calm spell of release_after lets go
  EXPECT_FALSE(stepHandPhase(def, s, at(1.4, 0.0, c, 30.0)).release);
  EXPECT_TRUE(stepHandPhase(def, s, at(1.4 + def.release_after, 0.0, c, 30.0)).release);
}

TEST(HandPhase, ContactThenReleaseAfterACalmSpellThenBackToIdle) {
  const HandPhaseDef def;
  HandPhaseState s;
  const std::vector<HandCandidate> c = wall();
  stepHandPhase(def, s, at(0.0, 0.02, c));
  EXPECT_FALSE(stepHandPhase(def, s, at(0.1, 0.02, c, 4.9)).contact);  // below 5 N
  EXPECT_TRUE(stepHandPhase(def, s, at(0.2, 0.02, c, 30.0)).contact);
  EXPECT_EQ(s.phase, HandPhase::Contact);
  // calm from 0.3 s; slack again at 0.6 s restarts the spell; calm from 0.7 s, release at 1.2 s
  stepHandPhase(def, s, at(0.3, 0.001, c, 30.0));
  stepHandPhase(def, s, at(0.6, 0.01, c, 30.0));
  EXPECT_FALSE(stepHandPhase(def, s, at(0.7, 0.0, c, 30.0)).release);
  EXPECT_FALSE(stepHandPhase(def, s, at(1.1, 0.0, c, 30.0)).release);
  EXPECT_TRUE(stepHandPhase(def, s, at(1.2, 0.0, c, 30.0)).release);
  EXPECT_EQ(s.phase, HandPhase::Releasing);
  EXPECT_FALSE(stepHandPhase(def, s, at(1.7, 0.05, c)).idle);  // the arm still on its way back
  EXPECT_TRUE(stepHandPhase(def, s, at(1.8, 0.05, c)).idle);
  EXPECT_EQ(s.phase, HandPhase::Idle);
  EXPECT_EQ(s.contact, -1);
}

// in contact, a hand the wall no longer pushes on (the body moved away) lets go, slack or not
TEST(HandPhase, AHandOffTheWallLetsGo) {
  const HandPhaseDef def;  // contact lost after 0.2 s below 5 N
  HandPhaseState s;
  const std::vector<HandCandidate> c = wall();
  stepHandPhase(def, s, at(0.0, 0.02, c));
  ASSERT_TRUE(stepHandPhase(def, s, at(0.1, 0.02, c, 30.0)).contact);
  EXPECT_FALSE(stepHandPhase(def, s, at(0.2, 0.02, c, 1.0)).release);  // off since 0.2 s
  EXPECT_FALSE(stepHandPhase(def, s, at(0.3, 0.02, c, 20.0)).release);  // back on
  EXPECT_FALSE(stepHandPhase(def, s, at(0.4, 0.02, c, 0.0)).release);   // off since 0.4 s
  EXPECT_FALSE(stepHandPhase(def, s, at(0.5, 0.02, c, 0.0)).release);
  const HandPhaseEvents ev = stepHandPhase(def, s, at(0.6, 0.02, c, 0.0));
  EXPECT_TRUE(ev.release);
  EXPECT_TRUE(ev.lost);
  EXPECT_EQ(s.phase, HandPhase::Releasing);
}

// in contact, a held point the arm no longer reaches (the body walked past it) lets go at once,
// however much slack is asked and however hard the wall pushes
TEST(HandPhase, AHeldPointOutOfTheArmsReachLetsGo) {
  const HandPhaseDef def;
  HandPhaseState s;
  const std::vector<HandCandidate> c = wall();
  stepHandPhase(def, s, at(0.0, 0.02, c));
  ASSERT_TRUE(stepHandPhase(def, s, at(0.1, 0.02, c, 30.0)).contact);
  EXPECT_FALSE(stepHandPhase(def, s, at(0.2, 0.05, c, 40.0)).release);
  HandPhaseInput in = at(0.3, 0.05, c, 40.0);
  in.held_in_reach = false;
  const HandPhaseEvents ev = stepHandPhase(def, s, in);
  EXPECT_TRUE(ev.release);
  EXPECT_TRUE(ev.out_of_reach);
  EXPECT_FALSE(ev.lost);
  EXPECT_EQ(s.phase, HandPhase::Releasing);
  // only the contact reads it: a reach under way goes on
  HandPhaseState r;
  stepHandPhase(def, r, at(0.0, 0.02, c));
  in = at(0.1, 0.02, c);
  in.held_in_reach = false;
  EXPECT_FALSE(stepHandPhase(def, r, in).gave_up);
  EXPECT_EQ(r.phase, HandPhase::Reaching);
}

TEST(HandPhase, AReachThatFindsNoWallGivesUp) {
  const HandPhaseDef def;
  HandPhaseState s;
  const std::vector<HandCandidate> c = wall();
  stepHandPhase(def, s, at(1.0, 0.02, c));  // reach time 0.25 s, timeout 0.3 s after it
  EXPECT_FALSE(stepHandPhase(def, s, at(1.5, 0.02, c)).gave_up);
  EXPECT_TRUE(stepHandPhase(def, s, at(1.6, 0.02, c)).gave_up);
  EXPECT_EQ(s.phase, HandPhase::Releasing);
}

// the steps caught the push while the hand was on its way: it turns back
TEST(HandPhase, AReachNoLongerNeededTurnsBack) {
  HandPhaseDef def;
  def.reach_speed = 0.2;  // a slow reach: 1.5 s to the first point
  HandPhaseState s;
  const std::vector<HandCandidate> c = wall();
  stepHandPhase(def, s, at(0.0, 0.02, c));
  stepHandPhase(def, s, at(0.1, 0.0, c));  // calm from 0.1 s
  EXPECT_FALSE(stepHandPhase(def, s, at(0.5, 0.0, c)).gave_up);
  EXPECT_TRUE(stepHandPhase(def, s, at(0.6, 0.0, c)).gave_up);
  EXPECT_EQ(s.phase, HandPhase::Releasing);
}

TEST(HandPhase, TheSlackFreeSamplesAreTheReachTimeInPeriods) {
  const HandPhaseDef def;  // 1 m/s, at least 0.2 s
  const HandPhaseState idle;
  EXPECT_EQ(handSlackFreeSamples(def, idle, 0.05, 0.1, 16), 2);   // 0.2 s minimum
  EXPECT_EQ(handSlackFreeSamples(def, idle, 0.30, 0.1, 16), 3);   // exactly 3 periods
  EXPECT_EQ(handSlackFreeSamples(def, idle, 0.31, 0.1, 16), 4);
  EXPECT_EQ(handSlackFreeSamples(def, idle, 5.0, 0.1, 16), 16);   // clamped to the horizon
  HandPhaseState contact;
  contact.phase = HandPhase::Contact;
  EXPECT_EQ(handSlackFreeSamples(def, contact, 0.3, 0.1, 16), 0);
}

TEST(HandPhase, BadDefsNameTheirField) {
  HandPhaseDef def;
  def.reach_speed = 0.0;
  try {
    validateHandPhaseDef(def);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reach_speed"), std::string::npos);
  }
  def = HandPhaseDef{};
  def.release_after = -1.0;
  EXPECT_THROW(validateHandPhaseDef(def), std::invalid_argument);
  def = HandPhaseDef{};
  def.contact_lost_after = std::nan("");
  try {
    validateHandPhaseDef(def);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("contact_lost_after"), std::string::npos);
  }
  EXPECT_STREQ(toString(HandPhase::Contact), "contact");
}

}  // namespace
}  // namespace pushsim::control
