// Speed of the control/model algorithms on one core, for the humanoid
// (assets/humanoid/humanoid.urdf, nv = 37) and a generated tree of the same size and shape.
// Goals (issue 3): M + h + two foot Jacobians + Jdot v <= 10 us; contact-consistent forward
// dynamics with both feet <= 25 us.
// Run: build/bench/model/model_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <random>
#include <string>

#include "control/model/configuration.hpp"
#include "control/model/contact.hpp"
#include "control/model/dynamics.hpp"
#include "control/model/gravity_compensation.hpp"
#include "control/model/kinematics.hpp"
#include "control/model/mass_factorization.hpp"
#include "control/model/momentum.hpp"
#include "tests/control/model/test_models.hpp"

namespace pushsim::control {
namespace {

// one robot with a random state and its feet as contacts
struct Fixture {
  explicit Fixture(testing::TreeCase tree_case)
      : tree(std::move(tree_case)),
        data(tree.model),
        feet(makeContactSet(tree.model, tree.support)),
        feet_data(tree.model, feet),
        J_left(6, tree.model.nv),
        J_right(6, tree.model.nv) {
    std::mt19937 rng(7);
    q = testing::randomConfiguration(tree.model, rng, 0.5);
    v = testing::randomVector(tree.model.nv, rng, 1.0);
    a = testing::randomVector(tree.model.nv, rng, 1.0);
    tau = testing::randomVector(tree.model.nj, rng, 20.0);
    left = feet.contacts[0].frame;
    right = feet.contacts[1].frame;
  }
  testing::TreeCase tree;
  Data data;
  ContactSet feet;
  ContactData feet_data;
  Eigen::VectorXd q, v, a, tau;
  Eigen::MatrixXd J_left, J_right;
  int left = 0, right = 0;
};

Fixture& fixture(const std::string& name) {
  static Fixture humanoid(testing::humanoidCase());
  static Fixture generated(testing::generatedCase());
  return name == "humanoid" ? humanoid : generated;
}

void massBiasFeetJacobiansDrift(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  for (auto _ : state) {
    computeAllTerms(f.tree.model, f.data, f.q, f.v);
    frameJacobian(f.tree.model, f.data, f.left, ReferenceFrame::LocalWorldAligned, f.J_left);
    frameJacobian(f.tree.model, f.data, f.right, ReferenceFrame::LocalWorldAligned, f.J_right);
    Vector6d drift = frameJdotV(f.tree.model, f.data, f.left, ReferenceFrame::LocalWorldAligned);
    drift += frameJdotV(f.tree.model, f.data, f.right, ReferenceFrame::LocalWorldAligned);
    benchmark::DoNotOptimize(drift);
    benchmark::DoNotOptimize(f.data.M.data());
    benchmark::DoNotOptimize(f.J_left.data());
    benchmark::DoNotOptimize(f.J_right.data());
  }
}

void contactDynamicsBothFeet(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  for (auto _ : state) {
    benchmark::DoNotOptimize(contactDynamics(f.tree.model, f.data, f.feet, f.feet_data, f.q, f.v, f.tau));
    benchmark::DoNotOptimize(f.feet_data.qdd.data());
  }
}

void forwardKinematicsBench(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  for (auto _ : state) {
    forwardKinematics(f.tree.model, f.data, f.q, f.v);
    benchmark::DoNotOptimize(f.data.A_W.data());
  }
}

void crbaBench(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  for (auto _ : state) benchmark::DoNotOptimize(crba(f.tree.model, f.data, f.q).data());
}

void rneaBench(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  for (auto _ : state) benchmark::DoNotOptimize(rnea(f.tree.model, f.data, f.q, f.v, f.a).data());
}

void nonLinearEffectsBench(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  for (auto _ : state) benchmark::DoNotOptimize(nonLinearEffects(f.tree.model, f.data, f.q, f.v).data());
}

void computeAllTermsBench(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  for (auto _ : state) {
    computeAllTerms(f.tree.model, f.data, f.q, f.v);
    benchmark::DoNotOptimize(f.data.M.data());
  }
}

// forward dynamics without contacts, the sparse L^T D L way
void forwardDynamicsSparse(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  for (auto _ : state) {
    benchmark::DoNotOptimize(forwardDynamics(f.tree.model, f.data, f.q, f.v, f.tau));
    benchmark::DoNotOptimize(f.data.qdd.data());
  }
}

// factorize M and solve one right-hand side: the sparse L^T D L against Eigen's dense
// Cholesky of the same M
void massSolveSparse(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  crba(f.tree.model, f.data, f.q);
  Eigen::VectorXd x(f.tree.model.nv);
  for (auto _ : state) {
    benchmark::DoNotOptimize(factorizeMassMatrix(f.tree.model, f.data));
    x = f.a;
    solveMassInPlace(f.data, x);
    benchmark::DoNotOptimize(x.data());
  }
}

void massSolveDense(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  crba(f.tree.model, f.data, f.q);
  Eigen::LLT<Eigen::MatrixXd> llt(f.tree.model.nv);
  Eigen::VectorXd x(f.tree.model.nv);
  for (auto _ : state) {
    llt.compute(f.data.M);
    x = f.a;
    llt.solveInPlace(x);
    benchmark::DoNotOptimize(x.data());
  }
}

void factorizeBench(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  crba(f.tree.model, f.data, f.q);
  for (auto _ : state) benchmark::DoNotOptimize(factorizeMassMatrix(f.tree.model, f.data));
}

void gravityCompensationBench(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  const Eigen::Vector2d share(0.6, 0.4);
  for (auto _ : state) {
    benchmark::DoNotOptimize(gravityCompensation(f.tree.model, f.data, f.feet, f.feet_data, f.q, share));
    benchmark::DoNotOptimize(f.feet_data.tau0.data());
  }
}

void coriolisBench(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  for (auto _ : state) benchmark::DoNotOptimize(computeCoriolisMatrix(f.tree.model, f.data, f.q, f.v).data());
}

void registerAll() {
  for (const std::string name : {"humanoid", "generated"}) {
    auto reg = [&](const char* what, void (*fn)(benchmark::State&, const std::string&)) {
      benchmark::RegisterBenchmark((std::string(what) + "/" + name).c_str(), fn, name)
          ->Unit(benchmark::kMicrosecond);
    };
    reg("MassBiasFeetJacobiansJdotV", massBiasFeetJacobiansDrift);
    reg("ContactDynamicsBothFeet", contactDynamicsBothFeet);
    reg("ForwardKinematics_q_v", forwardKinematicsBench);
    reg("Crba", crbaBench);
    reg("Rnea", rneaBench);
    reg("NonLinearEffects", nonLinearEffectsBench);
    reg("ComputeAllTerms", computeAllTermsBench);
    reg("ForwardDynamicsSparseLTDL", forwardDynamicsSparse);
    reg("MassFactorizeSolveSparseLTDL", massSolveSparse);
    reg("MassFactorizeSolveDenseLLT", massSolveDense);
    reg("FactorizeMassMatrix", factorizeBench);
    reg("GravityCompensationBothFeet", gravityCompensationBench);
    reg("CoriolisMatrix", coriolisBench);
  }
}

}  // namespace
}  // namespace pushsim::control

int main(int argc, char** argv) {
  pushsim::control::registerAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
