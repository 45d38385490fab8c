// Per-foot contact estimation (contact_estimator.hpp) on scripted force profiles. Ticks are
// 1/1024 s and the swing runs from t = 1 s to t = 2 s, so the plan's times and the swing
// fractions are exact in binary and the tick at which a gate opens is not a rounding accident.
#include "control/walking/contact_estimator.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace pushsim::control {
namespace {

constexpr double kDt = 1.0 / 1024.0;  // [s]
constexpr double kLiftoff = 1.0;      // planned lift-off [s]
constexpr double kTouchdown = 2.0;    // planned touchdown [s]
constexpr double kLoaded = 400.0;     // a foot carrying weight [N]

double tickTime(int k) { return k * kDt; }
// the first tick at or after t
int tickAt(double t) { return static_cast<int>(std::ceil(t / kDt)); }

struct Logged {
  int k;  // tick that reported the event
  ContactEvent event;
};

struct Trace {
  std::vector<Logged> events;
  std::vector<bool> contact;  // the flag after each tick
  FootContactState last;

  int count(ContactEventKind kind) const {
    int n = 0;
    for (const Logged& l : events) n += l.event.kind == kind ? 1 : 0;
    return n;
  }
};

using Force = std::function<double(double t)>;
using Plan = std::function<FootPlan(double t)>;

// the plan of a walking controller: stance, then the swing from 0.9 s, when the double support
// starts unloading the foot
FootPlan walkingPlan(double t) {
  return t < 0.9 ? stancePlan() : swingPlan(kLiftoff, kTouchdown);
}

Trace run(const ContactEstimatorDef& def, double t_end, const Force& force,
          const Plan& plan = walkingPlan) {
  Trace trace;
  FootContactState s;
  for (int k = 0; tickTime(k) <= t_end; ++k) {
    const double t = tickTime(k);
    const FootContactStep step = nextFootContact(def, s, t, force(t), plan(t));
    s = step.state;
    trace.contact.push_back(s.in_contact);
    if (step.event.kind != ContactEventKind::None) trace.events.push_back({k, step.event});
  }
  trace.last = s;
  return trace;
}

// loaded until lift-off, off the ground until t_down, loaded again from there
Force swingForce(double t_down) {
  return [t_down](double t) { return t < kLiftoff || t >= t_down ? kLoaded : 0.0; };
}

std::string defError(const ContactEstimatorDef& def) {
  try {
    validateContactEstimatorDef(def);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ContactEstimator, DefaultsAreValidAndValidationNamesTheField) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  EXPECT_NO_THROW(validateContactEstimatorDef(d));
  EXPECT_EQ(d.touchdown_force, 60.0);
  EXPECT_EQ(d.liftoff_force, 20.0);
  EXPECT_EQ(d.debounce_ticks, 3);
  EXPECT_EQ(d.min_touchdown_fraction, 0.5);

  const auto expectNamed = [](const std::function<void(ContactEstimatorDef&)>& spoil,
                              const char* field) {
    ContactEstimatorDef bad = defaultContactEstimatorDef();
    spoil(bad);
    const std::string message = defError(bad);
    EXPECT_NE(message.find(std::string("ContactEstimatorDef.") + field), std::string::npos)
        << field << ": '" << message << "'";
  };
  expectNamed([](ContactEstimatorDef& b) { b.liftoff_force = -1.0; }, "liftoff_force");
  expectNamed([](ContactEstimatorDef& b) { b.liftoff_force = std::nan(""); }, "liftoff_force");
  expectNamed([](ContactEstimatorDef& b) { b.touchdown_force = 20.0; }, "touchdown_force");
  expectNamed([](ContactEstimatorDef& b) { b.touchdown_force = INFINITY; }, "touchdown_force");
  expectNamed([](ContactEstimatorDef& b) { b.debounce_ticks = 0; }, "debounce_ticks");
  expectNamed([](ContactEstimatorDef& b) { b.min_touchdown_fraction = -0.1; },
              "min_touchdown_fraction");
  expectNamed([](ContactEstimatorDef& b) { b.min_touchdown_fraction = 1.1; },
              "min_touchdown_fraction");
  expectNamed([](ContactEstimatorDef& b) { b.ontime_tolerance = -0.01; }, "ontime_tolerance");
  expectNamed([](ContactEstimatorDef& b) { b.missing_timeout = b.ontime_tolerance; },
              "missing_timeout");
}

TEST(ContactEstimator, OnTimeSwingReportsLiftoffThenTouchdownDatedAtTheirFirstTicks) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  const Trace tr = run(d, 3.0, swingForce(kTouchdown));
  ASSERT_EQ(tr.events.size(), 2u);

  // three ticks below 20 N: reported at the third, dated at the first
  const Logged& up = tr.events[0];
  EXPECT_EQ(up.event.kind, ContactEventKind::Liftoff);
  EXPECT_EQ(up.k, tickAt(kLiftoff) + 2);
  EXPECT_EQ(up.event.t, kLiftoff);
  EXPECT_EQ(up.event.offset, 0.0);
  EXPECT_TRUE(tr.contact[up.k - 1]);
  EXPECT_FALSE(tr.contact[up.k]);

  const Logged& down = tr.events[1];
  EXPECT_EQ(down.event.kind, ContactEventKind::Touchdown);
  EXPECT_EQ(down.event.timing, TouchdownTiming::OnTime);
  EXPECT_EQ(down.k, tickAt(kTouchdown) + 2);
  EXPECT_EQ(down.event.t, kTouchdown);
  EXPECT_EQ(down.event.offset, 0.0);
  EXPECT_FALSE(tr.contact[down.k - 1]);
  EXPECT_TRUE(tr.contact[down.k]);
  EXPECT_TRUE(tr.contact.back());
  EXPECT_EQ(tr.last.t_since, kTouchdown);
  EXPECT_EQ(tr.last.progress, SwingProgress::Landed);
}

// on time means within +-ontime_tolerance (20 ms) of the plan
TEST(ContactEstimator, TouchdownTimingAgainstTheTolerance) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  struct Case {
    double t_down;
    TouchdownTiming timing;
  };
  for (const Case& c : {Case{1.97, TouchdownTiming::Early}, Case{1.985, TouchdownTiming::OnTime},
                        Case{2.015, TouchdownTiming::OnTime}, Case{2.03, TouchdownTiming::Late}}) {
    const Trace tr = run(d, 3.0, swingForce(c.t_down));
    ASSERT_EQ(tr.events.size(), 2u) << c.t_down;
    const ContactEvent& e = tr.events[1].event;
    EXPECT_EQ(e.kind, ContactEventKind::Touchdown) << c.t_down;
    EXPECT_EQ(e.timing, c.timing) << c.t_down;
    EXPECT_EQ(e.t, tickTime(tickAt(c.t_down))) << c.t_down;
    EXPECT_NEAR(e.offset, c.t_down - kTouchdown, kDt) << c.t_down;
  }
}

// the force rises at 70 % of the swing: contact once debounced, long before the plan's time
TEST(ContactEstimator, EarlyTouchdownIsContactAtOnce) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  const double t_down = kLiftoff + 0.7 * (kTouchdown - kLiftoff);
  const Trace tr = run(d, 3.0, swingForce(t_down));
  ASSERT_EQ(tr.events.size(), 2u);
  const Logged& down = tr.events[1];
  EXPECT_EQ(down.event.kind, ContactEventKind::Touchdown);
  EXPECT_EQ(down.event.timing, TouchdownTiming::Early);
  EXPECT_EQ(down.k, tickAt(t_down) + 2);
  EXPECT_EQ(down.event.offset, tickTime(tickAt(t_down)) - kTouchdown);
  EXPECT_NEAR(down.event.offset, -0.3, kDt);
  for (std::size_t k = down.k; k < tr.contact.size(); ++k) ASSERT_TRUE(tr.contact[k]) << k;
  EXPECT_EQ(tr.count(ContactEventKind::MissingTouchdown), 0);
}

// nothing at the planned time: still in swing; Late once the force rises 0.1 s later
TEST(ContactEstimator, LateTouchdownStaysInSwingUntilTheForceSaysContact) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  const double t_down = kTouchdown + 0.1;
  const Trace tr = run(d, 3.0, swingForce(t_down));
  for (int k = tickAt(kTouchdown); k < tickAt(t_down) + 2; ++k) ASSERT_FALSE(tr.contact[k]) << k;
  ASSERT_EQ(tr.events.size(), 2u);
  const Logged& down = tr.events[1];
  EXPECT_EQ(down.event.kind, ContactEventKind::Touchdown);
  EXPECT_EQ(down.event.timing, TouchdownTiming::Late);
  EXPECT_EQ(down.k, tickAt(t_down) + 2);
  EXPECT_NEAR(down.event.offset, 0.1, kDt);
  EXPECT_TRUE(tr.contact[down.k]);
}

// reported once, at the first tick missing_timeout after the planned touchdown; a touchdown
// that comes after all is still reported, as Late
TEST(ContactEstimator, MissingTouchdownIsReportedOnceAtTheTimeout) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  const Trace never = run(d, 4.0, swingForce(INFINITY));
  ASSERT_EQ(never.events.size(), 2u);
  EXPECT_EQ(never.events[0].event.kind, ContactEventKind::Liftoff);
  const Logged& missing = never.events[1];
  EXPECT_EQ(missing.event.kind, ContactEventKind::MissingTouchdown);
  EXPECT_EQ(missing.k, tickAt(kTouchdown + d.missing_timeout));
  EXPECT_EQ(missing.event.t, tickTime(missing.k));
  EXPECT_GE(missing.event.offset, d.missing_timeout);
  EXPECT_LT(missing.event.offset, d.missing_timeout + kDt);
  EXPECT_FALSE(never.contact.back());
  EXPECT_TRUE(never.last.missing_reported);

  const Trace at_last = run(d, 4.0, swingForce(2.5));
  ASSERT_EQ(at_last.events.size(), 3u);
  EXPECT_EQ(at_last.events[1].event.kind, ContactEventKind::MissingTouchdown);
  EXPECT_EQ(at_last.events[2].event.kind, ContactEventKind::Touchdown);
  EXPECT_EQ(at_last.events[2].event.timing, TouchdownTiming::Late);
  EXPECT_EQ(at_last.events[2].event.offset, 0.5);
}

// a 200 N scuff at 10 % of the swing, 20 ticks long, is not a landing
TEST(ContactEstimator, LiftoffScuffEarlyInTheSwingIsIgnored) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  const Force scuffed = [](double t) {
    if (t >= 1.1 && t < 1.1 + 20 * kDt) return 200.0;
    return swingForce(kTouchdown)(t);
  };
  const Trace tr = run(d, 3.0, scuffed);
  ASSERT_EQ(tr.events.size(), 2u);
  EXPECT_EQ(tr.events[0].event.kind, ContactEventKind::Liftoff);
  EXPECT_EQ(tr.events[1].event.kind, ContactEventKind::Touchdown);
  EXPECT_EQ(tr.events[1].event.timing, TouchdownTiming::OnTime);
  for (int k = tickAt(1.1); k < tickAt(1.2); ++k) ASSERT_FALSE(tr.contact[k]) << k;
}

// a force that arrives before the gate counts from the gate: the touchdown is dated at exactly
// min_touchdown_fraction of the swing
TEST(ContactEstimator, TouchdownCountsFromTheEarliestAcceptedFraction) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  const Trace tr = run(d, 3.0, swingForce(1.45));
  ASSERT_EQ(tr.events.size(), 2u);
  const Logged& down = tr.events[1];
  EXPECT_EQ(down.event.kind, ContactEventKind::Touchdown);
  EXPECT_EQ(down.event.timing, TouchdownTiming::Early);
  EXPECT_EQ(down.event.t, 1.5);
  EXPECT_EQ(down.event.offset, -0.5);
  EXPECT_EQ(down.k, tickAt(1.5) + 2);
  EXPECT_FALSE(tr.contact[tickAt(1.5)]);
}

TEST(ContactEstimator, ForceBetweenTheThresholdsChangesNothing) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  // a stance foot at 40 N, or reading NaN, stays in contact
  for (double f : {40.0, 20.0, std::nan("")}) {
    const Trace stance =
        run(d, 2.0, [f](double) { return f; }, [](double) { return stancePlan(); });
    EXPECT_TRUE(stance.events.empty()) << f;
    EXPECT_TRUE(stance.last.in_contact) << f;
  }
  // a lifted foot hovering at 40 N (or exactly 60 N) in the second half of its swing stays off
  for (double f : {40.0, 60.0}) {
    const Force hover = [f](double t) { return t < kLiftoff ? kLoaded : t < 1.5 ? 0.0 : f; };
    const Trace swing = run(d, 3.0, hover);
    ASSERT_EQ(swing.events.size(), 2u) << f;
    EXPECT_EQ(swing.events[0].event.kind, ContactEventKind::Liftoff) << f;
    EXPECT_EQ(swing.events[1].event.kind, ContactEventKind::MissingTouchdown) << f;
    EXPECT_FALSE(swing.last.in_contact) << f;
  }
}

// runs shorter than debounce_ticks (3) are forgotten; the third tick in a row counts
TEST(ContactEstimator, ChatterShorterThanTheDebounceDoesNothing) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  const auto chatter = [](int below_ticks) {
    // a stance foot: from t = 1 s, below_ticks ticks at 5 N, then one tick at 400 N, repeated
    return [below_ticks](double t) {
      if (t < 1.0) return kLoaded;
      const int k = tickAt(t) - tickAt(1.0);
      return k % (below_ticks + 1) < below_ticks ? 5.0 : kLoaded;
    };
  };
  const Plan stance = [](double) { return stancePlan(); };
  EXPECT_TRUE(run(d, 2.0, chatter(1), stance).events.empty());
  EXPECT_TRUE(run(d, 2.0, chatter(2), stance).events.empty());
  const Trace three = run(d, 2.0, chatter(3), stance);
  ASSERT_FALSE(three.events.empty());
  EXPECT_EQ(three.events[0].event.kind, ContactEventKind::UnexpectedLiftoff);
  EXPECT_EQ(three.events[0].k, tickAt(1.0) + 2);

  // the same for a landing: two ticks at 400 N, one at 0 N, repeated, in the swing's second half
  const Force bouncing = [](double t) {
    if (t < kLiftoff) return kLoaded;
    if (t < 1.6) return 0.0;
    return (tickAt(t) - tickAt(1.6)) % 3 < 2 ? kLoaded : 0.0;
  };
  const Trace tr = run(d, 2.2, bouncing);
  ASSERT_EQ(tr.events.size(), 1u);
  EXPECT_EQ(tr.events[0].event.kind, ContactEventKind::Liftoff);
  EXPECT_FALSE(tr.last.in_contact);

  // with a debounce of one tick the first tick decides
  ContactEstimatorDef quick = d;
  quick.debounce_ticks = 1;
  const Trace q = run(quick, 3.0, swingForce(kTouchdown));
  ASSERT_EQ(q.events.size(), 2u);
  EXPECT_EQ(q.events[0].k, tickAt(kLiftoff));
  EXPECT_EQ(q.events[1].k, tickAt(kTouchdown));
}

// the plan has the foot on the ground and its force falls: contact lost against the plan;
// the foot coming back is an unplanned touchdown
TEST(ContactEstimator, StanceFootLosingItsForceIsAnUnexpectedLiftoff) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  const Force lost = [](double t) { return t >= 2.0 && t < 2.5 ? 5.0 : kLoaded; };
  const Trace tr = run(d, 3.0, lost, [](double) { return stancePlan(); });
  ASSERT_EQ(tr.events.size(), 2u);
  const ContactEvent& off = tr.events[0].event;
  EXPECT_EQ(off.kind, ContactEventKind::UnexpectedLiftoff);
  EXPECT_EQ(tr.events[0].k, tickAt(2.0) + 2);
  EXPECT_EQ(off.t, 2.0);
  EXPECT_TRUE(std::isnan(off.offset));
  EXPECT_FALSE(tr.contact[tickAt(2.0) + 2]);
  const ContactEvent& back = tr.events[1].event;
  EXPECT_EQ(back.kind, ContactEventKind::Touchdown);
  EXPECT_EQ(back.timing, TouchdownTiming::Unplanned);
  EXPECT_EQ(back.t, 2.5);
  EXPECT_TRUE(std::isnan(back.offset));
  EXPECT_TRUE(tr.last.in_contact);
}

// the same force under an unloaded plan (a landed foot before the weight comes to it): the
// flag follows the force, but losing contact is no event; the weight coming is a touchdown
TEST(ContactEstimator, AnUnloadedFootLosingItsForceIsNoEvent) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  const Force lost = [](double t) { return t >= 2.0 && t < 2.5 ? 5.0 : kLoaded; };
  const Trace tr = run(d, 3.0, lost, [](double t) { return t < 2.5 ? unloadedPlan() : stancePlan(); });
  EXPECT_FALSE(tr.contact[tickAt(2.0) + 2]);
  EXPECT_EQ(tr.count(ContactEventKind::UnexpectedLiftoff), 0);
  ASSERT_EQ(tr.count(ContactEventKind::Touchdown), 1);
  EXPECT_EQ(tr.events.back().event.timing, TouchdownTiming::Unplanned);
  EXPECT_TRUE(tr.last.in_contact);
}

// the swing's plan starts when the double support starts unloading the foot: an early lift-off
// is a Liftoff with a negative offset; the same force under a stance plan is unexpected
TEST(ContactEstimator, LiftoffBeforeThePlannedTimeDependsOnWhatThePlanSays) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  const Force early = [](double t) { return t < 0.95 || t >= kTouchdown ? kLoaded : 0.0; };
  const Trace in_swing = run(d, 3.0, early);
  ASSERT_EQ(in_swing.events.size(), 2u);
  EXPECT_EQ(in_swing.events[0].event.kind, ContactEventKind::Liftoff);
  EXPECT_NEAR(in_swing.events[0].event.offset, -0.05, kDt);
  EXPECT_EQ(in_swing.events[1].event.timing, TouchdownTiming::OnTime);

  const Plan late_plan = [](double t) {
    return t < kLiftoff ? stancePlan() : swingPlan(kLiftoff, kTouchdown);
  };
  const Trace in_stance = run(d, 3.0, early, late_plan);
  ASSERT_EQ(in_stance.events.size(), 2u);
  EXPECT_EQ(in_stance.events[0].event.kind, ContactEventKind::UnexpectedLiftoff);
  // the swing then found the foot already off: its touchdown is still timed
  EXPECT_EQ(in_stance.events[1].event.kind, ContactEventKind::Touchdown);
  EXPECT_EQ(in_stance.events[1].event.timing, TouchdownTiming::OnTime);
}

// after the swing's touchdown, with the plan still in swing, a bounce is a lost contact, not a
// second lift-off, and the foot coming back is not a second timed touchdown
TEST(ContactEstimator, BounceAfterTouchdownIsNotASecondSwing) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  const Force bounce = [](double t) {
    if (t >= 2.05 && t < 2.06) return 0.0;
    return swingForce(kTouchdown)(t);
  };
  const Trace tr = run(d, 3.0, bounce);
  ASSERT_EQ(tr.events.size(), 4u);
  EXPECT_EQ(tr.events[0].event.kind, ContactEventKind::Liftoff);
  EXPECT_EQ(tr.events[1].event.timing, TouchdownTiming::OnTime);
  EXPECT_EQ(tr.events[2].event.kind, ContactEventKind::UnexpectedLiftoff);
  EXPECT_EQ(tr.events[3].event.kind, ContactEventKind::Touchdown);
  EXPECT_EQ(tr.events[3].event.timing, TouchdownTiming::Unplanned);
  EXPECT_EQ(tr.count(ContactEventKind::Liftoff), 1);
  EXPECT_EQ(tr.count(ContactEventKind::MissingTouchdown), 0);
}

// replanning moves the touchdown of the swing under way: offsets follow the latest plan, and
// the swing is not restarted (one lift-off)
TEST(ContactEstimator, ReplannedTouchdownKeepsTheSwing) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  const Plan replanned = [](double t) {
    if (t < 0.9) return stancePlan();
    return swingPlan(kLiftoff, t < 1.5 ? kTouchdown : 2.25);
  };
  const Trace tr = run(d, 3.0, swingForce(2.25), replanned);
  ASSERT_EQ(tr.events.size(), 2u);
  EXPECT_EQ(tr.events[0].event.kind, ContactEventKind::Liftoff);
  EXPECT_EQ(tr.events[1].event.timing, TouchdownTiming::OnTime);
  EXPECT_EQ(tr.events[1].event.offset, 0.0);
}

TEST(ContactEstimator, SwingFootThatNeverLeavesStaysInContactWithoutEvents) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  const Trace tr = run(d, 3.0, [](double) { return kLoaded; });
  EXPECT_TRUE(tr.events.empty());
  EXPECT_TRUE(tr.last.in_contact);
  EXPECT_EQ(tr.last.progress, SwingProgress::Loaded);
}

TEST(ContactEstimator, BadSwingPlanThrows) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  const FootContactState s;
  EXPECT_THROW(nextFootContact(d, s, 1.0, 0.0, swingPlan(2.0, 2.0)), std::invalid_argument);
  EXPECT_THROW(nextFootContact(d, s, 1.0, 0.0, swingPlan(2.0, 1.0)), std::invalid_argument);
  EXPECT_THROW(nextFootContact(d, s, 1.0, 0.0, swingPlan(std::nan(""), 1.0)),
               std::invalid_argument);
}

// both feet at once: a left stance foot and a right swing foot, each with its own events
TEST(ContactEstimator, UpdateContactsEstimatesBothFeet) {
  const ContactEstimatorDef d = defaultContactEstimatorDef();
  ContactEstimatorState state;
  const Force right = swingForce(kTouchdown);
  std::vector<ContactEvent> left_events, right_events;
  bool right_off_mid_swing = false, left_on_throughout = true;
  for (int k = 0; tickTime(k) <= 3.0; ++k) {
    const double t = tickTime(k);
    std::array<FootContactInput, 2> in;
    in[index(Side::Left)] = {kLoaded, stancePlan()};
    in[index(Side::Right)] = {right(t), walkingPlan(t)};
    const ContactEstimate e = updateContacts(d, state, t, in);
    EXPECT_EQ(e.inContact(Side::Left), state.foot[0].in_contact);
    EXPECT_EQ(e.inContact(Side::Right), state.foot[1].in_contact);
    left_on_throughout = left_on_throughout && e.inContact(Side::Left);
    if (k == tickAt(1.5)) right_off_mid_swing = !e.inContact(Side::Right);
    if (e.eventOf(Side::Left).kind != ContactEventKind::None) {
      left_events.push_back(e.eventOf(Side::Left));
    }
    if (e.eventOf(Side::Right).kind != ContactEventKind::None) {
      right_events.push_back(e.eventOf(Side::Right));
    }
  }
  EXPECT_TRUE(left_on_throughout);
  EXPECT_TRUE(right_off_mid_swing);
  EXPECT_TRUE(left_events.empty());
  ASSERT_EQ(right_events.size(), 2u);
  EXPECT_EQ(right_events[0].kind, ContactEventKind::Liftoff);
  EXPECT_EQ(right_events[1].kind, ContactEventKind::Touchdown);
}

TEST(ContactEstimator, KindsAreNamed) {
  EXPECT_STREQ(toString(ContactEventKind::None), "none");
  EXPECT_STREQ(toString(ContactEventKind::Liftoff), "lift-off");
  EXPECT_STREQ(toString(ContactEventKind::Touchdown), "touchdown");
  EXPECT_STREQ(toString(ContactEventKind::MissingTouchdown), "missing touchdown");
  EXPECT_STREQ(toString(ContactEventKind::UnexpectedLiftoff), "unexpected lift-off");
  EXPECT_STREQ(toString(TouchdownTiming::OnTime), "on time");
  EXPECT_STREQ(toString(TouchdownTiming::Early), "early");
  EXPECT_STREQ(toString(TouchdownTiming::Late), "late");
  EXPECT_STREQ(toString(TouchdownTiming::Unplanned), "unplanned");
}

}  // namespace
}  // namespace pushsim::control
