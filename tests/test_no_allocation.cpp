// The per-tick hot path allocates nothing after warm-up: the step with its derivatives,
// whole body and subsystem. malloc is interposed (glibc) to count every allocation,
// including Eigen's.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <dwmpc/algorithms/euler_step.hpp>

#include "test_helpers.hpp"

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);

namespace {
std::atomic<long> g_allocations{0};
}

extern "C" void* malloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t a, std::size_t b) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(a, b);
}
extern "C" void* realloc(void* p, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}

using namespace dwmpc;

TEST(NoAllocation, EulerStepAfterWarmUp) {
  const RobotModel model = loadUrdf(test::robotPath("quadruped_arm"));
  RobotData data(model);
  std::vector<int> feet;
  for (const char* f : {"FL_foot", "FR_foot", "RL_foot", "RR_foot"}) feet.push_back(model.frameId(f));
  std::vector<int> front;
  for (int j = 0; j < model.nj; ++j)
    if (model.bodies[j + 1].joint_name.rfind("F", 0) == 0) front.push_back(j);
  EulerStep whole(model, feet);
  EulerStep sub(model, feet, front, {0, 1});
  std::mt19937 rng(31);
  const VecX q = model.randomConfiguration(rng), v = test::randomVector(rng, model.nv);
  const VecX tau = test::randomVector(rng, model.nj), tau_front = test::randomVector(rng, 6);
  const VecX lambda = test::randomVector(rng, 12, 30.0), a_other = test::randomVector(rng, model.nv);
  ASSERT_TRUE(whole.compute(data, q, v, tau, lambda, VecX(), 0.01, true));  // warm-up
  ASSERT_TRUE(sub.compute(data, q, v, tau_front, lambda, a_other, 0.01, true));
  const VecX none;
  const long before = g_allocations.load();
  for (int i = 0; i < 10; ++i) {
    whole.compute(data, q, v, tau, lambda, none, 0.01, true);
    whole.compute(data, q, v, tau, lambda, none, 0.01, false);
    sub.compute(data, q, v, tau_front, lambda, a_other, 0.01, true);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(NoAllocation, CounterSeesAllocations) {
  // The interposed malloc must see Eigen's heap use, or the test above proves nothing.
  const long before = g_allocations.load();
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1000);
  EXPECT_GT(g_allocations.load() - before, 0);
  EXPECT_EQ(x.sum(), 1000.0);
}
