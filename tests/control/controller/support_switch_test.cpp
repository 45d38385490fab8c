// The phase logic of one-foot push recovery (support_switch.hpp), on made-up inputs.
#include "control/controller/support_switch.hpp"

#include <gtest/gtest.h>

namespace pushsim::control {
namespace {

SupportSwitchDef def() {
  SupportSwitchDef d;
  d.lift_dcm = 0.10;
  d.lean[0] = 0.07;
  d.lean[1] = -0.07;
  d.rearm_margin = 0.05;
  d.hold_tolerance = 0.02;
  d.min_hold_time = 0.2;
  d.lower_time = 0.3;
  d.touchdown_force = 50.0;
  d.touchdown_timeout = 0.3;
  d.recenter_time = 1.0;
  return d;
}

TEST(SupportSwitch, LiftsTheFarFootWhenTheDcmLeavesTheBand) {
  const SupportSwitchDef d = def();
  const SupportSwitchState start;
  EXPECT_EQ(nextSupportPhase(d, start, 1.0, 0.099, 300, 300).phase, SupportPhase::Double);
  EXPECT_EQ(nextSupportPhase(d, start, 1.0, -0.099, 300, 300).phase, SupportPhase::Double);
  const SupportSwitchState left = nextSupportPhase(d, start, 1.2, 0.101, 600, 10);
  EXPECT_EQ(left.phase, SupportPhase::OneFoot);
  EXPECT_EQ(left.stance, Stance::Left);
  EXPECT_EQ(left.t_phase, 1.2);
  const SupportSwitchState right = nextSupportPhase(d, start, 1.3, -0.101, 10, 600);
  EXPECT_EQ(right.phase, SupportPhase::OneFoot);
  EXPECT_EQ(right.stance, Stance::Right);
  EXPECT_TRUE(onOneFoot(SupportPhase::OneFoot));
  EXPECT_TRUE(onOneFoot(SupportPhase::Lowering));
  EXPECT_FALSE(onOneFoot(SupportPhase::Recentering));
  EXPECT_FALSE(onOneFoot(SupportPhase::Double));
}

TEST(SupportSwitch, HoldsUntilTheDcmIsCaughtOverTheLeanThenLowers) {
  const SupportSwitchDef d = def();
  const SupportSwitchState right{SupportPhase::OneFoot, Stance::Right, 1.0};
  // caught (DCM at the right lean) but too early
  EXPECT_EQ(nextSupportPhase(d, right, 1.1, -0.07, 0, 600).phase, SupportPhase::OneFoot);
  // late enough but not caught: still out, or back across the middle
  EXPECT_EQ(nextSupportPhase(d, right, 1.5, -0.095, 0, 600).phase, SupportPhase::OneFoot);
  EXPECT_EQ(nextSupportPhase(d, right, 1.5, 0.07, 0, 600).phase, SupportPhase::OneFoot);
  const SupportSwitchState lowering = nextSupportPhase(d, right, 1.5, -0.085, 0, 600);
  EXPECT_EQ(lowering.phase, SupportPhase::Lowering);
  EXPECT_EQ(lowering.stance, Stance::Right);
  EXPECT_EQ(lowering.t_phase, 1.5);
}

TEST(SupportSwitch, TouchdownIsWhatTheFarFootsSensorFeels) {
  const SupportSwitchDef d = def();
  const SupportSwitchState lowering{SupportPhase::Lowering, Stance::Left, 2.0};
  // the stance foot's force does not count, nor the far foot's below the threshold
  EXPECT_EQ(nextSupportPhase(d, lowering, 2.1, 0.07, 600, 49).phase, SupportPhase::Lowering);
  EXPECT_EQ(nextSupportPhase(d, lowering, 2.1, 0.07, 49, 600).phase, SupportPhase::Recentering);
  // a foot that never feels the ground: double support after lower_time + touchdown_timeout
  EXPECT_EQ(nextSupportPhase(d, lowering, 2.59, 0.07, 600, 0).phase, SupportPhase::Lowering);
  EXPECT_EQ(nextSupportPhase(d, lowering, 2.6, 0.07, 600, 0).phase, SupportPhase::Recentering);
}

TEST(SupportSwitch, RecentersThenDoubleSupportUnlessPushedOutAgain) {
  const SupportSwitchDef d = def();
  const SupportSwitchState back{SupportPhase::Recentering, Stance::Left, 3.0};
  // the CoM starts over the lean (0.07): lift_dcm alone would re-lift at once, the re-arm
  // threshold is |lean| + rearm_margin = 0.12
  EXPECT_EQ(nextSupportPhase(d, back, 3.1, 0.11, 300, 300).phase, SupportPhase::Recentering);
  const SupportSwitchState again = nextSupportPhase(d, back, 3.1, 0.121, 600, 0);
  EXPECT_EQ(again.phase, SupportPhase::OneFoot);
  EXPECT_EQ(again.stance, Stance::Left);
  const SupportSwitchState other = nextSupportPhase(d, back, 3.1, -0.121, 0, 600);
  EXPECT_EQ(other.phase, SupportPhase::OneFoot);
  EXPECT_EQ(other.stance, Stance::Right);
  EXPECT_EQ(nextSupportPhase(d, back, 3.99, 0.0, 300, 300).phase, SupportPhase::Recentering);
  EXPECT_EQ(nextSupportPhase(d, back, 4.0, 0.0, 300, 300).phase, SupportPhase::Double);
  EXPECT_STREQ(toString(SupportPhase::Lowering), "lowering the foot");
}

}  // namespace
}  // namespace pushsim::control
