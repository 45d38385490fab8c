// The per-tick step of the LQR controllers never touches the heap (Controller::step's
// contract). This executable replaces the global allocation functions with counting ones (so
// it is its own test program): operator new/delete always, and - except under
// AddressSanitizer, which owns malloc - the malloc family too, which is where Eigen allocates.
// the replacement operator delete hands memory from the replacement operator new to free(),
// which is their contract; once inlined GCC would flag the pairing
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "control/controller/lqr_controller.hpp"
#include "control/controller/pd_diag_controller.hpp"
#include "control/model/configuration.hpp"
#include "tests/control/controller/lqr_test_support.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
void count() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
#define PUSHSIM_COUNT_MALLOC 0
#else
#define PUSHSIM_COUNT_MALLOC 1
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) noexcept {
  count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  count();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count();
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  count();
  *out = __libc_memalign(alignment, size);
  return *out == nullptr ? 12 /* ENOMEM */ : 0;
}
void free(void* p) noexcept { __libc_free(p); }
}
#endif

void* operator new(std::size_t size) {
  count();
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t alignment) {
  count();
  void* p = nullptr;
  const std::size_t a = static_cast<std::size_t>(alignment);
  if (posix_memalign(&p, a < sizeof(void*) ? sizeof(void*) : a, size == 0 ? 1 : size) != 0) {
    throw std::bad_alloc();
  }
  return p;
}
void* operator new[](std::size_t size, std::align_val_t alignment) { return operator new(size, alignment); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace pushsim::control {
namespace {

template <typename Work>
long allocationsDuring(Work&& work) {
  g_allocations.store(0);
  g_counting.store(true);
  work();
  g_counting.store(false);
  return g_allocations.load();
}

TEST(ControllerNoAllocation, TheCounterSeesHeapAllocations) {
  EXPECT_GT(allocationsDuring([] { delete new std::vector<double>(100); }), 0);
#if PUSHSIM_COUNT_MALLOC
  EXPECT_GT(allocationsDuring([] { Eigen::VectorXd x(50); x.setZero(); }), 0);
#endif
}

TEST(ControllerNoAllocation, LqrAndPdDiagStepsDoNotAllocate) {
  for (const char* which : {"stand", "sagittal"}) {
    const engine::Scenario& s = testing::shippedScenario(which);
    const Model& model = *s.model;
    const ControllerContext ctx = testing::contextOf(s);
    std::vector<std::unique_ptr<Controller>> controllers;
    controllers.push_back(std::make_unique<LqrController>(ctx, LqrCost::Momentum, s.controller.params));
    controllers.push_back(std::make_unique<LqrController>(
        ctx, LqrCost::Plain, defaultParams(lqrParamSpecs(LqrCost::Plain), model.nj)));
    controllers.push_back(std::make_unique<PdDiagController>(ctx, s.controller.params));
    Sensors sensors;
    sensors.q = s.q0;
    sensors.q[7 + 3] += 0.02;
    sensors.v = Eigen::VectorXd::Constant(model.nv, 0.01);
    Command cmd;
    cmd.tau.resize(model.nj);
    for (auto& c : controllers) {
      c->step(sensors, cmd);  // warm-up outside the count
      const long n = allocationsDuring([&] {
        for (int k = 0; k < 100; ++k) {
          sensors.t = 1.0 + 0.001 * k;
          c->step(sensors, cmd);
        }
      });
      EXPECT_EQ(n, 0) << c->type() << " on " << which;
      EXPECT_TRUE(cmd.tau.allFinite());
    }
  }
}

}  // namespace
}  // namespace pushsim::control
