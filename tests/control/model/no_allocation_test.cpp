// Every control/model algorithm runs without touching the heap once Data and ContactData
// exist.
// Its executable links tests/support/counting_allocator.cpp, which counts heap allocations.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "control/model/configuration.hpp"
#include "control/model/contact.hpp"
#include "control/model/dynamics.hpp"
#include "control/model/gravity_compensation.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/mass_factorization.hpp"
#include "control/model/momentum.hpp"
#include "tests/control/model/test_models.hpp"
#include "tests/support/counting_allocator.hpp"

namespace pushsim::control {
namespace {

using pushsim::testing::allocationsDuring;

TEST(NoAllocation, TheCounterSeesHeapAllocations) {
  std::vector<double>* grown = nullptr;
  EXPECT_GT(allocationsDuring([&] {
              grown = new std::vector<double>(100);
              grown->resize(1000);
            }),
            0);
  delete grown;
#if PUSHSIM_COUNT_MALLOC
  Eigen::VectorXd* x = nullptr;
  EXPECT_EQ(allocationsDuring([&] { x = new (std::malloc(sizeof(Eigen::VectorXd))) Eigen::VectorXd(50); }), 2);
  x->~Matrix();
  std::free(x);
#endif
}

class NoAllocationTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { tree_ = testing::loadCase(GetParam()); }
  testing::TreeCase tree_;
};

TEST_P(NoAllocationTest, AlgorithmsDoNotAllocateOnceDataIsBuilt) {
  const Model& model = tree_.model;
  Data data(model);
  const ContactSet support = makeContactSet(model, tree_.support);
  const ContactSet mixed = makeContactSet(model, tree_.mixed);
  ContactData support_data(model, support);
  ContactData mixed_data(model, mixed);
  std::mt19937 rng(70);
  const Eigen::VectorXd q = testing::randomConfiguration(model, rng);
  const Eigen::VectorXd v = testing::randomVector(model.nv, rng);
  const Eigen::VectorXd a = testing::randomVector(model.nv, rng);
  const Eigen::VectorXd tau = testing::randomVector(model.nj, rng, 10.0);
  const Eigen::VectorXd f = testing::randomVector(model.nv, rng, 10.0);
  const Eigen::Vector2d share(0.6, 0.4);
  Eigen::VectorXd q_out(model.nq), v_out(model.nv), x(model.nv);
  Eigen::MatrixXd J6(6, model.nv), J3(3, model.nv);
  const int frame = support.contacts[0].frame;
  const int body = model.frames[frame].body;
  const Eigen::Vector3d p_B(0.01, 0.02, -0.03);
  Vector6d sink6 = Vector6d::Zero();
  Eigen::Vector3d sink3 = Eigen::Vector3d::Zero();
  bool ok = true;

  auto tick = [&] {
    neutral(model, q_out);
    integrate(model, q, v, 0.01, q_out);
    normalizeConfiguration(model, q_out);
    difference(model, q, q_out, v_out);
    forwardKinematics(model, data, q);
    forwardKinematics(model, data, q, v);
    updateFramePlacements(model, data);
    sink3 += framePlacement(model, data, frame).translation();
    frameJacobian(model, data, frame, ReferenceFrame::LocalWorldAligned, J6);
    frameJacobian(model, data, frame, ReferenceFrame::Local, J6);
    sink6 += frameVelocity(model, data, frame, ReferenceFrame::Local);
    sink6 += frameJdotV(model, data, frame, ReferenceFrame::LocalWorldAligned);
    pointJacobian(model, data, body, p_B, J3);
    sink3 += pointVelocity(model, data, body, p_B) + pointJdotV(model, data, body, p_B);
    crba(model, data, q);
    rnea(model, data, q, v, a);
    nonLinearEffects(model, data, q, v);
    computeGeneralizedGravity(model, data, q);
    computeAllTerms(model, data, q, v);
    computeCoriolisMatrix(model, data, q, v);
    ok &= factorizeMassMatrix(model, data);
    x = f;
    solveMassInPlace(data, x);
    ok &= forwardDynamics(model, data, q, v, tau);
    ok &= forwardDynamicsGeneralized(model, data, q, v, f);
    sink3 += centerOfMass(model, data, q);
    jacobianCenterOfMass(model, data, q);
    computeCentroidalMomentumMatrix(model, data, q);
    computeCentroidalDynamics(model, data, q, v);
    contactJacobian(model, data, support, support_data);
    contactJdotV(model, data, support, support_data);
    ok &= contactDynamics(model, data, support, support_data, q, v, tau);
    ok &= contactDynamics(model, data, mixed, mixed_data, q, v, tau);
    ok &= gravityCompensation(model, data, support, support_data, q, share).feasible;
    ok &= gravityCompensation(model, data, mixed, mixed_data, q, share).feasible;
  };
  tick();  // a first tick outside the count, so that nothing lazy hides
  EXPECT_EQ(allocationsDuring(tick), 0);
  EXPECT_TRUE(ok);
  EXPECT_TRUE(sink6.allFinite() && sink3.allFinite());
}

INSTANTIATE_TEST_SUITE_P(Trees, NoAllocationTest, ::testing::Values("arm", "generated", "humanoid"));

}  // namespace
}  // namespace pushsim::control
