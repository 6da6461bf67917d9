// No heap allocation in the controllers' per-step calls (outputs, derivatives), model-based ones included:
// malloc and operator new are counted in this test program (glibc's __libc_malloc behind the counters) and
// must not move across repeated calls. Not built with AddressSanitizer, which owns malloc itself.
#include <gtest/gtest.h>

#include "tests/support/alloc_guard.hpp"

#include "tests/blocks/control/control_test_helpers.hpp"

namespace blocksim::testing {
namespace {

TEST(ControllerAllocation, OutputsAndDerivativesDoNotAllocate) {
#if !BLOCKSIM_ALLOCATIONS_COUNTED
  GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
#else
  const std::string puma = puma560_path();
  const std::vector<std::pair<std::string, std::string> > cases = {
      {"pid", "{kp: 10, ki: 2, kd: 1, tau_max: 5}"},
      {"pid", "{kp: 10, kd: 1, derivative: measured, gravity_model: '" + puma + "'}"},
      {"smc", "{model: '" + puma + "', lambda: 5, k: 50, phi: 0.05, tau_max: 100, output_s: true}"},
      {"ismc", "{model: '" + puma + "', lambda: 5, k: 50, phi: 0, rigid: true, payload: 1}"},
      {"computed_torque", "{model: '" + puma + "', kp: 100, kd: 20, mass_scale: 1.2}"},
  };
  for (const auto& [type, params] : cases) {
    auto block = make_block(type, params);
    std::vector<int> widths(block->input_ports().size(), 3);
    BlockHarness h(std::move(block), widths);
    for (size_t i = 0; i < widths.size(); ++i)
      h.set_input(static_cast<int>(i), {0.1 * static_cast<double>(i + 1), -0.2, 0.3});
    double sink = 0;
    auto calls = [&](double t) {
      sink += h.outputs(t)[0];
      for (double v : h.derivatives(t)) sink += v;
    };
    calls(0);
    const ::blocksim::testing::AllocationCounter counter;
    for (int k = 1; k <= 100; ++k) calls(1e-3 * k);
    EXPECT_EQ(counter.count(), 0) << type << " " << params;
    EXPECT_TRUE(std::isfinite(sink));
  }
#endif
}

// pid_controller, continuous and discrete (with a period): outputs, derivatives and update per step.
TEST(ControllerAllocation, PidControllerStepsDoNotAllocate) {
#if !BLOCKSIM_ALLOCATIONS_COUNTED
  GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
#else
  const char* params =
      "{p: 2, i: 1, d: 0.1, n: 50, u_min: -1, u_max: 1, anti_windup: back_calculation, "
      "integrator_method: trapezoidal, filter_method: backward_euler}";
  for (const double period : {0.0, 1e-3}) {
    BlockHarness h(make_block("pid_controller", params), {3, 3}, period);
    h.set_input(0, {0.1, -0.2, 0.3});
    h.set_input(1, {0.5, 0.0, -0.4});
    // The harness's zero_crossings() returns a new vector, so the surfaces are computed once, outside the
    // count; the block's own zero_crossings() only writes into the engine's buffer.
    double sink = h.zero_crossings(0).at(0);
    auto calls = [&](double t) {
      sink += h.outputs(t)[0];
      for (double v : h.derivatives(t)) sink += v;
      h.update(t);
    };
    calls(0);
    const ::blocksim::testing::AllocationCounter counter;
    for (int k = 1; k <= 100; ++k) calls(1e-3 * k);
    EXPECT_EQ(counter.count(), 0) << "period " << period;
    EXPECT_TRUE(std::isfinite(sink));
  }
#endif
}

}  // namespace
}  // namespace blocksim::testing
