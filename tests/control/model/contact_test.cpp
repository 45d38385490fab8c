#include "control/model/contact.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "control/model/configuration.hpp"
#include "control/model/dynamics.hpp"
#include "control/model/kinematics.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

class ContactTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { tree_ = testing::loadCase(GetParam()); }
  testing::TreeCase tree_;
};

TEST_P(ContactTest, SetStacksRowsAndRejectsBadFrames) {
  const Model& model = tree_.model;
  const ContactSet set = makeContactSet(model, tree_.mixed);
  ASSERT_EQ(set.contacts.size(), 2u);
  EXPECT_EQ(set.rows, 9);
  EXPECT_EQ(set.contacts[0].row, 0);
  EXPECT_EQ(set.contacts[1].row, 6);
  EXPECT_EQ(set.contacts[1].rows, 3);
  try {
    makeContactSet(model, {{"no_such_frame", ContactType::Flat}});
    ADD_FAILURE() << "unknown frame accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_frame"), std::string::npos);
  }
  EXPECT_THROW(makeContactSet(model, {tree_.mixed[0], tree_.mixed[0]}), std::invalid_argument);
  // data for one set refuses another
  const ContactSet other = makeContactSet(model, tree_.support);
  ContactData cdata(model, other);
  Data data(model);
  forwardKinematics(model, data, neutral(model));
  EXPECT_THROW(contactJacobian(model, data, set, cdata), std::invalid_argument);
}

TEST_P(ContactTest, StackedJacobianAndDriftAreTheFrameOnes) {
  const Model& model = tree_.model;
  Data data(model);
  const ContactSet set = makeContactSet(model, tree_.mixed);
  ContactData cdata(model, set);
  std::mt19937 rng(50);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
  const Eigen::VectorXd v = testing::randomVector(model.nv, rng, 2.0);
  forwardKinematics(model, data, q, v);
  contactJacobian(model, data, set, cdata);
  contactJdotV(model, data, set, cdata);
  for (const Contact& c : set.contacts) {
    Eigen::MatrixXd J(6, model.nv);
    frameJacobian(model, data, c.frame, ReferenceFrame::LocalWorldAligned, J);
    EXPECT_LT((cdata.Jc.middleRows(c.row, c.rows) - J.topRows(c.rows)).norm(), 1e-14);
    const Vector6d a = frameJdotV(model, data, c.frame, ReferenceFrame::LocalWorldAligned);
    for (int r = 0; r < c.rows; ++r) EXPECT_NEAR(cdata.Jcdot_v[c.row + r], a[r], 1e-14);
  }
}

TEST_P(ContactTest, ForwardDynamicsHoldsTheContactsAndMatchesTheKktSystem) {
  const Model& model = tree_.model;
  Data data(model);
  std::mt19937 rng(51);
  for (const auto& defs : {tree_.support, tree_.mixed}) {
    const ContactSet set = makeContactSet(model, defs);
    ContactData cdata(model, set);
    for (int trial = 0; trial < 3; ++trial) {
      const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
      const Eigen::VectorXd v = testing::randomVector(model.nv, rng, 2.0);
      const Eigen::VectorXd tau = testing::randomVector(model.nj, rng, 30.0);
      ASSERT_TRUE(contactDynamics(model, data, set, cdata, q, v, tau));
      // the constraint accelerations vanish (eq. 3.4)
      const Eigen::VectorXd constraint = cdata.Jc * cdata.qdd + cdata.Jcdot_v;
      EXPECT_LT(constraint.norm(), 1e-9 * (1.0 + cdata.Jcdot_v.norm())) << trial;
      // the equations of motion hold with those forces (eq. 3.1)
      Eigen::VectorXd St_tau = Eigen::VectorXd::Zero(model.nv);
      St_tau.tail(model.nj) = tau;
      const Eigen::VectorXd residual = data.M * cdata.qdd + data.h - St_tau - cdata.Jc.transpose() * cdata.fc;
      EXPECT_LT(residual.norm(), 1e-9 * (data.h.norm() + tau.norm())) << trial;
      // and agree with a dense solve of [[M, -Jc^T], [Jc, 0]] [qdd; fc] = [S^T tau - h; -Jcdot v]
      const int n = model.nv;
      const int m = set.rows;
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
      K.topLeftCorner(n, n) = data.M;
      K.topRightCorner(n, m) = -cdata.Jc.transpose();
      K.bottomLeftCorner(m, n) = cdata.Jc;
      Eigen::VectorXd rhs(n + m);
      rhs.head(n) = St_tau - data.h;
      rhs.tail(m) = -cdata.Jcdot_v;
      const Eigen::VectorXd x = K.fullPivLu().solve(rhs);
      EXPECT_LT((x.head(n) - cdata.qdd).norm(), 1e-8 * (1.0 + x.head(n).norm())) << trial;
      EXPECT_LT((x.tail(m) - cdata.fc).norm(), 1e-8 * (1.0 + x.tail(m).norm())) << trial;
    }
  }
}

TEST_P(ContactTest, NoContactsIsTheFreeDynamics) {
  const Model& model = tree_.model;
  Data data(model), free(model);
  const ContactSet set = makeContactSet(model, {});
  ContactData cdata(model, set);
  std::mt19937 rng(52);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng, 3.0);
  const Eigen::VectorXd v = testing::randomVector(model.nv, rng, 2.0);
  const Eigen::VectorXd tau = testing::randomVector(model.nj, rng, 30.0);
  ASSERT_TRUE(contactDynamics(model, data, set, cdata, q, v, tau));
  ASSERT_TRUE(forwardDynamics(model, free, q, v, tau));
  EXPECT_LT((cdata.qdd - free.qdd).norm(), 1e-12 * (1.0 + free.qdd.norm()));
}

TEST_P(ContactTest, RedundantContactsAreReported) {
  const Model& model = tree_.model;
  Data data(model);
  const ContactSet set = makeContactSet(model, tree_.redundant);
  ContactData cdata(model, set);
  std::mt19937 rng(53);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng);
  const int warnings = data.numeric_warnings;
  EXPECT_FALSE(contactDynamics(model, data, set, cdata, q, Eigen::VectorXd::Zero(model.nv),
                               Eigen::VectorXd::Zero(model.nj)));
  EXPECT_EQ(data.numeric_warnings, warnings + 1);
}

INSTANTIATE_TEST_SUITE_P(Trees, ContactTest, ::testing::Values("arm", "generated", "humanoid"));

}  // namespace
}  // namespace pushsim::control
