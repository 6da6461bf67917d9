// A block whose outputs are partly computed from its states alone (OutputPort::feedthrough false) and partly
// from a feedthrough input: robot_dynamics, whose q and qd read the states and whose tau_applied reads tau. A
// continuous controller -> plant -> controller loop through it is no algebraic loop, and tau_applied is the
// clamped command of the same evaluation (logged at the same time stamp, not one stage late).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::TempDir;

// A link turning about the vertical (no gravity torque): M = 0.05 + 2 * 0.25^2 + 10^2 * 1e-3 = 0.275, with a
// drive limit of 2 N m and no encoder.
const char* kLink = R"(name: flat_link
gravity: [0, 0, -9.81]
links:
  - {a: 0.5, alpha: 0, d: 0, mass: 2, com: [-0.25, 0, 0], inertia: [0.05, 0.05, 0.05, 0, 0, 0], Jm: 1.0e-3, G: 10,
     tau_max: 2}
)";

const char* kLoop = R"(name: plant_loop
solver: {method: rk4, t_end: 3.0, dt: 0.001, log_dt: 0.01}
blocks:
  - {name: ref,   type: constant, params: {value: 1.0}}
  - {name: ctrl,  type: pid, params: {kp: 20, kd: 4, derivative: measured}}
  - {name: arm,   type: robot_dynamics, params: {model: flat_link}}
  - {name: scope, type: scope, params: {file: tau.csv, labels: [tau, applied, q]}}
  - {name: enc,   type: terminator}
connections:
  - ref -> ctrl.ref
  - arm.q -> ctrl.q
  - arm.qd -> ctrl.qd
  - ctrl -> arm.tau
  - ctrl -> scope.u1
  - arm.tau_applied -> scope.u2
  - arm.q -> scope.u3
  - arm.q_enc -> enc
)";

TEST(StateOutputLoop, ControllerLoopThroughThePlantCompiles) {
  TempDir dir;
  dir.write("robots/flat_link.yaml", kLink);
  auto d = testing::load_text(dir, kLoop);
  const int arm = d->find_block("arm"), ctrl = d->find_block("ctrl");
  ASSERT_GE(arm, 0);
  // The order says what runs: the plant's EarlyOutputs entry (q, qd) before the controller, its LateOutputs
  // entry (tau_applied) after it; every other block has one entry, Outputs.
  const auto& order = d->order();
  const auto at = [&](int b, Phase phase) {
    return std::find(order.begin(), order.end(), OrderEntry{static_cast<size_t>(b), phase});
  };
  ASSERT_NE(at(arm, Phase::EarlyOutputs), order.end());
  ASSERT_NE(at(arm, Phase::LateOutputs), order.end());
  EXPECT_EQ(at(arm, Phase::Outputs), order.end());
  EXPECT_LT(at(arm, Phase::EarlyOutputs), at(ctrl, Phase::Outputs));
  EXPECT_LT(at(ctrl, Phase::Outputs), at(arm, Phase::LateOutputs));
  ASSERT_EQ(order.size(), static_cast<size_t>(d->num_blocks()) + 1);
  for (int b = 0; b < d->num_blocks(); ++b) {
    if (b == arm) continue;
    EXPECT_NE(at(b, Phase::Outputs), order.end()) << d->block(static_cast<size_t>(b)).name;
  }
  EXPECT_TRUE(d->warnings().empty());
}

TEST(StateOutputLoop, AppliedTorqueIsTheClampedCommandAtTheSameTime) {
  TempDir dir;
  dir.write("robots/flat_link.yaml", kLink);
  auto d = testing::load_text(dir, kLoop);
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto tau = testing::column(ctx, "scope", "tau"), applied = testing::column(ctx, "scope", "applied");
  ASSERT_EQ(tau.size(), 301u);
  int saturated = 0, free = 0;
  for (size_t k = 0; k < tau.size(); ++k) {
    EXPECT_EQ(applied[k], std::clamp(tau[k], -2.0, 2.0)) << "row " << k;
    (std::abs(tau[k]) > 2 ? saturated : free) += 1;
  }
  EXPECT_DOUBLE_EQ(tau[0], 20.0);  // Kp (r - q0) at t = 0: far over the limit
  EXPECT_GT(saturated, 5);         // both regimes are really exercised
  EXPECT_GT(free, 5);
  // The arm obeys its drive: q'' = 2 / 0.275 while saturated from rest, so q(0.1) = 0.5 * 2/0.275 * 0.01.
  const auto q = testing::column(ctx, "scope", "q");
  EXPECT_NEAR(q[10], 0.5 * 2 / 0.275 * 0.01, 1e-9);
}

// Outputs nothing reads are not computed (BlockIo::output_read), and the plant's LateOutputs entry, which
// exists for tau_applied, is left out when nothing reads tau_applied: the run is the same to the bit.
TEST(StateOutputLoop, OutputsNothingReadsAreLeftOutWithTheSameResult) {
  TempDir dir;
  dir.write("robots/flat_link.yaml", kLink);
  std::string only_q = kLoop;
  const std::string applied_edge = "  - arm.tau_applied -> scope.u2\n";
  only_q.replace(only_q.find(applied_edge), applied_edge.size(), "  - ctrl -> scope.u2\n");
  auto full = testing::load_text(dir, kLoop);
  auto lean = testing::load_text(dir, only_q);
  Context a(full), b(lean);
  ASSERT_TRUE(simulate(a, full->solver()).ok);
  ASSERT_TRUE(simulate(b, lean->solver()).ok);
  EXPECT_EQ(testing::column(a, "scope", "q"), testing::column(b, "scope", "q"));
  EXPECT_EQ(testing::column(a, "scope", "tau"), testing::column(b, "scope", "tau"));
  // In the lean run tau_applied (read by no one) and q_enc (read only by a terminator, which does not run)
  // were never written: they hold the zeros of the reset, while q moved.
  const auto& slot = b.slot(static_cast<size_t>(lean->find_block("arm")));
  const double* out = b.signals().data() + slot.out_begin;  // q, qd, q_enc, tau_applied: 1 wide each
  EXPECT_GT(out[0], 0.5);
  EXPECT_EQ(out[2], 0.0);
  EXPECT_EQ(out[3], 0.0);
  const auto& full_slot = a.slot(static_cast<size_t>(full->find_block("arm")));
  EXPECT_NE(a.signals()[full_slot.out_begin + 3], 0.0);  // read there: computed
}

}  // namespace
}  // namespace blocksim
