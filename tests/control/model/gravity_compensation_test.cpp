#include "control/model/gravity_compensation.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "control/model/configuration.hpp"
#include "control/model/dynamics.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/momentum.hpp"
#include "tests/control/model/postures.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

class GravityCompensationTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    tree_ = testing::loadCase(GetParam());
    const Model& model = tree_.model;
    if (tree_.name == "humanoid") {
      // the real robot's standing posture: soles flat on the ground, z = 0
      q_ = testing::loadHumanoidPostures(model).at("stand").q;
    } else {
      // any posture does for the algebra; this one has the generated robot's soles level
      q_ = neutral(model);
      q_[2] = 0.9;
      if (tree_.name == "arm") {
        std::mt19937 rng(60);
        q_.tail(model.nj) = testing::randomVector(model.nj, rng, 1.0);
      }
    }
  }

  // largest |entry| of the base rows of g - Jc^T fc0, which the joints cannot supply
  double baseImbalance(const Data& data, const ContactData& cdata) const {
    return (data.g - cdata.Jc.transpose() * cdata.fc0).head<6>().cwiseAbs().maxCoeff();
  }

  testing::TreeCase tree_;
  Eigen::VectorXd q_;
};

TEST_P(GravityCompensationTest, HoldsThePostureWithTheRequestedLoads) {
  const Model& model = tree_.model;
  Data data(model);
  const ContactSet set = makeContactSet(model, tree_.support);
  ContactData cdata(model, set);
  const double weight = model.total_mass * model.gravity_W.norm();
  for (const Eigen::Vector2d& share : {Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.8, 0.2),
                                      Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(1.0, 0.0)}) {
    const GravityCompensationResult result = gravityCompensation(model, data, set, cdata, q_, share);
    // a point contact alone cannot hold a posture whose CoM is not above it
    bool point_alone = false;
    for (int i = 0; i < 2; ++i) {
      point_alone |= share[i] == 1.0 && set.contacts[i].type == ContactType::Point;
    }
    if (point_alone) {
      EXPECT_FALSE(result.feasible) << share.transpose();
      continue;
    }
    ASSERT_TRUE(result.feasible) << share.transpose();
    EXPECT_LT(result.residual, 1e-9 * weight);
    EXPECT_LT(baseImbalance(data, cdata), 1e-9 * weight);
    const Eigen::VectorXd tau0 = cdata.tau0;
    const Eigen::VectorXd fc0 = cdata.fc0;
    for (int i = 0; i < 2; ++i) {
      const Contact& c = set.contacts[i];
      EXPECT_NEAR(fc0[c.row + 2], share[i] * weight, 1e-9 * weight);
      if (share[i] == 0.0) {
        EXPECT_EQ(fc0.segment(c.row, c.rows).norm(), 0.0);
      }
    }
    // at rest with tau0 the contact-consistent dynamics give qdd = 0 and fc = fc0
    ASSERT_TRUE(contactDynamics(model, data, set, cdata, q_, Eigen::VectorXd::Zero(model.nv), tau0));
    EXPECT_LT(cdata.qdd.norm(), 1e-9) << share.transpose();
    EXPECT_LT((cdata.fc - fc0).norm(), 1e-8 * weight) << share.transpose();
  }
}

TEST_P(GravityCompensationTest, ForcesMinimiseTheDocumentedObjective) {
  // optimality of min sum (|f|^2 + |n|^2 / L^2) / load^2 subject to A fc = b: the weighted
  // forces W fc0 are orthogonal to every feasible direction (the null space of A)
  const Model& model = tree_.model;
  Data data(model);
  const ContactSet set = makeContactSet(model, tree_.support);
  ContactData cdata(model, set);
  GravityCompensationDef def;
  def.cop_length = 0.08;
  const Eigen::Vector2d share(0.7, 0.3);
  ASSERT_TRUE(gravityCompensation(model, data, set, cdata, q_, share, def).feasible);
  const double weight = model.total_mass * model.gravity_W.norm();
  const int m = set.rows;
  Eigen::MatrixXd A(6 + 2, m);
  A.topRows(6) = cdata.Jc.leftCols(6).transpose();
  A.bottomRows(2).setZero();
  Eigen::VectorXd W(m);
  for (int i = 0; i < 2; ++i) {
    const Contact& c = set.contacts[i];
    A(6 + i, c.row + 2) = 1.0;  // gravity is along -z
    const double load = share[i] * weight;
    W.segment(c.row, 3).setConstant(1.0 / (load * load));
    if (c.type == ContactType::Flat) {
      W.segment(c.row + 3, 3).setConstant(1.0 / (load * load * def.cop_length * def.cop_length));
    }
  }
  const Eigen::MatrixXd N = A.fullPivLu().kernel();
  ASSERT_EQ(N.cols(), m - 7);
  const Eigen::VectorXd gradient = W.asDiagonal() * cdata.fc0;
  EXPECT_LT((N.transpose() * gradient).norm(), 1e-10 * gradient.norm() * N.norm());
}

TEST_P(GravityCompensationTest, MixedFlatAndPointContactsHoldThePosture) {
  const Model& model = tree_.model;
  Data data(model);
  const ContactSet set = makeContactSet(model, tree_.mixed);
  ContactData cdata(model, set);
  const GravityCompensationResult result =
      gravityCompensation(model, data, set, cdata, q_, Eigen::Vector2d(0.9, 0.1));
  ASSERT_TRUE(result.feasible);
  const Eigen::VectorXd tau0 = cdata.tau0;
  ASSERT_TRUE(contactDynamics(model, data, set, cdata, q_, Eigen::VectorXd::Zero(model.nv), tau0));
  EXPECT_LT(cdata.qdd.norm(), 1e-9);
}

TEST_P(GravityCompensationTest, SinglePointContactAwayFromTheComIsInfeasible) {
  const Model& model = tree_.model;
  Data data(model);
  const ContactSet set = makeContactSet(model, {{tree_.support[0].frame, ContactType::Point}});
  ContactData cdata(model, set);
  const GravityCompensationResult result =
      gravityCompensation(model, data, set, cdata, q_, Eigen::VectorXd::Ones(1));
  EXPECT_FALSE(result.feasible);
  EXPECT_GT(result.residual, 1e-3);
}

TEST_P(GravityCompensationTest, BadSharesThrow) {
  const Model& model = tree_.model;
  Data data(model);
  const ContactSet set = makeContactSet(model, tree_.support);
  ContactData cdata(model, set);
  EXPECT_THROW(gravityCompensation(model, data, set, cdata, q_, Eigen::Vector2d(0.5, 0.6)),
               std::invalid_argument);
  EXPECT_THROW(gravityCompensation(model, data, set, cdata, q_, Eigen::Vector2d(1.5, -0.5)),
               std::invalid_argument);
  EXPECT_THROW(gravityCompensation(model, data, set, cdata, q_, Eigen::VectorXd::Ones(1)),
               std::invalid_argument);
  GravityCompensationDef def;
  def.cop_length = 0.0;
  EXPECT_THROW(gravityCompensation(model, data, set, cdata, q_, Eigen::Vector2d(0.5, 0.5), def),
               std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Trees, GravityCompensationTest, ::testing::Values("arm", "generated", "humanoid"));

// the centre of pressure of all contact forces of feet flat on the ground lies under the CoM
// (static balance), whatever the split between the feet
void expectZmpUnderCom(const Model& model, const Eigen::VectorXd& q, const std::vector<ContactDef>& feet,
                       const Eigen::VectorXd& share) {
  Data data(model);
  const ContactSet set = makeContactSet(model, feet);
  ContactData cdata(model, set);
  ASSERT_TRUE(gravityCompensation(model, data, set, cdata, q, share).feasible);
  forwardKinematics(model, data, q);
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
  double fz_sum = 0.0;
  for (const Contact& c : set.contacts) {
    const Eigen::Isometry3d X = framePlacement(model, data, c.frame);
    ASSERT_LT((X.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-9) << "sole not flat";
    const Vector6d w = cdata.fc0.segment<6>(c.row);
    const double fz = w[2];
    if (fz == 0.0) continue;
    // CoP offset from the sole origin: n = d x f with d in the ground plane
    const Eigen::Vector2d cop(X.translation().x() - w[4] / fz, X.translation().y() + w[3] / fz);
    zmp += fz * cop;
    fz_sum += fz;
  }
  zmp /= fz_sum;
  const Eigen::Vector3d com = centerOfMass(model, data, q);
  EXPECT_LT((zmp - com.head<2>()).norm(), 1e-9) << share.transpose();
}

TEST(GravityCompensationPhysics, CentreOfPressureIsUnderTheComForEverySplit) {
  const testing::TreeCase humanoid = testing::humanoidCase();
  const auto postures = testing::loadHumanoidPostures(humanoid.model);
  for (const Eigen::Vector2d& share : {Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.25, 0.75)}) {
    expectZmpUnderCom(humanoid.model, postures.at("stand").q, humanoid.support, share);
  }
  expectZmpUnderCom(humanoid.model, postures.at("one_foot_left").q,
                    {{"l_sole", ContactType::Flat}}, Eigen::VectorXd::Ones(1));
  expectZmpUnderCom(humanoid.model, postures.at("one_foot_right").q,
                    {{"r_sole", ContactType::Flat}}, Eigen::VectorXd::Ones(1));
  const testing::TreeCase generated = testing::generatedCase();
  Eigen::VectorXd q = neutral(generated.model);
  q[2] = 0.9;
  expectZmpUnderCom(generated.model, q, generated.support, Eigen::Vector2d(0.6, 0.4));
}

TEST(GravityCompensationPhysics, StandingSymmetricallyOnBothFeetKeepsEachCopNearItsSole) {
  // stand: CoM midway between the soles and over them in x, so an even split needs no
  // moment at either sole (CoP at the sole origins) up to the posture's own asymmetry
  const testing::TreeCase humanoid = testing::humanoidCase();
  const Model& model = humanoid.model;
  const Eigen::VectorXd q = testing::loadHumanoidPostures(model).at("stand").q;
  Data data(model);
  const ContactSet set = makeContactSet(model, humanoid.support);
  ContactData cdata(model, set);
  ASSERT_TRUE(gravityCompensation(model, data, set, cdata, q, Eigen::Vector2d(0.5, 0.5)).feasible);
  const Eigen::Vector3d com = centerOfMass(model, data, q);
  forwardKinematics(model, data, q);
  for (const Contact& c : set.contacts) {
    const Vector6d w = cdata.fc0.segment<6>(c.row);
    const Eigen::Vector3d p = framePlacement(model, data, c.frame).translation();
    // the x offset of the CoP equals the CoM's x offset from the sole (both feet share it)
    EXPECT_NEAR(-w[4] / w[2], com.x() - p.x(), 1e-9);
    EXPECT_NEAR(w[3] / w[2], 0.0, 1e-6 + std::abs(com.y()));
  }
}

}  // namespace
}  // namespace pushsim::control
