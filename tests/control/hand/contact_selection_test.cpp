#include "control/hand/contact_selection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "control/hand/force_qp1.hpp"
#include "control/hand/force_qp2_exact.hpp"
#include "tests/control/hand/hand_test_support.hpp"

namespace pushsim::control {
namespace {

const auto kAllReachable = [](int) { return true; };

ContactCandidate wallPoint(double x, double z, double mu) {
  ContactCandidate c;
  c.p_WC << x, 0.5, z;
  c.R_CW << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // b = x, t = z, n = -y (towards the robot)
  c.mu = mu;
  c.fn_max = 200.0;
  return c;
}

std::vector<HorizonStep> pushAwayFromWall() {
  // the ZMP must move away from the wall (dZ_y < 0) at steps 1, 2, 4; steps 0, 3 need
  // nothing
  std::vector<HorizonStep> steps(5);
  const double dz[5] = {0.0, -0.01, -0.03, 0.0, -0.02};
  for (int k = 0; k < 5; ++k) {
    steps[static_cast<std::size_t>(k)].dZ = Eigen::Vector2d(0.0, dz[k]);
    steps[static_cast<std::size_t>(k)].com.a_WCom_xy = Eigen::Vector2d(0.0, 0.3 * k);
  }
  return steps;
}

TEST(ContactSelection, PicksTheBestReachableCandidate) {
  const HandDef def;
  const std::vector<HorizonStep> steps = pushAwayFromWall();
  std::vector<ContactCandidate> cands;
  cands.push_back(wallPoint(0.0, 1.0, 1.0));
  // the far side of the wall: its normal +y can only push the robot towards the wall
  ContactCandidate back_side = wallPoint(0.0, 1.0, 0.05);
  back_side.R_CW << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  cands.push_back(back_side);
  cands.push_back(wallPoint(0.0, 1.5, 1.0));  // higher: the same moment for less force
  cands.push_back(wallPoint(0.3, 1.0, 1.0));

  ContactSelection sel = makeContactSelection(8);
  selectContact(def, {}, steps, cands, kAllReachable, sel);
  ASSERT_EQ(sel.status, HandStatus::Optimal);
  EXPECT_EQ(sel.n_steps, 3);
  EXPECT_EQ(sel.best, 2);
  EXPECT_EQ(sel.n_infeasible, 1);  // the far side
  EXPECT_EQ(sel.step_of(0), 1);
  EXPECT_EQ(sel.step_of(1), 2);
  EXPECT_EQ(sel.step_of(2), 4);

  // the same with the high point out of reach
  int asked = 0;
  const auto not_two = [&asked](int i) {
    ++asked;
    return i != 2;
  };
  selectContact(def, {}, steps, cands, not_two, sel);
  ASSERT_EQ(sel.status, HandStatus::Optimal);
  EXPECT_EQ(asked, 4);
  EXPECT_EQ(sel.n_unreachable, 1);
  EXPECT_NE(sel.best, 2);
  // the winner's cost is the sum of its per-step QP1 costs, and its forces are QP1's
  double total = 0.0;
  for (int j = 0; j < sel.n_steps; ++j) {
    const HorizonStep& st = steps[static_cast<std::size_t>(sel.step_of(j))];
    const HandForce f = solveQp1(def, st.com, st.dZ, cands[static_cast<std::size_t>(sel.best)]);
    ASSERT_EQ(f.status, HandStatus::Optimal);
    total += f.cost;
    EXPECT_NEAR((sel.f_W.col(j) - f.f_W).norm(), 0.0, 1e-12);
  }
  EXPECT_NEAR(sel.cost, total, 1e-9 * total);
}

TEST(ContactSelection, NothingReachableOrFeasibleIsInfeasible) {
  const HandDef def;
  const std::vector<HorizonStep> steps = pushAwayFromWall();
  std::vector<ContactCandidate> cands = {wallPoint(0, 1, 1), wallPoint(0, 1.2, 1)};
  ContactSelection sel = makeContactSelection(8);
  selectContact(
      def, {}, steps, cands, [](int) { return false; }, sel);
  EXPECT_EQ(sel.status, HandStatus::Infeasible);
  EXPECT_EQ(sel.best, -1);
  EXPECT_EQ(sel.n_unreachable, 2);
  // a shift towards the wall needs a pull: every candidate is infeasible
  std::vector<HorizonStep> towards = steps;
  for (HorizonStep& st : towards) st.dZ = -st.dZ;
  selectContact(def, {}, towards, cands, kAllReachable, sel);
  EXPECT_EQ(sel.status, HandStatus::Infeasible);
  EXPECT_EQ(sel.n_infeasible, 2);
}

TEST(ContactSelection, NoShiftNeedsNoContact) {
  std::vector<HorizonStep> steps(4);  // all dZ = 0
  std::vector<ContactCandidate> cands = {wallPoint(0, 1, 1)};
  ContactSelection sel = makeContactSelection(4);
  selectContact(HandDef{}, {}, steps, cands, kAllReachable, sel);
  EXPECT_EQ(sel.status, HandStatus::Optimal);
  EXPECT_EQ(sel.n_steps, 0);
  EXPECT_EQ(sel.best, -1);
}

// brute force: the MIQP over b in {e_1 .. e_Nc} written out, with the per-step problems
// solved by the public force functions
struct Brute {
  int best = -1;
  double cost = std::numeric_limits<double>::infinity();
};
Brute bruteForce(const HandDef& def, ForceModel model, const std::vector<HorizonStep>& steps,
                 const std::vector<ContactCandidate>& cands, const std::vector<bool>& reach) {
  Qp2ExactWorkspace wx = makeQp2ExactWorkspace();
  Qp2Workspace w2 = makeQp2Workspace();
  Brute b;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    if (!reach[i]) continue;
    double total = 0.0;
    bool ok = true;
    for (const HorizonStep& st : steps) {
      if (st.dZ.isZero(0.0)) continue;
      HandForce f;
      if (model == ForceModel::Qp1) f = solveQp1(def, st.com, st.dZ, cands[i]);
      if (model == ForceModel::Qp2Exact)
        f = solveQp2Exact(def, st.com, st.dZ, st.slack, cands[i], wx);
      if (model == ForceModel::Qp2McCormick)
        f = solveQp2McCormick(def, st.com, st.dZ, st.slack, cands[i], w2).force;
      if (f.status != HandStatus::Optimal) {
        ok = false;
        break;
      }
      total += f.cost;
    }
    if (ok && total < b.cost) {
      b.cost = total;
      b.best = static_cast<int>(i);
    }
  }
  return b;
}

TEST(ContactSelection, EnumerationMatchesBruteForceOnRandomInstances) {
  std::mt19937_64 rng(50);
  std::uniform_int_distribution<int> coin(0, 3);
  const HandDef def;
  ContactSelection sel = makeContactSelection(16);
  int found = 0;
  for (ForceModel model : {ForceModel::Qp1, ForceModel::Qp2Exact, ForceModel::Qp2McCormick}) {
    for (int trial = 0; trial < 60; ++trial) {
      const int n_steps = 1 + trial % 16;
      const int n_cands = 1 + trial % 12;
      std::vector<HorizonStep> steps(static_cast<std::size_t>(n_steps));
      testing::RandomHandCase base = testing::randomHandCase(rng);
      for (HorizonStep& st : steps) {
        const testing::RandomHandCase c = testing::randomHandCase(rng);
        st.com = c.com;
        st.dZ = coin(rng) == 0 ? Eigen::Vector2d::Zero() : Eigen::Vector2d(base.dZ + 0.2 * c.dZ);
      }
      std::vector<ContactCandidate> cands;
      std::vector<bool> reach;
      for (int i = 0; i < n_cands; ++i) {
        cands.push_back(testing::randomHandCase(rng).contact);
        reach.push_back(coin(rng) != 0);
      }
      const Brute b = bruteForce(def, model, steps, cands, reach);
      for (bool prune : {true, false}) {
        const ContactSelectionDef sdef{model, prune};
        selectContact(
            def, sdef, steps, cands, [&reach](int i) { return reach[static_cast<std::size_t>(i)]; },
            sel);
        const bool any_shift = std::any_of(
            steps.begin(), steps.end(), [](const HorizonStep& st) { return !st.dZ.isZero(0.0); });
        if (!any_shift) {  // no contact needed at all
          EXPECT_EQ(sel.status, HandStatus::Optimal) << trial;
          EXPECT_EQ(sel.best, -1) << trial;
          EXPECT_EQ(sel.n_steps, 0) << trial;
          continue;
        }
        if (b.best < 0) {
          EXPECT_EQ(sel.status, HandStatus::Infeasible) << trial;
          continue;
        }
        ASSERT_EQ(sel.status, HandStatus::Optimal) << trial;
        EXPECT_EQ(sel.best, b.best) << "trial " << trial << " prune " << prune;
        EXPECT_NEAR(sel.cost, b.cost, 1e-9 * (1.0 + b.cost)) << trial;
        ++found;
      }
    }
  }
  EXPECT_GT(found, 100);
}

TEST(ContactSelection, BadInputIsNamed) {
  const HandDef def;
  std::vector<HorizonStep> steps = pushAwayFromWall();
  std::vector<ContactCandidate> cands = {wallPoint(0, 1, 1)};
  cands[0].R_CW(2, 2) = 5.0;
  ContactSelection sel = makeContactSelection(8);
  selectContact(def, {}, steps, cands, kAllReachable, sel);
  EXPECT_EQ(sel.status, HandStatus::InvalidInput);
  EXPECT_STREQ(sel.invalid_field, "ContactCandidate.R_CW");
  // an unreachable bad candidate is never looked at
  selectContact(
      def, {}, steps, cands, [](int) { return false; }, sel);
  EXPECT_EQ(sel.status, HandStatus::Infeasible);

  ContactSelection small = makeContactSelection(2);
  cands[0] = wallPoint(0, 1, 1);
  selectContact(def, {}, steps, cands, kAllReachable, small);
  EXPECT_EQ(small.status, HandStatus::InvalidInput);
  EXPECT_STREQ(small.invalid_field, "steps");

  steps[1].slack.lo.x() = 1.0;  // lo > hi: only the QP2 models read it
  selectContact(def, {ForceModel::Qp2Exact, true}, steps, cands, kAllReachable, sel);
  EXPECT_STREQ(sel.invalid_field, "HorizonStep.slack");
  selectContact(def, {ForceModel::Qp1, true}, steps, cands, kAllReachable, sel);
  EXPECT_EQ(sel.status, HandStatus::Optimal);

  EXPECT_THROW(makeContactSelection(0), std::invalid_argument);
}

}  // namespace
}  // namespace pushsim::control
