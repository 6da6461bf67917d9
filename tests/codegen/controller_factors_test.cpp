// The split of the compiled forward dynamics for a model-based controller and its plant
// (GeneratedDynamics::controller_torque and solve, robot::controller_torque): the controller's torque is
// M v + h, equal to the generic inverse dynamics to rounding; solve() from its factors is fdyn to the bit;
// and robot::fdyn reuses a controller's factors, through the memo both are given, only for the same model
// values at the same state, whichever of the two calls comes first.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <random>

#include "codegen/generated_models.hpp"
#include "robot/robot.hpp"
#include "robot/variant.hpp"

namespace blocksim::codegen {
namespace {

namespace fs = std::filesystem;
using robot::RobotModel;
using robot::VectorJ;

const std::string kPuma = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/robots/puma560.yaml";

VectorJ uniform(std::mt19937& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  VectorJ v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

bool same_bits(const VectorJ& a, const VectorJ& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

RobotModel generated(RobotModel m) {
  if (!use_generated_dynamics(m)) throw std::runtime_error("no generated code for " + m.name);
  return m;
}

TEST(ControllerFactors, SolveFromTheControllersFactorsIsForwardDynamicsToTheBit) {
  std::mt19937 rng(11);
  robot::Workspace ws;
  int checked = 0;
  for (const auto& e : fs::directory_iterator(fs::path(BLOCKSIM_SOURCE_DIR) / "diagrams" / "robots")) {
    if (e.path().extension() != ".yaml") continue;
    const RobotModel full = robot::load_robot(e.path().string());
    for (int n = 1; n <= full.n; ++n) {
      for (int k = 0; k < 3; ++k) {
        robot::ModelVariant variant;
        variant.n = n;
        variant.locked = uniform(rng, full.n - n, -2, 2);
        variant.payload = 2.5 * k;
        variant.friction_scale = 1.0 + 0.3 * k;
        const RobotModel reference = robot::make_variant(full, variant);
        const RobotModel fast = generated(reference);
        const robot::GeneratedDynamics& g = *fast.generated;
        double worst = 0;
        for (int s = 0; s < 10000 / 3 / full.n; ++s) {
          const VectorJ q = uniform(rng, n, -3.2, 3.2), qd = uniform(rng, n, -4, 4);
          const VectorJ v = uniform(rng, n, -20, 20), tau = uniform(rng, n, -50, 50);
          VectorJ applied(n), by_parts(n), whole(n);
          std::array<double, robot::GeneratedDynamics::kFactors> factors{};
          const bool pd =
              g.controller_torque(fast, q.data(), qd.data(), v.data(), applied.data(), factors.data());
          g.solve(fast, factors.data(), tau.data(), by_parts.data());
          EXPECT_EQ(pd, g.fdyn(fast, q.data(), qd.data(), tau.data(), whole.data()));
          ASSERT_TRUE(same_bits(by_parts, whole)) << e.path() << ", " << n << " joints, state " << s;
          const VectorJ want = robot::rne(reference, ws, q, qd, v);
          worst = std::max(
              worst, (applied - want).cwiseAbs().maxCoeff() / std::max(1.0, want.cwiseAbs().maxCoeff()));
          ++checked;
        }
        EXPECT_LE(worst, 1e-12) << e.path() << ", " << n << " joints";
      }
    }
  }
  EXPECT_GE(checked, 10000);
}

TEST(ControllerFactors, ModelsWithTheSameValuesShareAKeyAndOthersDoNot) {
  const RobotModel a = generated(robot::load_robot(kPuma)), b = generated(robot::load_robot(kPuma));
  EXPECT_NE(a.generated_key, 0U);
  EXPECT_EQ(a.generated_key, b.generated_key);  // two loads of one file: the same values
  const RobotModel payload = generated(robot::with_payload(robot::load_robot(kPuma), 2.0));
  EXPECT_NE(payload.generated_key, a.generated_key);
  RobotModel edited = a;
  robot::finalize(edited);
  EXPECT_EQ(edited.generated_key, 0U);
  EXPECT_EQ(robot::load_robot(kPuma).generated_key, 0U);  // the generic kernels: no key
}

TEST(ControllerFactors, ThePlantReusesThemOnlyForTheSameValuesAtTheSameState) {
  std::mt19937 rng(3);
  robot::Workspace ws;
  robot::FactorsMemo memo;
  const RobotModel controller = generated(robot::load_robot(kPuma));
  const RobotModel plant = generated(robot::load_robot(kPuma));  // another object, the same values
  const RobotModel heavier = generated(robot::with_payload(robot::load_robot(kPuma), 5.0));
  const RobotModel heavier_generic = robot::with_payload(robot::load_robot(kPuma), 5.0);
  for (int s = 0; s < 200; ++s) {
    const VectorJ q = uniform(rng, 6, -3, 3), qd = uniform(rng, 6, -2, 2), v = uniform(rng, 6, -5, 5);
    const VectorJ tau = robot::controller_torque(controller, ws, q, qd, v, &memo);
    VectorJ reused, fresh;
    ASSERT_TRUE(robot::fdyn(plant, ws, q, qd, tau, reused, &memo));
    EXPECT_TRUE(memo.taken);
    // A model with other values at the same state must not take them: its own forward dynamics.
    VectorJ other, other_reference;
    ASSERT_TRUE(robot::fdyn(heavier, ws, q, qd, tau, other, &memo));
    EXPECT_FALSE(memo.taken);
    ASSERT_TRUE(robot::fdyn(heavier_generic, ws, q, qd, tau, other_reference));
    EXPECT_LE((other - other_reference).cwiseAbs().maxCoeff(), 1e-9 * other_reference.cwiseAbs().maxCoeff());
    // Nor the same model one ulp away.
    VectorJ q_next = q, moved, moved_generic;
    q_next[2] = std::nextafter(q[2], 10.0);
    ASSERT_TRUE(robot::fdyn(plant, ws, q_next, qd, tau, moved, &memo));
    EXPECT_FALSE(memo.taken);
    const RobotModel plant_generic = robot::load_robot(kPuma);
    ASSERT_TRUE(robot::fdyn(plant_generic, ws, q_next, qd, tau, moved_generic));
    EXPECT_LE((moved - moved_generic).cwiseAbs().maxCoeff(), 1e-9 * moved_generic.cwiseAbs().maxCoeff());
    // The reused result is the one computed from scratch (after the controller's factors are replaced).
    robot::controller_torque(controller, ws, q_next, qd, v, &memo);
    ASSERT_TRUE(robot::fdyn(plant, ws, q, qd, tau, fresh, &memo));
    EXPECT_FALSE(memo.taken);
    ASSERT_TRUE(same_bits(reused, fresh)) << "state " << s;
  }
  EXPECT_EQ(memo.reuses, 200U);
  EXPECT_EQ(memo.misses, 3U * 200U);
}

// The controller's call and the plant's in either order on one memo: the same torque and the same qdd to
// the bit; only the controller-first order reuses the factors. Without a memo nothing is kept anywhere: a
// controller's call leaves nothing for a later fdyn.
TEST(ControllerFactors, EitherOrderGivesTheSameBitsAndOnlyControllerFirstReuses) {
  std::mt19937 rng(5);
  robot::Workspace ws;
  const RobotModel controller = generated(robot::load_robot(kPuma));
  const RobotModel plant = generated(robot::load_robot(kPuma));
  robot::FactorsMemo memo;
  for (int s = 0; s < 100; ++s) {
    const VectorJ q = uniform(rng, 6, -3, 3), qd = uniform(rng, 6, -2, 2), v = uniform(rng, 6, -5, 5);
    // Controller, then plant.
    const VectorJ tau = robot::controller_torque(controller, ws, q, qd, v, &memo);
    VectorJ after;
    ASSERT_TRUE(robot::fdyn(plant, ws, q, qd, tau, after, &memo));
    EXPECT_TRUE(memo.taken);
    // Plant, then controller, at the next state (the memo holds this one's factors).
    const VectorJ q2 = uniform(rng, 6, -3, 3), qd2 = uniform(rng, 6, -2, 2);
    VectorJ before, reference;
    ASSERT_TRUE(robot::fdyn(plant, ws, q2, qd2, tau, before, &memo));
    EXPECT_FALSE(memo.taken);
    const VectorJ tau2 = robot::controller_torque(controller, ws, q2, qd2, v, &memo);
    ASSERT_TRUE(robot::fdyn(plant, ws, q2, qd2, tau, reference, &memo));  // now reused
    EXPECT_TRUE(memo.taken);
    ASSERT_TRUE(same_bits(before, reference)) << "state " << s;
    ASSERT_TRUE(same_bits(tau2, robot::controller_torque(controller, ws, q2, qd2, v, nullptr)));
    // Without a memo: the plant's own forward dynamics, the same bits as the reused result.
    VectorJ alone;
    robot::controller_torque(controller, ws, q, qd, v, nullptr);
    ASSERT_TRUE(robot::fdyn(plant, ws, q, qd, tau, alone));
    ASSERT_TRUE(same_bits(after, alone)) << "state " << s;
  }
  EXPECT_EQ(memo.reuses, 200U);
  EXPECT_EQ(memo.misses, 100U);
  memo.clear();
  EXPECT_EQ(memo.key, 0U);
  EXPECT_EQ(memo.reuses + memo.misses, 0U);
}

TEST(ControllerFactors, NoForwardDynamicsWithoutInertiaOnTheReusedPathEither) {
  robot::ModelVariant v;
  v.n = 6;
  v.mass_scale = 0;
  v.rigid = true;
  const RobotModel m = generated(robot::make_variant(robot::load_robot(kPuma), v));
  robot::Workspace ws;
  const VectorJ z = VectorJ::Zero(6);
  robot::FactorsMemo memo;
  robot::controller_torque(m, ws, z, z, z, &memo);
  VectorJ qdd;
  EXPECT_FALSE(robot::fdyn(m, ws, z, z, z, qdd, &memo));
  EXPECT_TRUE(memo.taken);
}

}  // namespace
}  // namespace blocksim::codegen
