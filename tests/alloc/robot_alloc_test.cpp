// No heap allocation in the per-step robot calls: operator new and malloc are counted in this test program
// (glibc's __libc_malloc behind the counters) and must not move across repeated calls after the first.
// Not built with AddressSanitizer, which owns malloc itself.
#include <gtest/gtest.h>

#include "tests/support/alloc_guard.hpp"

#include "tests/robot/robot_test_helpers.hpp"

namespace blocksim::robot {
namespace {

TEST(Allocation, PerStepCallsDoNotAllocate) {
#if !BLOCKSIM_ALLOCATIONS_COUNTED
  GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
#else
  const RobotModel& full = testing::puma560();
  const RobotModel arm3 = reduced(full, 3, VectorJ::Zero(3));
  std::mt19937 rng(1);
  for (const RobotModel* m : {&full, &arm3}) {
    const int n = m->n;
    Workspace ws;
    const VectorJ q = testing::random_q(rng, n), qd = testing::random_q(rng, n),
                  qdd = testing::random_q(rng, n);
    double buf[6] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
    const Eigen::Map<const Eigen::VectorXd> port(buf, n);  // what a block hands in
    VectorJ out;
    double sink = 0;
    auto calls = [&] {
      sink += rne(*m, ws, q, qd, qdd).sum();
      sink += rne(*m, ws, port, port, port).sum();
      sink += gravload(*m, ws, q).sum();
      sink += coriolis(*m, ws, q, qd).sum();
      sink += nonlinear(*m, ws, port, qd).sum();
      sink += friction(*m, qd).sum();
      sink += inertia(*m, ws, q).sum();
      sink += fdyn(*m, ws, q, qd, qdd, out) ? out.sum() : 0.0;
      sink += fkine(*m, q).sum();
      sink += jacob0(*m, port).sum();
      sink += ikine_dls(*m, fkine(*m, q), qd).q.sum();
      if (n == 6) sink += ikine_puma(*m, fkine(*m, q), PumaConfig{}).q.sum();
    };
    calls();  // first call may set up anything lazily
    const ::blocksim::testing::AllocationCounter counter;
    for (int k = 0; k < 100; ++k) calls();
    EXPECT_EQ(counter.count(), 0) << m->name;
    EXPECT_TRUE(std::isfinite(sink));
  }
#endif
}

}  // namespace
}  // namespace blocksim::robot
