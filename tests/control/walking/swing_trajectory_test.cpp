// The swing sole's reference (swing_trajectory.hpp): boundary conditions, the apex, the claimed
// continuity, derivatives against finite differences, the short-way yaw and the overrun.
#include "control/walking/swing_trajectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace pushsim::control {
namespace {

SolePose2 pose(double x, double y, double yaw) {
  SolePose2 p;
  p.p_W = {x, y};
  p.yaw = yaw;
  return p;
}

const SolePose2 kFrom = pose(0.10, 0.20, 0.3);
const SolePose2 kTo = pose(0.45, 0.12, -0.2);
constexpr double kT = 0.8;  // [s]

// quintic smoothstep, written out independently of the implementation
double S(double u) { return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u); }

std::string swingDefError(const SwingDef& def) {
  try {
    validateSwingDef(def);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SwingTrajectory, DefaultsAreValidAndValidationNamesTheField) {
  const SwingDef d = defaultSwingDef();
  EXPECT_NO_THROW(validateSwingDef(d));
  EXPECT_EQ(d.lift_height, 0.05);
  EXPECT_EQ(d.touchdown_velocity, 0.1);
  EXPECT_EQ(d.max_depth, 0.03);

  const auto expectNamed = [](const std::function<void(SwingDef&)>& spoil, const char* field) {
    SwingDef bad = defaultSwingDef();
    spoil(bad);
    EXPECT_NE(swingDefError(bad).find(std::string("SwingDef.") + field), std::string::npos)
        << field << ": " << swingDefError(bad);
  };
  expectNamed([](SwingDef& b) { b.lift_height = 0.0; }, "lift_height");
  expectNamed([](SwingDef& b) { b.lift_height = std::nan(""); }, "lift_height");
  expectNamed([](SwingDef& b) { b.touchdown_velocity = -0.1; }, "touchdown_velocity");
  expectNamed([](SwingDef& b) { b.touchdown_velocity = INFINITY; }, "touchdown_velocity");
  expectNamed([](SwingDef& b) { b.horizontal_begin = -0.1; }, "horizontal_begin");
  expectNamed([](SwingDef& b) { b.horizontal_begin = 1.0; }, "horizontal_begin");
  expectNamed([](SwingDef& b) { b.horizontal_end = b.horizontal_begin; }, "horizontal_end");
  expectNamed([](SwingDef& b) { b.horizontal_end = 1.01; }, "horizontal_end");
  expectNamed([](SwingDef& b) { b.max_depth = -0.01; }, "max_depth");

  EXPECT_THROW(swingReference(d, kFrom, kTo, 0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(swingReference(d, kFrom, kTo, -1.0, 0.1), std::invalid_argument);
  EXPECT_THROW(swingTiming(d, std::nan("")), std::invalid_argument);
}

TEST(SwingTrajectory, StartsAtRestOnTheLiftoffPoseAndLandsOnTheTargetWithTheTouchdownVelocity) {
  const SwingDef d = defaultSwingDef();
  const SwingReference r0 = swingReference(d, kFrom, kTo, kT, 0.0);
  EXPECT_EQ(r0.p_W, Eigen::Vector3d(0.10, 0.20, 0.0));
  EXPECT_EQ(r0.v_W, Eigen::Vector3d::Zero());
  EXPECT_EQ(r0.a_W, Eigen::Vector3d::Zero());
  EXPECT_EQ(r0.yaw, 0.3);
  EXPECT_EQ(r0.yaw_rate, 0.0);
  EXPECT_EQ(r0.yaw_acc, 0.0);
  EXPECT_EQ(r0.stage, SwingStage::Rise);

  // before lift-off: the lift-off pose at rest
  const SwingReference before = swingReference(d, kFrom, kTo, kT, -0.2);
  EXPECT_EQ(before.p_W, r0.p_W);
  EXPECT_EQ(before.v_W, Eigen::Vector3d::Zero());
  EXPECT_EQ(before.a_W, Eigen::Vector3d::Zero());

  const SwingReference rT = swingReference(d, kFrom, kTo, kT, kT);
  EXPECT_EQ(rT.p_W.head<2>(), kTo.p_W);  // bit for bit: the horizontal motion ended at 0.85 T
  EXPECT_NEAR(rT.p_W.z(), 0.0, 1e-15);
  EXPECT_EQ(rT.v_W.head<2>(), Eigen::Vector2d::Zero());
  EXPECT_NEAR(rT.v_W.z(), -0.1, 1e-12);
  EXPECT_NEAR(rT.a_W.z(), 0.0, 1e-12);
  EXPECT_EQ(rT.yaw, -0.2);
  EXPECT_EQ(rT.yaw_rate, 0.0);

  // the same from just before T, on the descent polynomial
  const SwingReference rTm = swingReference(d, kFrom, kTo, kT, kT - 1e-12);
  EXPECT_EQ(rTm.stage, SwingStage::Descent);
  EXPECT_NEAR(rTm.p_W.z(), 0.0, 1e-12);
  EXPECT_NEAR(rTm.v_W.z(), -0.1, 1e-9);
  EXPECT_NEAR(rTm.a_W.z(), 0.0, 1e-9);

  // the pose helpers agree with the fields
  const SwingReference mid = swingReference(d, kFrom, kTo, kT, 0.5);
  EXPECT_TRUE(mid.isometry().translation().isApprox(mid.p_W));
  EXPECT_TRUE(mid.R_W().isApprox(
      Eigen::AngleAxisd(mid.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
  EXPECT_EQ(mid.w_W(), Eigen::Vector3d(0.0, 0.0, mid.yaw_rate));
  EXPECT_EQ(mid.dw_W(), Eigen::Vector3d(0.0, 0.0, mid.yaw_acc));
}

TEST(SwingTrajectory, HeightFollowsTheClosedFormAndPeaksAtTheLiftHeight) {
  const SwingDef d = defaultSwingDef();
  const SwingTiming timing = swingTiming(d, kT);
  // T / 2 = 0.4 s < 2.5 h / v = 1.25 s: a symmetric timing
  EXPECT_DOUBLE_EQ(timing.t_apex, 0.4);
  EXPECT_DOUBLE_EQ(timing.t_horizontal_begin, 0.12);
  EXPECT_DOUBLE_EQ(timing.t_horizontal_end, 0.68);
  EXPECT_DOUBLE_EQ(timing.t_stop, 1.1);

  // rise: z = h S(t / t_apex); descent: z = h (1 - S(u) + w u^3 (1 - u)(4 - 3u)), w = v t_d / h
  const double h = 0.05, w = 0.1 * 0.4 / 0.05;
  for (double t : {0.05, 0.12, 0.3, 0.4, 0.55, 0.68, 0.79}) {
    double z = 0.0;
    if (t < 0.4) {
      z = h * S(t / 0.4);
    } else {
      const double u = (t - 0.4) / 0.4;
      z = h * (1.0 - S(u) + w * u * u * u * (1.0 - u) * (4.0 - 3.0 * u));
    }
    EXPECT_NEAR(swingReference(d, kFrom, kTo, kT, t).p_W.z(), z, 1e-15) << "t = " << t;
  }
  // the numbers in SwingDef's comment: 8 mm up when the foot starts moving forward, 16 mm
  // up when it stops
  EXPECT_NEAR(swingReference(d, kFrom, kTo, kT, 0.12).p_W.z(), 0.00815, 1e-5);
  EXPECT_NEAR(swingReference(d, kFrom, kTo, kT, 0.68).p_W.z(), 0.01597, 1e-5);

  const SwingReference apex = swingReference(d, kFrom, kTo, kT, timing.t_apex);
  EXPECT_DOUBLE_EQ(apex.p_W.z(), h);
  EXPECT_EQ(apex.v_W.z(), 0.0);
  EXPECT_EQ(apex.stage, SwingStage::Descent);
}

// the highest point is the apex, and the foot is above the ground until T, for short, critical
// (w = 2.5 at T = 2.5 s) and long swings; long ones rise more slowly
TEST(SwingTrajectory, NeverAboveTheApexNorBelowTheGroundBeforeTouchdown) {
  const SwingDef d = defaultSwingDef();
  for (double T : {0.3, 0.8, 1.5, 2.5, 4.0}) {
    const SwingTiming timing = swingTiming(d, T);
    EXPECT_NEAR(T - timing.t_apex, std::min(0.5 * T, 1.25), 1e-12) << "T = " << T;
    const int n = 20000;
    double z_max = -1.0;
    for (int k = 1; k < n; ++k) {
      const double t = T * k / n;
      const SwingReference r = swingReference(d, kFrom, kTo, T, t);
      ASSERT_GT(r.p_W.z(), 0.0) << "T = " << T << ", t = " << t;
      ASSERT_LE(r.p_W.z(), d.lift_height * (1.0 + 1e-15)) << "T = " << T << ", t = " << t;
      // rising, then descending: the sign of the vertical velocity follows the apex (to
      // rounding: at w = 2.5 the descent starts with -30 u^2 + 2.5 * 12 u^2 = 0)
      if (t < timing.t_apex) {
        ASSERT_GE(r.v_W.z(), -1e-15) << "T = " << T << ", t = " << t;
      } else if (t > timing.t_apex) {
        ASSERT_LE(r.v_W.z(), 1e-15) << "T = " << T << ", t = " << t;
      }
      z_max = std::max(z_max, r.p_W.z());
    }
    EXPECT_NEAR(z_max, d.lift_height, 1e-9) << "T = " << T;
    EXPECT_NEAR(swingReference(d, kFrom, kTo, T, T).v_W.z(), -0.1, 1e-12) << "T = " << T;
  }
}

// continuous position, velocity and acceleration across every piece boundary up to the stop;
// at t_stop the velocity steps from -v to 0 and nothing else jumps
TEST(SwingTrajectory, ContinuousUpToTheStopWhereOnlyTheVelocityJumps) {
  const SwingDef d = defaultSwingDef();
  for (double T : {0.8, 4.0}) {
    const SwingTiming timing = swingTiming(d, T);
    const double eps = 1e-9;  // [s]; jumps below ~eps * (jerk ~ 50 m/s^3) are continuity
    for (double tb : {0.0, timing.t_horizontal_begin, timing.t_apex, timing.t_horizontal_end, T}) {
      const SwingReference a = swingReference(d, kFrom, kTo, T, tb - eps);
      const SwingReference b = swingReference(d, kFrom, kTo, T, tb + eps);
      EXPECT_LT((a.p_W - b.p_W).norm(), 1e-8) << "T = " << T << ", boundary " << tb;
      EXPECT_LT((a.v_W - b.v_W).norm(), 1e-7) << "T = " << T << ", boundary " << tb;
      EXPECT_LT((a.a_W - b.a_W).norm(), 1e-6) << "T = " << T << ", boundary " << tb;
      EXPECT_LT(std::abs(wrapAngle(a.yaw - b.yaw)), 1e-8) << "T = " << T << ", boundary " << tb;
      EXPECT_LT(std::abs(a.yaw_rate - b.yaw_rate), 1e-7) << "T = " << T << ", boundary " << tb;
      EXPECT_LT(std::abs(a.yaw_acc - b.yaw_acc), 1e-6) << "T = " << T << ", boundary " << tb;
    }
    const SwingReference a = swingReference(d, kFrom, kTo, T, timing.t_stop - eps);
    const SwingReference b = swingReference(d, kFrom, kTo, T, timing.t_stop + eps);
    EXPECT_EQ(a.stage, SwingStage::Overrun);
    EXPECT_EQ(b.stage, SwingStage::Hold);
    EXPECT_LT((a.p_W - b.p_W).norm(), 1e-9);
    EXPECT_NEAR(a.v_W.z(), -d.touchdown_velocity, 1e-15);
    EXPECT_EQ(b.v_W.z(), 0.0);
    EXPECT_EQ(a.a_W, Eigen::Vector3d::Zero());
    EXPECT_EQ(b.a_W, Eigen::Vector3d::Zero());
  }
}

// v = d/dt p and a = d/dt v by central differences (step 1e-6 s) from before lift-off to past
// the stop: truncation ~1e-12 m/s and ~1e-9 m/s^2, rounding ~1e-10 in both. Acceleration is
// skipped within two steps of the boundaries where the jerk jumps, the velocity only at the
// stop, where it is discontinuous by design.
TEST(SwingTrajectory, DerivativesMatchFiniteDifferencesThroughoutTheSwingAndAfter) {
  const SwingDef d = defaultSwingDef();
  const SolePose2 to = pose(0.45, 0.12, 2.9);  // a large turn, so the yaw terms matter
  for (double T : {0.8, 4.0}) {
    const SwingTiming timing = swingTiming(d, T);
    const std::vector<double> jerk_jumps{0.0, timing.t_horizontal_begin, timing.t_apex,
                                         timing.t_horizontal_end, T, timing.t_stop};
    const double dt = 1e-6;
    const auto isNear = [&](double t, const std::vector<double>& points) {
      return std::any_of(points.begin(), points.end(),
                         [&](double p) { return std::abs(t - p) < 2.0 * dt; });
    };
    int checked = 0;
    for (double t = -0.05; t < timing.t_stop + 0.1; t += 0.5e-3) {
      const SwingReference m = swingReference(d, kFrom, to, T, t - dt);
      const SwingReference c = swingReference(d, kFrom, to, T, t);
      const SwingReference p = swingReference(d, kFrom, to, T, t + dt);
      if (!isNear(t, {timing.t_stop})) {
        const Eigen::Vector3d v_fd = (p.p_W - m.p_W) / (2.0 * dt);
        ASSERT_LT((v_fd - c.v_W).norm(), 1e-7) << "T = " << T << ", t = " << t;
        ASSERT_NEAR(wrapAngle(p.yaw - m.yaw) / (2.0 * dt), c.yaw_rate, 1e-7)
            << "T = " << T << ", t = " << t;
      }
      if (!isNear(t, jerk_jumps)) {
        const Eigen::Vector3d a_fd = (p.v_W - m.v_W) / (2.0 * dt);
        ASSERT_LT((a_fd - c.a_W).norm(), 1e-6) << "T = " << T << ", t = " << t;
        ASSERT_NEAR((p.yaw_rate - m.yaw_rate) / (2.0 * dt), c.yaw_acc, 1e-6)
            << "T = " << T << ", t = " << t;
      }
      ++checked;
    }
    EXPECT_GT(checked, 2000);
  }
}

TEST(SwingTrajectory, HorizontalMotionIsAStraightQuinticInsideItsWindow) {
  const SwingDef d = defaultSwingDef();
  const SwingTiming timing = swingTiming(d, kT);
  const Eigen::Vector2d step = kTo.p_W - kFrom.p_W;
  const double D = timing.t_horizontal_end - timing.t_horizontal_begin;
  // outside the window the foot moves only vertically, and sits exactly on an end pose
  for (double t : {0.0, 0.05, timing.t_horizontal_begin}) {
    const SwingReference r = swingReference(d, kFrom, kTo, kT, t);
    EXPECT_EQ(r.p_W.head<2>(), kFrom.p_W) << "t = " << t;
    EXPECT_EQ(r.v_W.head<2>(), Eigen::Vector2d::Zero()) << "t = " << t;
  }
  for (double t : {timing.t_horizontal_end, 0.75, kT, 1.0, 2.0}) {
    const SwingReference r = swingReference(d, kFrom, kTo, kT, t);
    EXPECT_EQ(r.p_W.head<2>(), kTo.p_W) << "t = " << t;
    EXPECT_EQ(r.v_W.head<2>(), Eigen::Vector2d::Zero()) << "t = " << t;
    EXPECT_EQ(r.yaw, -0.2) << "t = " << t;
  }
  // inside: on the segment, at the smoothstep's fraction; peak speed 15/8 |step| / D mid-window
  for (double f : {0.1, 0.25, 0.5, 0.8}) {
    const double t = timing.t_horizontal_begin + f * D;
    const SwingReference r = swingReference(d, kFrom, kTo, kT, t);
    const Eigen::Vector2d expected = kFrom.p_W + S(f) * step;
    EXPECT_LT((r.p_W.head<2>() - expected).norm(), 1e-15) << "f = " << f;
    EXPECT_NEAR(r.yaw, 0.3 + S(f) * (-0.5), 1e-15) << "f = " << f;
  }
  const SwingReference mid = swingReference(d, kFrom, kTo, kT, timing.t_horizontal_begin + 0.5 * D);
  EXPECT_NEAR(mid.v_W.head<2>().norm(), 1.875 * step.norm() / D, 1e-12);
  EXPECT_NEAR(mid.a_W.head<2>().norm(), 0.0, 1e-12);
}

TEST(SwingTrajectory, YawTurnsTheShortWayAcrossPi) {
  const SwingDef d = defaultSwingDef();
  const double turn = 2.0 * M_PI - 6.2;  // 3.1 -> -3.1: +0.083 rad through pi, not -6.2
  for (const auto& [yaw0, yaw1, sign] : {std::tuple{3.1, -3.1, 1.0}, std::tuple{-3.1, 3.1, -1.0}}) {
    const SolePose2 from = pose(0.0, 0.0, yaw0), to = pose(0.3, 0.0, yaw1);
    double travelled = 0.0, previous = yaw0;
    for (int k = 0; k <= 1000; ++k) {
      const SwingReference r = swingReference(d, from, to, kT, kT * k / 1000.0);
      ASSERT_GT(std::abs(r.yaw), 3.09);  // never swings round through 0
      ASSERT_LE(r.yaw, M_PI);
      ASSERT_GT(r.yaw, -M_PI);
      ASSERT_GE(sign * r.yaw_rate, 0.0);
      travelled += wrapAngle(r.yaw - previous);
      previous = r.yaw;
    }
    EXPECT_NEAR(travelled, sign * turn, 1e-12);
    EXPECT_EQ(swingReference(d, from, to, kT, kT).yaw, yaw1);
    // mid-window the yaw rate of the quintic is 15/8 of the mean
    const SwingTiming timing = swingTiming(d, kT);
    const double D = timing.t_horizontal_end - timing.t_horizontal_begin;
    EXPECT_NEAR(swingReference(d, from, to, kT, timing.t_horizontal_begin + 0.5 * D).yaw_rate,
                sign * 1.875 * turn / D, 1e-12);
  }
}

TEST(SwingTrajectory, LateTouchdownDescendsAtTheTouchdownVelocityThenHoldsAtTheLimit) {
  const SwingDef d = defaultSwingDef();
  const SwingTiming timing = swingTiming(d, kT);
  EXPECT_DOUBLE_EQ(timing.t_stop, kT + 0.03 / 0.1);
  for (double late : {1e-6, 0.05, 0.1, 0.2, 0.299}) {
    const SwingReference r = swingReference(d, kFrom, kTo, kT, kT + late);
    EXPECT_EQ(r.stage, SwingStage::Overrun) << "late " << late;
    EXPECT_NEAR(r.p_W.z(), -0.1 * late, 1e-15) << "late " << late;
    EXPECT_EQ(r.v_W, Eigen::Vector3d(0.0, 0.0, -0.1)) << "late " << late;
    EXPECT_EQ(r.a_W, Eigen::Vector3d::Zero()) << "late " << late;
    EXPECT_EQ(r.p_W.head<2>(), kTo.p_W) << "late " << late;
  }
  for (double late : {0.3, 0.31, 1.0, 100.0}) {
    const SwingReference r = swingReference(d, kFrom, kTo, kT, kT + late);
    EXPECT_EQ(r.stage, SwingStage::Hold) << "late " << late;
    EXPECT_EQ(r.p_W, Eigen::Vector3d(kTo.p_W.x(), kTo.p_W.y(), -0.03)) << "late " << late;
    EXPECT_EQ(r.v_W, Eigen::Vector3d::Zero()) << "late " << late;
    EXPECT_EQ(r.a_W, Eigen::Vector3d::Zero()) << "late " << late;
  }
}

// v = 0 gives the symmetric rest-to-rest swing, and no overrun: it holds on the ground
TEST(SwingTrajectory, ZeroTouchdownVelocityLandsAtRestAndHoldsOnTheGround) {
  SwingDef d = defaultSwingDef();
  d.touchdown_velocity = 0.0;
  validateSwingDef(d);
  const SwingTiming timing = swingTiming(d, kT);
  EXPECT_DOUBLE_EQ(timing.t_apex, 0.4);
  EXPECT_EQ(timing.t_stop, kT);
  for (double t : {0.1, 0.3}) {  // mirror symmetry about the apex
    EXPECT_NEAR(swingReference(d, kFrom, kTo, kT, 0.4 - t).p_W.z(),
                swingReference(d, kFrom, kTo, kT, 0.4 + t).p_W.z(), 1e-15);
  }
  for (double t : {kT, kT + 0.1}) {
    const SwingReference r = swingReference(d, kFrom, kTo, kT, t);
    EXPECT_EQ(r.stage, SwingStage::Hold);
    EXPECT_EQ(r.p_W.z(), 0.0);
    EXPECT_EQ(r.v_W.z(), 0.0);
  }
}

TEST(SwingTrajectory, StagesAreNamed) {
  EXPECT_STREQ(toString(SwingStage::Rise), "rise");
  EXPECT_STREQ(toString(SwingStage::Descent), "descent");
  EXPECT_STREQ(toString(SwingStage::Overrun), "overrun");
  EXPECT_STREQ(toString(SwingStage::Hold), "hold");
}

}  // namespace
}  // namespace pushsim::control
