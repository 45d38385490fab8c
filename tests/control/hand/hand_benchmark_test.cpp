#include "control/hand/hand_benchmark.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace pushsim::control {
namespace {

void expectIdentical(const HandBenchmarkResult& a, const HandBenchmarkResult& b) {
  const ForceStats* sa[3] = {&a.qp1, &a.qp2, &a.qp2_exact};
  const ForceStats* sb[3] = {&b.qp1, &b.qp2, &b.qp2_exact};
  for (int q = 0; q < 3; ++q) {
    EXPECT_EQ(sa[q]->successes, sb[q]->successes);
    EXPECT_EQ(sa[q]->mean_force, sb[q]->mean_force);  // bitwise: block-ordered sums
    EXPECT_EQ(sa[q]->max_force, sb[q]->max_force);
  }
  EXPECT_EQ(a.qp2_max_line_gap, b.qp2_max_line_gap);
  EXPECT_EQ(a.qp2_mean_line_gap, b.qp2_mean_line_gap);
  EXPECT_EQ(a.qp2_max_pyramid_violation, b.qp2_max_pyramid_violation);
  EXPECT_EQ(a.qp2_gap_cases, b.qp2_gap_cases);
}

TEST(HandBenchmark, ResultDoesNotDependOnTheThreadCount) {
  HandBenchmarkDef def = defaultHandBenchmarkDef();
  def.cases = 20011;  // several blocks of 4096, the last one partial
  const HandBenchmarkResult one = runHandBenchmark(def, 1);
  const HandBenchmarkResult three = runHandBenchmark(def, 3);
  const HandBenchmarkResult all = runHandBenchmark(def, 0);
  expectIdentical(one, three);
  expectIdentical(one, all);
  EXPECT_EQ(one.cases, 20011);
  def.seed = 2;
  const HandBenchmarkResult other = runHandBenchmark(def, 2);
  EXPECT_NE(one.qp1.successes, other.qp1.successes);
}

TEST(HandBenchmark, CrossChecksHold) {
  HandBenchmarkDef def = defaultHandBenchmarkDef();
  def.cases = 20000;
  const HandBenchmarkResult r = runHandBenchmark(def, 0);
  EXPECT_EQ(r.solver_failures, 0);
  EXPECT_EQ(r.ordering_violations, 0);
  // QP2 widens QP1's feasible line to a volume (thesis fig. 5.5)
  EXPECT_GT(r.qp2.successes, r.qp1.successes);
  EXPECT_LT(r.qp2.mean_force, r.qp1.mean_force);
  // the McCormick envelope is exact in the force: same successes as the exact QP2, and
  // every relaxed force realises a slack inside the box
  EXPECT_EQ(r.qp2.successes, r.qp2_exact.successes);
  EXPECT_LE(r.qp2_max_consistent_slack_violation, 1e-10);
  EXPECT_LE(r.qp2_exact_max_zmp_error, 1e-12);
  EXPECT_NEAR(r.qp1.success_rate, static_cast<double>(r.qp1.successes) / 20000.0, 1e-15);
}

TEST(HandBenchmark, LimitCasesHaveKnownAnswers) {
  HandBenchmarkDef def = defaultHandBenchmarkDef();
  def.cases = 5000;
  def.dz_max.setZero();  // no shift asked: the zero force always works
  HandBenchmarkResult r = runHandBenchmark(def, 2);
  EXPECT_EQ(r.qp1.successes, 5000);
  EXPECT_EQ(r.qp1.mean_force, 0.0);
  EXPECT_EQ(r.qp2.successes, 5000);
  EXPECT_LE(r.qp2.mean_force, 1e-9);
  def = defaultHandBenchmarkDef();
  def.cases = 5000;
  def.slack_max = 0.05;  // the slack box covers every dZ: QP2 needs no force
  r = runHandBenchmark(def, 2);
  EXPECT_EQ(r.qp2.successes, 5000);
  EXPECT_EQ(r.qp2_exact.successes, 5000);
  EXPECT_LE(r.qp2_exact.mean_force, 1e-9);
  EXPECT_LT(r.qp1.successes, 5000);
}

TEST(HandBenchmark, BadDefinitionNamesTheField) {
  HandBenchmarkDef def = defaultHandBenchmarkDef();
  def.cases = 0;
  try {
    runHandBenchmark(def, 1);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("HandBenchmarkDef.cases"), std::string::npos);
  }
  def = defaultHandBenchmarkDef();
  def.mu_max = 0.05;  // below mu_min
  EXPECT_THROW(validateHandBenchmarkDef(def), std::invalid_argument);
  def = defaultHandBenchmarkDef();
  def.hand.kappa = -1.0;
  try {
    validateHandBenchmarkDef(def);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("HandDef.kappa"), std::string::npos);
  }
}

}  // namespace
}  // namespace pushsim::control
