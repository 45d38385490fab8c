#include "control/qp/qp_solver.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/control/qp/qp_test_support.hpp"

namespace pushsim::control {
namespace {

using testing::bruteForceQp;
using testing::kktResiduals;
using testing::KktResiduals;
using testing::randomFeasibleProblem;

constexpr double kInf = std::numeric_limits<double>::infinity();

// solves with a fresh workspace and result sized for the problem
QpResult solve(const QpProblem& p, std::span<const int> warm = {},
               const QpSettings& s = defaultQpSettings()) {
  QpWorkspace ws = makeQpWorkspace(dimsOf(p));
  QpResult r = makeQpResult(dimsOf(p));
  solveQp(p, s, ws, r, warm);
  return r;
}

void expectKkt(const QpProblem& p, const QpResult& r, double tol) {
  ASSERT_EQ(r.status, QpStatus::Optimal) << toString(r.status);
  const KktResiduals k = kktResiduals(p, r);
  const double scale = 1.0 + p.g.lpNorm<Eigen::Infinity>() + p.H.lpNorm<Eigen::Infinity>();
  EXPECT_LE(k.stationarity, tol * scale);
  EXPECT_LE(k.primal, tol * (1.0 + r.x.lpNorm<Eigen::Infinity>()));
  EXPECT_LE(k.dual, tol * scale);
  EXPECT_LE(k.complementarity, tol * scale);
}

// --- small problems solved by hand ---------------------------------------------------

TEST(QpSolver, UnconstrainedIsMinusHInverseG) {
  QpProblem p = makeQpProblem({2, 0, 0});
  p.H << 4, 1, 1, 3;
  p.g << 1, 2;
  const QpResult r = solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  // [4 1; 1 3] x = -[1; 2]  =>  x = [-1/11, -7/11]
  EXPECT_NEAR(r.x(0), -1.0 / 11.0, 1e-14);
  EXPECT_NEAR(r.x(1), -7.0 / 11.0, 1e-14);
  EXPECT_EQ(r.n_active, 0);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_NEAR(r.objective, 0.5 * r.x.dot(p.H * r.x) + p.g.dot(r.x), 1e-15);
}

TEST(QpSolver, ProjectionOntoAHalfPlane) {
  // min 1/2 |x|^2 s.t. x1 + x2 >= 2  ->  x = (1, 1), multiplier 1
  QpProblem p = makeQpProblem({2, 0, 1});
  p.C_in << 1, 1;
  p.d_in << 2;
  const QpResult r = solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x(0), 1.0, 1e-14);
  EXPECT_NEAR(r.x(1), 1.0, 1e-14);
  EXPECT_NEAR(r.y_in(0), 1.0, 1e-14);
  ASSERT_EQ(r.n_active, 1);
  EXPECT_EQ(r.active(0), inequalityId(dimsOf(p), 0));
  EXPECT_NEAR(r.objective, 1.0, 1e-14);
}

TEST(QpSolver, NocedalWrightExample16_4) {
  // min (x1-1)^2 + (x2-2.5)^2 subject to five rows; the optimum (1.4, 1.7) has the first
  // row active with multiplier 0.8 (Nocedal & Wright, Numerical Optimization, ex. 16.4)
  QpProblem p = makeQpProblem({2, 0, 3});
  p.H << 2, 0, 0, 2;
  p.g << -2, -5;
  p.C_in << 1, -2, -1, -2, -1, 2;
  p.d_in << -2, -6, -2;
  p.lb << 0, 0;
  const QpResult r = solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x(0), 1.4, 1e-13);
  EXPECT_NEAR(r.x(1), 1.7, 1e-13);
  EXPECT_NEAR(r.y_in(0), 0.8, 1e-13);
  EXPECT_NEAR(r.y_in(1), 0.0, 1e-13);
  EXPECT_NEAR(r.y_in(2), 0.0, 1e-13);
  EXPECT_NEAR(r.y_bnd.norm(), 0.0, 1e-13);
  // 1/2 x'Hx + g'x = (x1-1)^2 + (x2-2.5)^2 - 7.25 = 0.16 + 0.64 - 7.25
  EXPECT_NEAR(r.objective, -6.45, 1e-12);
}

TEST(QpSolver, EqualityOnly) {
  // min 1/2 |x|^2 s.t. x1 + x2 + x3 = 3  ->  x = (1, 1, 1), y = 1
  QpProblem p = makeQpProblem({3, 1, 0});
  p.A_eq << 1, 1, 1;
  p.b_eq << 3;
  const QpResult r = solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR((r.x - Eigen::Vector3d(1, 1, 1)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(r.y_eq(0), 1.0, 1e-14);
}

TEST(QpSolver, UpperAndLowerBoundMultiplierSigns) {
  // min 1/2 (x1-3)^2 + 1/2 (x2+3)^2 with -1 <= x <= 1  ->  x = (1, -1)
  // stationarity x - (3, -3) = y_bnd  ->  y_bnd = (-2, 2)
  QpProblem p = makeQpProblem({2, 0, 0});
  p.g << -3, 3;
  p.lb << -1, -1;
  p.ub << 1, 1;
  const QpResult r = solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x(0), 1.0, 1e-14);
  EXPECT_NEAR(r.x(1), -1.0, 1e-14);
  EXPECT_NEAR(r.y_bnd(0), -2.0, 1e-14);
  EXPECT_NEAR(r.y_bnd(1), 2.0, 1e-14);
  EXPECT_EQ(r.n_active, 2);
}

TEST(QpSolver, EqualityPlusActiveInequality) {
  // min 1/2 |x|^2 s.t. x1 + x2 = 2, x1 >= 1.5  ->  x = (1.5, 0.5)
  // stationarity: x = y_eq (1,1) + y_in (1,0)  ->  y_eq = 0.5, y_in = 1
  QpProblem p = makeQpProblem({2, 1, 1});
  p.A_eq << 1, 1;
  p.b_eq << 2;
  p.C_in << 1, 0;
  p.d_in << 1.5;
  const QpResult r = solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x(0), 1.5, 1e-14);
  EXPECT_NEAR(r.x(1), 0.5, 1e-14);
  EXPECT_NEAR(r.y_eq(0), 0.5, 1e-14);
  EXPECT_NEAR(r.y_in(0), 1.0, 1e-14);
}

TEST(QpSolver, ProblemsThatDropRowsMatchBruteForce) {
  // when the dual loop needs more changes than rows end up active, it dropped rows on the
  // way (partial steps); collect such problems and check them against enumeration
  std::mt19937_64 rng(31);
  int with_drops = 0;
  for (int trial = 0; trial < 3000 && with_drops < 25; ++trial) {
    const QpProblem p = randomFeasibleProblem(rng, {3, 0, 5}, 1e3);
    const QpResult r = solve(p);
    ASSERT_EQ(r.status, QpStatus::Optimal);
    if (r.iterations <= r.n_active) continue;
    ++with_drops;
    Eigen::VectorXd x_bf;
    double f_bf = 0.0;
    ASSERT_TRUE(bruteForceQp(p, x_bf, f_bf));
    EXPECT_LE((r.x - x_bf).lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + x_bf.norm()));
    expectKkt(p, r, 1e-10);
  }
  EXPECT_GE(with_drops, 25);
}

// --- infeasible, non-convex and invalid input ----------------------------------------

TEST(QpSolver, ContradictoryInequalitiesAreInfeasible) {
  // x >= 1 and -x >= 0
  QpProblem p = makeQpProblem({1, 0, 2});
  p.C_in << 1, -1;
  p.d_in << 1, 0;
  EXPECT_EQ(solve(p).status, QpStatus::Infeasible);
}

TEST(QpSolver, CrossedBoundsAreInfeasible) {
  QpProblem p = makeQpProblem({2, 0, 0});
  p.lb << 0, 2;
  p.ub << 1, 1;
  EXPECT_EQ(solve(p).status, QpStatus::Infeasible);
}

TEST(QpSolver, BoxAgainstHalfPlaneIsInfeasible) {
  // x1 + x2 >= 3 cannot hold inside [0, 1]^2
  QpProblem p = makeQpProblem({2, 0, 1});
  p.C_in << 1, 1;
  p.d_in << 3;
  p.lb << 0, 0;
  p.ub << 1, 1;
  EXPECT_EQ(solve(p).status, QpStatus::Infeasible);
}

TEST(QpSolver, InconsistentEqualitiesAreInfeasible) {
  QpProblem p = makeQpProblem({2, 2, 0});
  p.A_eq << 1, 1, 2, 2;
  p.b_eq << 1, 3;
  EXPECT_EQ(solve(p).status, QpStatus::Infeasible);
}

TEST(QpSolver, EqualityAgainstBoundIsInfeasible) {
  QpProblem p = makeQpProblem({2, 1, 0});
  p.A_eq << 1, 0;
  p.b_eq << 2;
  p.ub << 1, kInf;
  EXPECT_EQ(solve(p).status, QpStatus::Infeasible);
}

TEST(QpSolver, ZeroRowWithPositiveRightHandSideIsInfeasible) {
  QpProblem p = makeQpProblem({2, 0, 1});
  p.d_in << 1;  // 0 >= 1
  EXPECT_EQ(solve(p).status, QpStatus::Infeasible);
  p.d_in << -1;  // 0 >= -1 always holds
  EXPECT_EQ(solve(p).status, QpStatus::Optimal);
}

TEST(QpSolver, IndefiniteHessianIsReported) {
  QpProblem p = makeQpProblem({2, 0, 0});
  p.H << 1, 2, 2, 1;  // eigenvalues 3, -1
  EXPECT_EQ(solve(p).status, QpStatus::NotPositiveDefinite);
  p.H << 1, 0, 0, 0;  // singular
  EXPECT_EQ(solve(p).status, QpStatus::NotPositiveDefinite);
  p.H << -1, 0, 0, -1;
  EXPECT_EQ(solve(p).status, QpStatus::NotPositiveDefinite);
}

TEST(QpSolver, NanAndInfinityAreRejectedNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  QpProblem base = makeQpProblem({2, 1, 1});
  base.A_eq << 1, 0;
  base.C_in << 0, 1;
  struct Case {
    const char* field;
    void (*poison)(QpProblem&, double);
  };
  const Case cases[] = {
      {"H", [](QpProblem& p, double v) { p.H(0, 0) = v; }},
      {"g", [](QpProblem& p, double v) { p.g(1) = v; }},
      {"A_eq", [](QpProblem& p, double v) { p.A_eq(0, 1) = v; }},
      {"b_eq", [](QpProblem& p, double v) { p.b_eq(0) = v; }},
      {"C_in", [](QpProblem& p, double v) { p.C_in(0, 0) = v; }},
      {"d_in", [](QpProblem& p, double v) { p.d_in(0) = v; }},
      {"lb", [](QpProblem& p, double v) { p.lb(0) = v; }},
      {"ub", [](QpProblem& p, double v) { p.ub(1) = v; }},
  };
  for (const Case& c : cases) {
    QpProblem p = base;
    c.poison(p, nan);
    const QpResult r = solve(p);
    EXPECT_EQ(r.status, QpStatus::InvalidInput) << c.field;
    ASSERT_NE(r.invalid_field, nullptr) << c.field;
    EXPECT_STREQ(r.invalid_field, c.field);
    EXPECT_EQ(r.x.norm(), 0.0);
  }
  QpProblem p = base;
  p.g(0) = kInf;
  EXPECT_STREQ(solve(p).invalid_field, "g");
  p = base;
  p.lb(0) = kInf;  // x >= +inf is bad data
  EXPECT_STREQ(solve(p).invalid_field, "lb");
  p = base;
  p.ub(0) = -kInf;
  EXPECT_STREQ(solve(p).invalid_field, "ub");
}

TEST(QpSolver, AsymmetricHessianAndWrongSizesAreRejected) {
  QpProblem p = makeQpProblem({2, 0, 0});
  p.H << 2, 1, 0, 2;
  QpResult r = solve(p);
  EXPECT_EQ(r.status, QpStatus::InvalidInput);
  EXPECT_STREQ(r.invalid_field, "H (not symmetric)");

  // workspace too small
  QpProblem big = makeQpProblem({3, 0, 0});
  QpWorkspace small_ws = makeQpWorkspace({2, 0, 0});
  QpResult rb = makeQpResult({3, 0, 0});
  solveQp(big, defaultQpSettings(), small_ws, rb);
  EXPECT_EQ(rb.status, QpStatus::InvalidInput);
  EXPECT_STREQ(rb.invalid_field, "workspace");

  // result of another shape
  QpWorkspace ws = makeQpWorkspace({3, 0, 0});
  QpResult wrong = makeQpResult({2, 0, 0});
  solveQp(big, defaultQpSettings(), ws, wrong);
  EXPECT_EQ(wrong.status, QpStatus::InvalidInput);
  EXPECT_STREQ(wrong.invalid_field, "result");

  // matrix of the wrong width
  QpProblem bad = makeQpProblem({2, 0, 1});
  bad.C_in = Eigen::MatrixXd::Zero(1, 3);
  EXPECT_STREQ(solve(bad).invalid_field, "C_in");

  // warm start id out of range
  const int ids[] = {99};
  EXPECT_STREQ(solve(makeQpProblem({2, 0, 0}), ids).invalid_field, "warm_active");

  // bad settings
  QpSettings s = defaultQpSettings();
  s.feasibility_tol = -1;
  EXPECT_STREQ(solve(makeQpProblem({2, 0, 0}), {}, s).invalid_field, "settings");
}

TEST(QpSolver, MaxIterationsStopsCleanly) {
  // three rows must become active: one iteration is not enough
  QpProblem p = makeQpProblem({3, 0, 3});
  p.g << 1, 1, 1;
  p.C_in = Eigen::Matrix3d::Identity();
  p.d_in << 1, 1, 1;
  QpSettings s = defaultQpSettings();
  s.max_iterations = 1;
  const QpResult r = solve(p, {}, s);
  EXPECT_EQ(r.status, QpStatus::MaxIterations);
  EXPECT_EQ(r.iterations, 1);
  s.max_iterations = 3;
  const QpResult r3 = solve(p, {}, s);
  EXPECT_EQ(r3.status, QpStatus::Optimal);
  EXPECT_EQ(r3.iterations, 3);
}

// --- degenerate cases ----------------------------------------------------------------

TEST(QpSolver, DuplicateRowsAreHarmless) {
  QpProblem p = makeQpProblem({2, 0, 3});
  p.C_in << 1, 1, 1, 1, 2, 2;  // the same half-plane three times, once scaled
  p.d_in << 2, 2, 4;
  const QpResult r = solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x(0), 1.0, 1e-13);
  EXPECT_NEAR(r.x(1), 1.0, 1e-13);
  // the three multipliers share the load: C' y = (1, 1)
  EXPECT_NEAR(r.y_in(0) + r.y_in(1) + 2.0 * r.y_in(2), 1.0, 1e-13);
  expectKkt(p, r, 1e-12);
}

TEST(QpSolver, LinearlyDependentActiveRowsAtAVertex) {
  // five rows through (1, 1) pulled from the origin side: the optimum is the vertex,
  // where only two of the dependent normals can be in the active basis
  QpProblem p = makeQpProblem({2, 0, 5});
  p.g << 3, 2;
  p.C_in << 1, 0, 0, 1, 1, 1, 2, 1, 1, 2;
  p.d_in << 1, 1, 2, 3, 3;
  const QpResult r = solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x(0), 1.0, 1e-13);
  EXPECT_NEAR(r.x(1), 1.0, 1e-13);
  EXPECT_LE(r.n_active, 2);
  expectKkt(p, r, 1e-12);
}

TEST(QpSolver, RedundantEqualitiesAreSkipped) {
  QpProblem p = makeQpProblem({3, 3, 0});
  p.A_eq << 1, 1, 0, 2, 2, 0, 1, 1, 0;  // one row three times
  p.b_eq << 1, 2, 1;
  const QpResult r = solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x(0), 0.5, 1e-14);
  EXPECT_NEAR(r.x(1), 0.5, 1e-14);
  EXPECT_NEAR(r.x(2), 0.0, 1e-14);
  EXPECT_EQ(r.n_active, 1);
  expectKkt(p, r, 1e-12);
}

TEST(QpSolver, MoreEqualitiesThanVariables) {
  // 3 consistent rows in 2 unknowns: x = (1, 2)
  QpProblem p = makeQpProblem({2, 3, 0});
  p.A_eq << 1, 0, 0, 1, 1, 1;
  p.b_eq << 1, 2, 3;
  const QpResult r = solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x(0), 1.0, 1e-13);
  EXPECT_NEAR(r.x(1), 2.0, 1e-13);
  expectKkt(p, r, 1e-12);
  p.b_eq(2) = 3.5;
  EXPECT_EQ(solve(p).status, QpStatus::Infeasible);
}

TEST(QpSolver, EqualBoundsFixAVariable) {
  QpProblem p = makeQpProblem({2, 0, 0});
  p.g << 5, -1;
  p.lb << 0.25, -kInf;
  p.ub << 0.25, kInf;
  const QpResult r = solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  EXPECT_NEAR(r.x(0), 0.25, 1e-14);
  EXPECT_NEAR(r.x(1), 1.0, 1e-14);
  expectKkt(p, r, 1e-12);
}

TEST(QpSolver, RowScalingDoesNotChangeTheSolution) {
  std::mt19937_64 rng(7);
  QpProblem p = randomFeasibleProblem(rng, {6, 1, 8});
  const QpResult r = solve(p);
  ASSERT_EQ(r.status, QpStatus::Optimal);
  QpProblem scaled = p;
  for (int j = 0; j < 8; ++j) {
    const double s = std::pow(10.0, (j % 5) * 2 - 4);  // 1e-4 .. 1e4
    scaled.C_in.row(j) *= s;
    scaled.d_in(j) *= s;
  }
  const QpResult rs = solve(scaled);
  ASSERT_EQ(rs.status, QpStatus::Optimal);
  EXPECT_LE((r.x - rs.x).lpNorm<Eigen::Infinity>(), 1e-9);
  expectKkt(scaled, rs, 1e-9);
}

// --- random problems: KKT residuals and brute force ----------------------------------

TEST(QpSolver, KktResidualsOnRandomFeasibleProblems) {
  std::mt19937_64 rng(2024);
  std::uniform_int_distribution<int> dim(1, 30);
  int solved = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = dim(rng);
    const int n_eq = std::uniform_int_distribution<int>(0, n / 2)(rng);
    const int n_in = std::uniform_int_distribution<int>(0, 2 * n)(rng);
    const QpProblem p = randomFeasibleProblem(rng, {n, n_eq, n_in});
    const QpResult r = solve(p);
    ASSERT_EQ(r.status, QpStatus::Optimal) << "trial " << trial;
    const KktResiduals k = kktResiduals(p, r);
    const double scale = 1.0 + p.g.lpNorm<Eigen::Infinity>() + p.H.lpNorm<Eigen::Infinity>();
    EXPECT_LE(k.stationarity, 1e-9 * scale) << "trial " << trial;
    EXPECT_LE(k.primal, 1e-9 * (1.0 + r.x.lpNorm<Eigen::Infinity>())) << "trial " << trial;
    EXPECT_LE(k.dual, 1e-9 * scale) << "trial " << trial;
    EXPECT_LE(k.complementarity, 1e-9 * scale) << "trial " << trial;
    EXPECT_NEAR(r.objective, 0.5 * r.x.dot(p.H * r.x) + p.g.dot(r.x),
                1e-12 * (1.0 + std::abs(r.objective)));
    ++solved;
  }
  EXPECT_EQ(solved, 400);
}

TEST(QpSolver, KktResidualsAtTheSizeLimit) {
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 3; ++trial) {
    const QpProblem p = randomFeasibleProblem(rng, {200, 40, 200}, 1e4);
    const QpResult r = solve(p);
    expectKkt(p, r, 1e-9);
  }
}

TEST(QpSolver, AgreesWithBruteForceEnumeration) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> N01(0.0, 1.0);
  int feasible = 0;
  int infeasible = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int n = 1 + trial % 3;
    const int n_eq = (trial % 7 == 0) ? 1 : 0;
    const int n_in = 1 + (trial % 5);
    // random data, not constructed to be feasible: some trials have no solution
    QpProblem p = randomFeasibleProblem(rng, {n, n_eq, n_in}, 1e2);
    for (int j = 0; j < n_in; ++j) p.d_in(j) += 0.8 * N01(rng);
    Eigen::VectorXd x_bf;
    double f_bf = 0.0;
    const bool bf_ok = bruteForceQp(p, x_bf, f_bf);
    const QpResult r = solve(p);
    if (bf_ok) {
      ++feasible;
      ASSERT_EQ(r.status, QpStatus::Optimal) << "trial " << trial;
      EXPECT_LE((r.x - x_bf).lpNorm<Eigen::Infinity>(), 1e-8 * (1.0 + x_bf.norm()))
          << "trial " << trial;
      EXPECT_NEAR(r.objective, f_bf, 1e-9 * (1.0 + std::abs(f_bf))) << "trial " << trial;
    } else {
      ++infeasible;
      EXPECT_EQ(r.status, QpStatus::Infeasible) << "trial " << trial;
    }
  }
  // the sample must exercise both outcomes
  EXPECT_GT(feasible, 100);
  EXPECT_GT(infeasible, 20);
}

// --- warm start ----------------------------------------------------------------------

TEST(QpSolver, WarmStartFromTheOptimalSetNeedsNoIteration) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const QpProblem p = randomFeasibleProblem(rng, {10, 2, 15});
    QpWorkspace ws = makeQpWorkspace(dimsOf(p));
    QpResult r = makeQpResult(dimsOf(p));
    solveQp(p, defaultQpSettings(), ws, r);
    ASSERT_EQ(r.status, QpStatus::Optimal);
    const Eigen::VectorXd x_cold = r.x;
    const int inequality_rows = r.n_active - 2;
    // warm from the result's own active set (aliasing is allowed)
    solveQp(p, defaultQpSettings(), ws, r, std::span<const int>(r.active.data(), r.n_active));
    ASSERT_EQ(r.status, QpStatus::Optimal);
    EXPECT_EQ(r.iterations, 0) << "trial " << trial;
    EXPECT_EQ(r.warm_rows_kept, inequality_rows);
    EXPECT_LE((r.x - x_cold).lpNorm<Eigen::Infinity>(), 1e-10);
    expectKkt(p, r, 1e-9);
  }
}

TEST(QpSolver, WarmStartFromAWrongSetStillFindsTheOptimum) {
  std::mt19937_64 rng(6);
  std::uniform_int_distribution<int> pick(0, 1);
  for (int trial = 0; trial < 100; ++trial) {
    const QpDims dims{8, 1, 12};
    const QpProblem p = randomFeasibleProblem(rng, dims);
    const QpResult cold = solve(p);
    ASSERT_EQ(cold.status, QpStatus::Optimal);
    // a random guess of up to n ids, including equalities and bounds
    std::vector<int> guess;
    for (int id = 0; id < constraintCount(dims) && static_cast<int>(guess.size()) < dims.n; ++id) {
      if (pick(rng)) guess.push_back(id);
    }
    const QpResult warm = solve(p, guess);
    ASSERT_EQ(warm.status, QpStatus::Optimal) << "trial " << trial;
    EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-8) << "trial " << trial;
    expectKkt(p, warm, 1e-9);
  }
}

TEST(QpSolver, WarmStartAfterASmallChangeSavesIterations) {
  std::mt19937_64 rng(8);
  std::normal_distribution<double> N01(0.0, 1.0);
  int cold_total = 0;
  int warm_total = 0;
  for (int trial = 0; trial < 50; ++trial) {
    QpProblem p = randomFeasibleProblem(rng, {20, 0, 40});
    QpWorkspace ws = makeQpWorkspace(dimsOf(p));
    QpResult prev = makeQpResult(dimsOf(p));
    solveQp(p, defaultQpSettings(), ws, prev);
    ASSERT_EQ(prev.status, QpStatus::Optimal);
    for (int i = 0; i < 20; ++i) p.g(i) += 1e-3 * N01(rng);  // next control tick
    QpResult cold = makeQpResult(dimsOf(p));
    solveQp(p, defaultQpSettings(), ws, cold);
    QpResult warm = makeQpResult(dimsOf(p));
    solveQp(p, defaultQpSettings(), ws, warm,
            std::span<const int>(prev.active.data(), prev.n_active));
    ASSERT_EQ(warm.status, QpStatus::Optimal);
    EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-9);
    cold_total += cold.iterations;
    warm_total += warm.iterations;
  }
  EXPECT_LT(warm_total * 5, cold_total) << "warm " << warm_total << " cold " << cold_total;
}

TEST(QpSolver, OneWorkspaceServesSmallerProblems) {
  std::mt19937_64 rng(12);
  QpWorkspace ws = makeQpWorkspace({12, 3, 20});
  for (int trial = 0; trial < 60; ++trial) {
    const QpDims dims{1 + trial % 12, trial % 4, trial % 21};
    const QpProblem p = randomFeasibleProblem(rng, dims);
    QpResult r = makeQpResult(dims);
    solveQp(p, defaultQpSettings(), ws, r);
    expectKkt(p, r, 1e-9);
  }
}

// --- a given Hessian factor -------------------------------------------------------

// the factored path is the same computation: the same numbers bit for bit, cold and warm
TEST(QpSolver, AGivenFactorGivesTheSameSolutionBitForBit) {
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 20; ++trial) {
    const QpDims dims{4 + 3 * trial, trial % 4, 2 * trial + 3};
    const QpProblem p = randomFeasibleProblem(rng, dims);
    QpHessianFactor f = makeQpHessianFactor(dims.n);
    ASSERT_TRUE(factorQpHessian(p.H, defaultQpSettings(), f));
    QpWorkspace ws = makeQpWorkspace(dims);
    QpResult a = makeQpResult(dims);
    QpResult b = makeQpResult(dims);
    solveQp(p, defaultQpSettings(), ws, a);
    solveQpFactored(p, f, defaultQpSettings(), ws, b);
    ASSERT_EQ(a.status, QpStatus::Optimal);
    EXPECT_EQ(b.status, a.status);
    EXPECT_EQ(b.x, a.x) << trial;
    EXPECT_EQ(b.y_in, a.y_in) << trial;
    EXPECT_EQ(b.y_eq, a.y_eq) << trial;
    EXPECT_EQ(b.iterations, a.iterations);
    // the factor is only read: warm solves from it again agree too
    QpResult c = makeQpResult(dims);
    solveQpFactored(p, f, defaultQpSettings(), ws, c,
                    std::span<const int>(a.active.data(), a.n_active));
    solveQp(p, defaultQpSettings(), ws, b, std::span<const int>(a.active.data(), a.n_active));
    EXPECT_EQ(c.x, b.x) << trial;
    EXPECT_EQ(c.iterations, 0);
  }
}

TEST(QpSolver, ABadOrMismatchedFactorIsAStatus) {
  QpProblem p = makeQpProblem({3, 0, 0});
  p.H(2, 2) = -1.0;
  QpHessianFactor f = makeQpHessianFactor(3);
  EXPECT_FALSE(factorQpHessian(p.H, defaultQpSettings(), f));
  EXPECT_FALSE(f.positive_definite);
  QpWorkspace ws = makeQpWorkspace({3, 0, 0});
  QpResult r = makeQpResult({3, 0, 0});
  solveQpFactored(p, f, defaultQpSettings(), ws, r);
  EXPECT_EQ(r.status, QpStatus::NotPositiveDefinite);
  // a factor of another size
  p.H.setIdentity();
  QpHessianFactor small = makeQpHessianFactor(2);
  ASSERT_TRUE(factorQpHessian(Eigen::MatrixXd::Identity(2, 2), defaultQpSettings(), small));
  solveQpFactored(p, small, defaultQpSettings(), ws, r);
  EXPECT_EQ(r.status, QpStatus::InvalidInput);
  EXPECT_STREQ(r.invalid_field, "factor");
  // a factor too small for the matrix is refused, not overrun
  EXPECT_FALSE(factorQpHessian(Eigen::MatrixXd::Identity(3, 3), defaultQpSettings(), small));
  EXPECT_THROW(makeQpHessianFactor(0), std::invalid_argument);
}

// a block of a larger matrix factors without a copy, like the matrix itself
TEST(QpSolver, FactorOfABlockIsTheFactorOfTheBlock) {
  std::mt19937_64 rng(4);
  const QpProblem p = randomFeasibleProblem(rng, {6, 0, 0});
  Eigen::MatrixXd big = Eigen::MatrixXd::Identity(10, 10);
  big.block(2, 2, 6, 6) = p.H;
  QpHessianFactor whole = makeQpHessianFactor(6);
  QpHessianFactor block = makeQpHessianFactor(6);
  ASSERT_TRUE(factorQpHessian(p.H, defaultQpSettings(), whole));
  ASSERT_TRUE(factorQpHessian(big.block(2, 2, 6, 6), defaultQpSettings(), block));
  EXPECT_EQ(block.J0, whole.J0);
  const Eigen::MatrixXd Ui = block.J0.triangularView<Eigen::Upper>();
  const Eigen::MatrixXd U = block.U.triangularView<Eigen::Upper>();
  EXPECT_LT((U.transpose() * U - p.H).cwiseAbs().maxCoeff(), 1e-12 * p.H.cwiseAbs().maxCoeff());
  EXPECT_LT((U * Ui - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace pushsim::control
