#include "control/walking/zmp_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "tests/control/walking/walking_test_support.hpp"

namespace pushsim::control {
namespace {

using testing::standStart;

constexpr double kInf = std::numeric_limits<double>::infinity();

GaitTiming thesisTiming() {
  GaitTiming t;
  t.t_start = 0.5;
  return t;
}

// plans of every generated shape, with the thesis timing
std::vector<FootstepPlan> walks() {
  const auto s = standStart();
  const GaitTiming t = thesisTiming();
  return {walkInPlace(s.data(), 4, Side::Left, t),
          walkStraight(s.data(), 5, 0.25, 0.2, Side::Left, t),
          walkStraight(s.data(), 4, -0.15, 0.22, Side::Right, t),
          walkSideways(s.data(), 4, 0.1, 0.2, Side::Right, Side::Right, t),
          walkTurning(s.data(), 6, 0.3, 0.0, 0.2, Side::Left, t),
          walkTurning(s.data(), 6, -0.2, 0.6, 0.2, Side::Right, t)};
}

TEST(ZmpReference, TransferShapesRiseFromZeroToOneWithFlatEnds) {
  for (ZmpTransfer shape : {ZmpTransfer::Smoothstep, ZmpTransfer::Quintic}) {
    EXPECT_EQ(transferShape(shape, 0.0), 0.0);
    EXPECT_EQ(transferShape(shape, 1.0), 1.0);
    EXPECT_EQ(transferShape(shape, -1.0), 0.0);
    EXPECT_EQ(transferShape(shape, 2.0), 1.0);
    EXPECT_EQ(transferSlope(shape, 0.0), 0.0);
    EXPECT_EQ(transferSlope(shape, 1.0), 0.0);
    const double h = 1e-6;
    for (double s = 0.05; s < 1.0; s += 0.05) {
      // symmetric about the middle, and the slope is the derivative
      EXPECT_NEAR(transferShape(shape, 1.0 - s), 1.0 - transferShape(shape, s), 1e-15);
      const double fd = (transferShape(shape, s + h) - transferShape(shape, s - h)) / (2.0 * h);
      EXPECT_NEAR(transferSlope(shape, s), fd, 1e-8) << s;
      EXPECT_GT(transferSlope(shape, s), 0.0);
    }
  }
  // the quintic is also flat in curvature at the ends: sigma'' = 60 s - 180 s^2 + 120 s^3
  const double h = 1e-4;
  const double curvature0 = (transferSlope(ZmpTransfer::Quintic, h) - 0.0) / h;
  EXPECT_NEAR(curvature0, 0.0, 1e-2);
  const double curvature0_smoothstep = (transferSlope(ZmpTransfer::Smoothstep, h) - 0.0) / h;
  EXPECT_NEAR(curvature0_smoothstep, 6.0, 1e-2);
}

TEST(ZmpReference, TheRestingPointIsMirroredForTheRightSole) {
  ZmpReferenceDef def;
  def.p_SZmp = {0.03, 0.01};
  const SolePose2 X{{1.0, 2.0}, M_PI / 2.0};
  const Eigen::Vector2d l = zmpPoint(def, X, Side::Left);
  const Eigen::Vector2d r = zmpPoint(def, X, Side::Right);
  EXPECT_NEAR(X.toSole(l).x(), 0.03, 1e-15);
  EXPECT_NEAR(X.toSole(l).y(), 0.01, 1e-15);
  EXPECT_NEAR(X.toSole(r).y(), -0.01, 1e-15);
  EXPECT_NO_THROW(validateZmpReferenceDef(ZmpReferenceDef{}));
  def.p_SZmp = {0.2, 0.0};
  EXPECT_THROW(validateZmpReferenceDef(def), std::invalid_argument);
  def.p_SZmp = {0.0, 0.06};
  EXPECT_THROW(validateZmpReferenceDef(def), std::invalid_argument);
  def.p_SZmp = {std::nan(""), 0.0};
  EXPECT_THROW(validateZmpReferenceDef(def), std::invalid_argument);
}

TEST(ZmpReference, StandingAtTheMidpointAndShiftingOntoTheFirstStanceFoot) {
  const auto s = standStart();
  const GaitTimeline tl = makeGaitTimeline(walkInPlace(s.data(), 2, Side::Left, thesisTiming()));
  const ZmpReferenceDef def;
  // before: between the feet, 0.02 m ahead of the ankles
  EXPECT_TRUE(zmpReferenceAt(tl, def, -5.0).isApprox(Eigen::Vector2d(0.02, 0.0)));
  EXPECT_TRUE(zmpReferenceAt(tl, def, 0.5).isApprox(Eigen::Vector2d(0.02, 0.0)));
  // halfway through the shift (symmetric shape): halfway to the right foot, which stands first
  EXPECT_TRUE(zmpReferenceAt(tl, def, 1.0).isApprox(Eigen::Vector2d(0.02, -0.05)));
  EXPECT_TRUE(zmpReferenceAt(tl, def, 1.5).isApprox(Eigen::Vector2d(0.02, -0.1)));
  // after the walk: back between the feet
  EXPECT_TRUE(zmpReferenceAt(tl, def, 1e6).isApprox(Eigen::Vector2d(0.02, 0.0)));
}

TEST(ZmpReference, SingleSupportRestsInsideTheStanceSole) {
  const ZmpReferenceDef def;
  const SoleRectangle rect;
  for (const FootstepPlan& plan : walks()) {
    const GaitTimeline tl = makeGaitTimeline(plan);
    for (const GaitPhase& p : tl.phases) {
      if (p.type == GaitPhaseType::DoubleSupport) continue;
      const Side stance = otherSide(*swingSide(p.type));
      const SolePose2& X = p.sole[index(stance)];
      for (double f = 0.0; f < 1.0; f += 0.1) {
        const Eigen::Vector2d z = zmpReferenceAt(tl, def, p.t_begin + f * p.duration());
        EXPECT_TRUE(z.isApprox(zmpPoint(def, X, stance), 1e-14));
        const Eigen::Vector2d z_S = X.toSole(z);
        EXPECT_GE(z_S.x(), rect.x_min);
        EXPECT_LE(z_S.x(), rect.x_max);
        EXPECT_GE(z_S.y(), rect.y_min);
        EXPECT_LE(z_S.y(), rect.y_max);
        EXPECT_EQ(zmpReferenceRateAt(tl, def, p.t_begin + f * p.duration()).norm(), 0.0);
      }
    }
  }
}

// C1 across every boundary of every walk: no jump in value, and zero slope on both sides
TEST(ZmpReference, ContinuousInValueAndSlopeAcrossEveryPhaseBoundary) {
  for (ZmpTransfer shape : {ZmpTransfer::Smoothstep, ZmpTransfer::Quintic}) {
    ZmpReferenceDef def;
    def.transfer = shape;
    for (const FootstepPlan& plan : walks()) {
      const GaitTimeline tl = makeGaitTimeline(plan);
      for (std::size_t i = 1; i < tl.phases.size(); ++i) {
        const double tb = tl.phases[i].t_begin;
        const double before = std::nextafter(tb, -kInf);
        SCOPED_TRACE(i);
        EXPECT_LT((zmpReferenceAt(tl, def, tb) - zmpReferenceAt(tl, def, before)).norm(), 1e-12);
        EXPECT_LT(zmpReferenceRateAt(tl, def, before).norm(), 1e-9);
        EXPECT_LT(zmpReferenceRateAt(tl, def, tb).norm(), 1e-9);
        // and no jump a little further away either (the slope is bounded)
        const double h = 1e-6;
        EXPECT_LT((zmpReferenceAt(tl, def, tb + h) - zmpReferenceAt(tl, def, tb - h)).norm(), 1e-8);
      }
    }
  }
}

TEST(ZmpReference, TheRateIsTheTimeDerivative) {
  const ZmpReferenceDef def;
  const GaitTimeline tl = makeGaitTimeline(walks()[4]);
  const double h = 1e-6;
  int moving = 0;
  for (double t = 0.0; t < tl.t_end + 1.0; t += 0.0123) {
    const Eigen::Vector2d fd = (zmpReferenceAt(tl, def, t + h) - zmpReferenceAt(tl, def, t - h)) / (2.0 * h);
    EXPECT_LT((zmpReferenceRateAt(tl, def, t) - fd).norm(), 1e-6) << t;
    moving += zmpReferenceRateAt(tl, def, t).norm() > 1e-3;
  }
  EXPECT_GT(moving, 50);  // the check saw the transfers, not only the rests
}

TEST(ZmpReference, ADoubleSupportMovesFromTheOldStanceFootToTheNewOne) {
  const auto s = standStart();
  const FootstepPlan plan = walkStraight(s.data(), 3, 0.2, 0.2, Side::Left, thesisTiming());
  const GaitTimeline tl = makeGaitTimeline(plan);
  const ZmpReferenceDef def;
  const GaitPhase& ds = tl.phases[3];  // after step 0: from the right foot to the left one
  ASSERT_EQ(ds.type, GaitPhaseType::DoubleSupport);
  ASSERT_EQ(ds.step, 0);
  const Eigen::Vector2d from = zmpPoint(def, s[1], Side::Right);
  const Eigen::Vector2d to = zmpPoint(def, plan.steps[0].target, Side::Left);
  EXPECT_TRUE(zmpReferenceAt(tl, def, ds.t_begin).isApprox(from));
  EXPECT_TRUE(zmpReferenceAt(tl, def, ds.t_begin + 0.5 * ds.duration()).isApprox(0.5 * (from + to)));
  EXPECT_TRUE(zmpReferenceAt(tl, def, std::nextafter(ds.t_end, 0.0)).isApprox(to, 1e-12));
  // the last step's double support holds; the final one recentres between the final feet
  const GaitPhase& last = tl.phases[tl.phases.size() - 3];
  ASSERT_EQ(last.step, 2);
  const Eigen::Vector2d hold = zmpReferenceAt(tl, def, last.t_begin);
  EXPECT_TRUE(zmpReferenceAt(tl, def, std::nextafter(last.t_end, 0.0)).isApprox(hold));
  SolePose2 end[2];
  finalSoles(plan, end);
  EXPECT_TRUE(zmpReferenceAt(tl, def, tl.t_end).isApprox(zmpPointOf(def, end, WeightBearing::Both)));
}

TEST(ZmpReference, AZeroDoubleSupportIsAJumpAtTouchdown) {
  const auto s = standStart();
  GaitTiming timing = thesisTiming();
  timing.double_support = 0.0;
  const GaitTimeline tl = makeGaitTimeline(walkInPlace(s.data(), 2, Side::Left, timing));
  const ZmpReferenceDef def;
  const double touchdown = tl.phases[2].t_end;
  const Eigen::Vector2d jump =
      zmpReferenceAt(tl, def, touchdown) - zmpReferenceAt(tl, def, std::nextafter(touchdown, 0.0));
  EXPECT_NEAR(jump.y(), 0.2, 1e-12);  // from the right foot's point to the left one's
}

TEST(ZmpReference, TheWindowEqualsPointwiseEvaluation) {
  const ZmpReferenceDef def;
  for (const FootstepPlan& plan : walks()) {
    const GaitTimeline tl = makeGaitTimeline(plan);
    struct Window {
      double t0, T;
      int cols;
    };
    // the preview's grids (5 ms x 320, 1 ms x 1600), from before the walk to after it, and a
    // coarse grid that skips whole phases between columns
    for (const Window w : {Window{-0.3, 0.005, 320}, Window{2.0137, 0.005, 1600},
                           Window{0.0, 0.001, 1600}, Window{-1.0, 0.7, 40}, Window{20.0, 0.005, 320}}) {
      Eigen::Matrix2Xd out(2, w.cols);
      zmpReferenceWindow(tl, def, w.t0, w.T, out);
      for (int j = 0; j < w.cols; ++j) {
        const Eigen::Vector2d z = zmpReferenceAt(tl, def, w.t0 + j * w.T);
        ASSERT_EQ(out(0, j), z.x()) << "t0 " << w.t0 << " column " << j;
        ASSERT_EQ(out(1, j), z.y()) << "t0 " << w.t0 << " column " << j;
      }
    }
  }
}

TEST(ZmpReference, TheWindowFillsABlockOfALargerMatrix) {
  const ZmpReferenceDef def;
  const GaitTimeline tl = makeGaitTimeline(walks()[1]);
  Eigen::Matrix2Xd big = Eigen::Matrix2Xd::Constant(2, 100, 7.0);
  zmpReferenceWindow(tl, def, 1.0, 0.05, big.middleCols(10, 50));
  EXPECT_TRUE((big.leftCols(10).array() == 7.0).all());
  EXPECT_TRUE((big.rightCols(40).array() == 7.0).all());
  for (int j = 0; j < 50; ++j) {
    EXPECT_TRUE(big.col(10 + j) == zmpReferenceAt(tl, def, 1.0 + j * 0.05)) << j;
  }
}

}  // namespace
}  // namespace pushsim::control
