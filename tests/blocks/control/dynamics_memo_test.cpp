// The factors a model-based controller leaves for its plant go through the run's memo (robot::FactorsMemo,
// BlockIo::dynamics_memo()), never through hidden state: whichever of the two blocks is evaluated first, the
// results are the same to the bit; the order decides only whether the plant reuses the factors, which the
// memo counts.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "tests/blocks/control/control_test_helpers.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim::testing {
namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// computed_torque on the PUMA 560's own model (all six joints: generated dynamics) around the plant block.
struct Pair {
  BlockHarness ctrl{make_block("computed_torque", "{model: '" + puma560_path() + "', kp: 25, kd: 10}"),
                    {6, 6, 6, 6, 6}};
  BlockHarness plant{make_block("robot_dynamics", "{model: '" + puma560_path() + "'}"), {6, 6}};

  explicit Pair(robot::FactorsMemo* memo) {
    ctrl.set_dynamics_memo(memo);
    plant.set_dynamics_memo(memo);
    ctrl.set_input(0, {1, 1, 1, 1, 1, 1});  // ref; ref_d = ref_dd = 0
  }
  void set_state(const std::vector<double>& x) {
    plant.x() = x;
    plant.outputs(0.1);
    ctrl.set_input(3, plant.output(0));
    ctrl.set_input(4, plant.output(1));
  }
  std::vector<double> controller() {
    std::vector<double> tau = ctrl.outputs(0.1);
    plant.set_input(0, tau);
    return tau;
  }
  std::vector<double> plant_derivatives() { return plant.derivatives(0.1); }
};

const std::vector<double> kState = {0.3, -0.7, 1.1, 0.2, -0.4, 0.9, 0.5, 0.1, -0.8, 1.2, -0.3, 0.6};
const std::vector<double> kOtherState = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0, 0, 0, 0, 0, 0};

TEST(DynamicsMemo, ControllerFirstReusesTheFactorsPlantFirstDoesNotAndBothGiveTheSameBits) {
  // The controller, then the plant (the engine's order in a solver stage: outputs, then derivatives).
  robot::FactorsMemo forward;
  Pair a(&forward);
  a.set_state(kState);
  const std::vector<double> tau_a = a.controller();
  const std::vector<double> xdot_a = a.plant_derivatives();
  EXPECT_TRUE(forward.taken);
  EXPECT_EQ(forward.reuses, 1U);
  EXPECT_EQ(forward.misses, 0U);

  // The plant first, reading the same torque, with a memo that holds the controller's factors of another
  // state (the previous stage) - then the controller.
  robot::FactorsMemo reverse;
  Pair b(&reverse);
  b.set_state(kOtherState);
  b.controller();
  b.set_state(kState);
  b.plant.set_input(0, tau_a);
  const std::vector<double> xdot_b = b.plant_derivatives();
  EXPECT_FALSE(reverse.taken);
  EXPECT_EQ(reverse.reuses, 0U);
  EXPECT_EQ(reverse.misses, 1U);
  const std::vector<double> tau_b = b.controller();
  EXPECT_TRUE(same_bits(tau_a, tau_b));
  EXPECT_TRUE(same_bits(xdot_a, xdot_b));

  // Without a memo (a harness outside a Context): nothing reused, the same bits.
  Pair c(nullptr);
  c.set_state(kState);
  EXPECT_TRUE(same_bits(c.controller(), tau_a));
  EXPECT_TRUE(same_bits(c.plant_derivatives(), xdot_a));
}

// A computed-torque loop around the six-joint PUMA from q0, rk4 for 0.2 s; `pairs` such loops side by side
// (the second from other initial angles), each logged to its own scope.
std::string loops(int pairs) {
  std::string blocks, connections;
  const char* q0[] = {"[0, 0, 0, 0, 0, 0]", "[0.2, -0.3, 0.4, 0.1, -0.2, 0.3]"};
  for (int k = 1; k <= pairs; ++k) {
    const std::string i = std::to_string(k);
    blocks += "  - {name: ctrl" + i + ", type: computed_torque, params: {model: '" + puma560_path() +
              "', kp: 25, kd: 10}}\n  - {name: arm" + i + ", type: robot_dynamics, params: {model: '" +
              puma560_path() + "', q0: " + q0[k - 1] + "}}\n  - {name: scope" + i +
              ", type: scope, params: {file: q" + i + ".csv}}\n";
    connections += "  - ref -> ctrl" + i + ".ref\n  - arm" + i + ".q -> ctrl" + i + ".q\n  - arm" + i +
                   ".qd -> ctrl" + i + ".qd\n  - ctrl" + i + " -> arm" + i + ".tau\n  - arm" + i +
                   ".q -> scope" + i + "\n";
  }
  return "name: loops\nsolver: {method: rk4, t_end: 0.2, dt: 0.001}\nblocks:\n"
         "  - {name: ref, type: constant, params: {value: [1, 1, 1, 1, 1, 1]}}\n" +
         blocks + "connections:\n" + connections;
}

std::vector<double> logged(const Context& ctx, const std::string& scope) {
  const ScopeLog* log = ctx.log(scope);
  if (log == nullptr) throw std::logic_error("no scope " + scope);
  return log->data;
}

// In a run the memo is the Context's. With one loop each plant evaluation follows its controller's at the
// same state and reuses its factors. With two loops, both controllers run before both plants in a stage,
// so the first plant finds the other controller's factors in the memo and computes its own: the same bits
// as the loop run alone.
TEST(DynamicsMemo, TheRunsMemoIsTheContextsAndWhatItMissesChangesNoBit) {
  TempDir dir;
  const auto one = load_text(dir, loops(1), {}, "one.yaml");
  Context alone(one);
  ASSERT_TRUE(simulate(alone, one->solver()).ok);
  const robot::FactorsMemo& m1 = alone.dynamics_memo();
  EXPECT_GT(m1.reuses, 4U * 200U - 1U);  // every rk4 stage of 200 steps
  EXPECT_EQ(m1.misses, 0U);

  const auto two = load_text(dir, loops(2), {}, "two.yaml");
  Context both(two);
  ASSERT_TRUE(simulate(both, two->solver()).ok);
  const robot::FactorsMemo& m2 = both.dynamics_memo();
  EXPECT_GT(m2.misses, 4U * 200U - 1U);  // one plant of the two in every stage
  EXPECT_GT(m2.reuses, 4U * 200U - 1U);  // and the other
  EXPECT_TRUE(same_bits(logged(alone, "scope1"), logged(both, "scope1")));

  // reset() empties the memo with the rest of the run's state.
  alone.reset();
  EXPECT_EQ(alone.dynamics_memo().reuses, 0U);
  EXPECT_EQ(alone.dynamics_memo().key, 0U);
}

}  // namespace
}  // namespace blocksim::testing
