#include "control/qp/qp_problem.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace pushsim::control {
namespace {

TEST(QpProblem, MakeSizesEverythingAndLeavesBoundsOpen) {
  const QpProblem p = makeQpProblem({3, 1, 2});
  EXPECT_EQ(p.H.rows(), 3);
  EXPECT_EQ(p.H.cols(), 3);
  EXPECT_TRUE(p.H.isIdentity());
  EXPECT_EQ(p.A_eq.rows(), 1);
  EXPECT_EQ(p.A_eq.cols(), 3);
  EXPECT_EQ(p.C_in.rows(), 2);
  EXPECT_EQ(p.d_in.size(), 2);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(p.lb(k), -std::numeric_limits<double>::infinity());
    EXPECT_EQ(p.ub(k), std::numeric_limits<double>::infinity());
  }
  const QpDims d = dimsOf(p);
  EXPECT_EQ(d.n, 3);
  EXPECT_EQ(d.n_eq, 1);
  EXPECT_EQ(d.n_in, 2);
}

TEST(QpProblem, BadSizesThrowNamingTheField) {
  try {
    makeQpProblem({0, 0, 0});
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("QpDims.n"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeQpProblem({2, -1, 0}), std::invalid_argument);
  EXPECT_THROW(makeQpResult({2, 0, -3}), std::invalid_argument);
}

TEST(QpProblem, ConstraintIdsRoundTrip) {
  const QpDims dims{4, 2, 3};
  ASSERT_EQ(constraintCount(dims), 2 + 3 + 8);
  int expected = 0;
  for (int i = 0; i < dims.n_eq; ++i, ++expected) {
    EXPECT_EQ(equalityId(dims, i), expected);
    const QpConstraintRef r = decodeConstraintId(dims, expected);
    EXPECT_EQ(r.kind, QpConstraintKind::Equality);
    EXPECT_EQ(r.index, i);
  }
  for (int j = 0; j < dims.n_in; ++j, ++expected) {
    EXPECT_EQ(inequalityId(dims, j), expected);
    const QpConstraintRef r = decodeConstraintId(dims, expected);
    EXPECT_EQ(r.kind, QpConstraintKind::Inequality);
    EXPECT_EQ(r.index, j);
  }
  for (int k = 0; k < dims.n; ++k, ++expected) {
    EXPECT_EQ(lowerBoundId(dims, k), expected);
    const QpConstraintRef r = decodeConstraintId(dims, expected);
    EXPECT_EQ(r.kind, QpConstraintKind::LowerBound);
    EXPECT_EQ(r.index, k);
  }
  for (int k = 0; k < dims.n; ++k, ++expected) {
    EXPECT_EQ(upperBoundId(dims, k), expected);
    const QpConstraintRef r = decodeConstraintId(dims, expected);
    EXPECT_EQ(r.kind, QpConstraintKind::UpperBound);
    EXPECT_EQ(r.index, k);
  }
}

TEST(QpProblem, SettingsValidationNamesTheField) {
  EXPECT_NO_THROW(validateQpSettings(defaultQpSettings()));
  QpSettings s = defaultQpSettings();
  s.feasibility_tol = std::nan("");
  try {
    validateQpSettings(s);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("feasibility_tol"), std::string::npos) << e.what();
  }
  s = defaultQpSettings();
  s.max_iterations = -1;
  EXPECT_THROW(validateQpSettings(s), std::invalid_argument);
  s = defaultQpSettings();
  s.dependency_tol = 0.0;
  EXPECT_THROW(validateQpSettings(s), std::invalid_argument);
}

TEST(QpProblem, StatusNames) {
  EXPECT_STREQ(toString(QpStatus::Optimal), "optimal");
  EXPECT_STREQ(toString(QpStatus::Infeasible), "infeasible");
  EXPECT_STREQ(toString(QpStatus::NotPositiveDefinite), "not positive definite");
  EXPECT_STREQ(toString(QpStatus::MaxIterations), "max iterations");
  EXPECT_STREQ(toString(QpStatus::InvalidInput), "invalid input");
}

TEST(QpProblem, ResultIsSizedForTheShape) {
  const QpResult r = makeQpResult({5, 2, 7});
  EXPECT_EQ(r.x.size(), 5);
  EXPECT_EQ(r.y_eq.size(), 2);
  EXPECT_EQ(r.y_in.size(), 7);
  EXPECT_EQ(r.y_bnd.size(), 5);
  EXPECT_EQ(r.active.size(), 5);
  EXPECT_EQ(r.n_active, 0);
}

}  // namespace
}  // namespace pushsim::control
