#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <random>

#include "scheduler/diagram.hpp"
#include "tests/support/block_harness.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::expect_input_errors;
using testing::make_block;
using testing::refused_with;

TEST(IntegratorBlock, StateStartsAtX0OutputIsStateDerivativeIsInput) {
  BlockHarness h(make_block("integrator", "{x0: 2}"), {1});
  EXPECT_FALSE(h.block().input_ports()[0].feedthrough);
  ASSERT_EQ(h.x().size(), 1u);
  EXPECT_EQ(h.x()[0], 2);
  EXPECT_EQ(h.outputs(0)[0], 2);
  h.set_input(0, {3});
  EXPECT_EQ(h.derivatives(0)[0], 3);
}

TEST(IntegratorBlock, WidthFollowsTheInputOrX0) {
  BlockHarness inherited(make_block("integrator", "{}"), {3});
  EXPECT_EQ(inherited.x().size(), 3u);
  auto block = make_block("integrator", "{x0: [1, 2]}");
  EXPECT_EQ(block->output_ports()[0].width, 2);  // fixed before any wiring: settles feedback loops
  BlockHarness fixed(std::move(block), {2});
  EXPECT_EQ(fixed.x(), (std::vector<double>{1, 2}));
  EXPECT_THROW(BlockHarness(make_block("integrator", "{x0: [1, 2]}"), {3}), InputError);
}

// Simulink's limited integrator: on a limit, an input pushing outward is ignored, one pulling back is not.
TEST(IntegratorBlock, LimitsStopOutwardMotionOnly) {
  BlockHarness h(make_block("integrator", "{lower: -1, upper: 1}"), {1});
  auto xdot = [&](double x, double u) {
    h.x()[0] = x;
    h.set_input(0, {u});
    return h.derivatives(0)[0];
  };
  EXPECT_EQ(xdot(1, 2), 0);
  EXPECT_EQ(xdot(1, -2), -2);
  EXPECT_EQ(xdot(-1, -0.5), 0);
  EXPECT_EQ(xdot(-1, 0.5), 0.5);
  EXPECT_EQ(xdot(0.3, 7), 7);
}

TEST(IntegratorBlock, ConstrainClampsStateAndOutputNeverLeavesTheLimits) {
  BlockHarness h(make_block("integrator", "{lower: [-1, 0], upper: [1, 5]}"), {2});
  h.x() = {1.5, -0.1};
  EXPECT_EQ(h.outputs(0), (std::vector<double>{1, 0}));  // a solver stage that overshot
  h.constrain();
  EXPECT_EQ(h.x(), (std::vector<double>{1, 0}));
}

// Forward Euler through the block with u = 1 from 0, upper limit 0.5: the state rises as t until 0.5 and
// stays there; then u = -1 pulls it down at once (no wind-up).
TEST(IntegratorBlock, IntegratesUpToTheLimitAndLeavesItImmediately) {
  BlockHarness h(make_block("integrator", "{upper: 0.5}"), {1});
  const double dt = 0.01;
  h.set_input(0, {1});
  for (int k = 0; k < 100; ++k) {
    h.x()[0] += dt * h.derivatives(k * dt)[0];
    h.constrain();
    if (k == 29) {
      EXPECT_NEAR(h.x()[0], 0.3, 1e-12);
    }
  }
  EXPECT_EQ(h.x()[0], 0.5);
  h.set_input(0, {-1});
  h.x()[0] += dt * h.derivatives(1.0)[0];
  EXPECT_NEAR(h.x()[0], 0.49, 1e-15);
}

TEST(IntegratorBlock, InconsistentLimitsAreInputErrors) {
  EXPECT_THROW(BlockHarness(make_block("integrator", "{lower: 1, upper: 0}"), {1}), InputError);
  EXPECT_THROW(BlockHarness(make_block("integrator", "{x0: 2, upper: 1}"), {1}), InputError);
  EXPECT_THROW(make_block("integrator", "{x0: [1, 2], lower: [0, 0, 0]}"), InputError);
}

// ---- Ports of the optional features --------------------------------------------------------------------

std::vector<std::string> names(const auto& ports) {
  std::vector<std::string> out;
  for (const auto& p : ports) out.push_back(p.name);
  return out;
}

TEST(IntegratorBlock, PortsAppearWithTheirFeaturesInAFixedOrderNoneFeedthrough) {
  auto plain = make_block("integrator", "{}");
  EXPECT_EQ(names(plain->input_ports()), (std::vector<std::string>{"u"}));
  EXPECT_EQ(names(plain->output_ports()), (std::vector<std::string>{"y"}));
  EXPECT_EQ(plain->num_zero_crossings(), 0);
  auto all = make_block("integrator", "{reset: either, x0_source: external, state_port: true}");
  EXPECT_EQ(names(all->input_ports()), (std::vector<std::string>{"u", "reset", "x0"}));
  EXPECT_EQ(names(all->output_ports()), (std::vector<std::string>{"y", "state"}));
  for (const auto& in : all->input_ports()) EXPECT_FALSE(in.feedthrough) << in.name;
  EXPECT_FALSE(all->output_ports()[1].feedthrough);
  auto x0_only = make_block("integrator", "{x0_source: external}");
  EXPECT_EQ(names(x0_only->input_ports()), (std::vector<std::string>{"u", "x0"}));
}

// ---- External reset ----------------------------------------------------------------------------------

TEST(IntegratorBlock, RisingResetSurfaceCountsZeroAsBelowAndRestoresX0) {
  BlockHarness h(make_block("integrator", "{x0: 1, reset: rising}"), {1, 1});
  ASSERT_EQ(h.block().num_zero_crossings(), 1);
  EXPECT_EQ(h.block().crossing_directions()[0], Crossing::Rising);
  h.set_input(1, {0});
  const double g0 = h.zero_crossings(0)[0];
  EXPECT_LT(g0, 0);  // 0 -> 1 is then a crossing from < 0 to >= 0
  EXPECT_GT(g0, -1e-300);
  h.set_input(1, {0.25});
  EXPECT_EQ(h.zero_crossings(0)[0], 0.25);
  h.set_input(1, {-3});
  EXPECT_EQ(h.zero_crossings(0)[0], -3);
  h.x()[0] = 5;  // integrated up to here
  h.set_input(1, {1});
  EXPECT_TRUE(h.event(2.0, {1}));
  EXPECT_EQ(h.x()[0], 1);
  EXPECT_EQ(h.output(0)[0], 1);  // the right limit
}

TEST(IntegratorBlock, FallingAndEitherResetsDeclareTheirDirections) {
  BlockHarness falling(make_block("integrator", "{reset: falling}"), {1, 1});
  EXPECT_EQ(falling.block().crossing_directions()[0], Crossing::Falling);
  BlockHarness either(make_block("integrator", "{x0: -2, reset: either}"), {1, 1});
  EXPECT_EQ(either.block().crossing_directions()[0], Crossing::Either);
  either.x()[0] = 7;
  EXPECT_TRUE(either.event(1.0, {-1}));
  EXPECT_EQ(either.x()[0], -2);
  either.x()[0] = 7;
  EXPECT_TRUE(either.event(1.5, {1}));
  EXPECT_EQ(either.x()[0], -2);
}

// A reset signal of width 1 resets every component; one as wide as u resets component by component.
TEST(IntegratorBlock, ResetChannelsAreOneForAllOrOnePerComponent) {
  BlockHarness all(make_block("integrator", "{x0: [1, 2], reset: rising}"), {2, 1});
  all.x() = {5, 6};
  all.event(1.0, {1});
  EXPECT_EQ(all.x(), (std::vector<double>{1, 2}));
  BlockHarness each(make_block("integrator", "{x0: [1, 2], reset: rising}"), {2, 2});
  ASSERT_EQ(each.block().num_zero_crossings(), 2);
  each.x() = {5, 6};
  each.event(1.0, {0, 1});
  EXPECT_EQ(each.x(), (std::vector<double>{5, 2}));
}

// Level: set to x0 as the signal becomes nonzero, held there (xdot = 0, and after each step) while it stays
// nonzero; integrating again once it is zero.
TEST(IntegratorBlock, LevelResetHoldsTheStateAtX0WhileNonzero) {
  BlockHarness h(make_block("integrator", "{x0: 2, reset: level}"), {1, 1});
  EXPECT_EQ(h.block().crossing_directions()[0], Crossing::Either);
  h.set_input(0, {5});
  h.set_input(1, {0});
  EXPECT_LT(h.zero_crossings(0)[0], 0);
  EXPECT_EQ(h.derivatives(0)[0], 5);
  h.x()[0] = 4;
  h.set_input(1, {1});
  EXPECT_GT(h.zero_crossings(1)[0], 0);
  EXPECT_TRUE(h.event(1.0, {1}));
  EXPECT_EQ(h.x()[0], 2);
  EXPECT_EQ(h.derivatives(1.0)[0], 0);
  h.x()[0] = 2.5;  // a step that moved it anyway (the change seen at a major step only)
  h.constrain();
  EXPECT_EQ(h.x()[0], 2);
  h.set_input(1, {0});
  EXPECT_FALSE(h.event(2.0, {-1}));  // released: nothing jumps
  EXPECT_EQ(h.derivatives(2.0)[0], 5);
  h.x()[0] = 3;
  h.constrain();
  EXPECT_EQ(h.x()[0], 3);
}

TEST(IntegratorBlock, LevelResetNonzeroAtTheStartHoldsFromTheStart) {
  BlockHarness h(make_block("integrator", "{x0: 0.5, reset: level}"), {1, 1});
  h.x()[0] = 9;
  h.set_input(1, {-1});
  EXPECT_TRUE(h.start(0));
  EXPECT_EQ(h.x()[0], 0.5);
}

// ---- External initial condition and the state port -----------------------------------------------------

TEST(IntegratorBlock, ExternalX0IsReadAtTheStartAndAtEachReset) {
  BlockHarness h(make_block("integrator", "{x0_source: external, reset: rising, lower: -1, upper: 4}"),
                 {1, 1, 1});
  h.set_input(2, {3});
  h.outputs(0);
  EXPECT_TRUE(h.start(0));
  EXPECT_EQ(h.x()[0], 3);
  h.set_input(2, {-0.5});  // x0 changes: the state does not follow it between resets
  h.derivatives(0.1);
  EXPECT_EQ(h.x()[0], 3);
  h.set_input(1, {1});
  h.event(0.2, {1, 0, 0, 0});
  EXPECT_EQ(h.x()[0], -0.5);
  h.set_input(2, {10});  // kept inside the limits
  h.event(0.3, {1, 0, 0, 0});
  EXPECT_EQ(h.x()[0], 4);
}

// The bouncing ball's velocity integrator: x0 = -e * state, read at the left limit of the reset, where the
// state port holds the velocity before the bounce.
TEST(IntegratorBlock, StatePortIsTheStateBeforeTheResetAtItsLeftLimit) {
  const double e = 0.8;
  BlockHarness h(make_block("integrator", "{reset: falling, x0_source: external, state_port: true}"),
                 {1, 1, 1});
  h.x()[0] = -4;                        // falling at 4 m/s as the ball reaches the floor
  h.outputs(1.0, -1, /*major=*/false);  // the left limit
  EXPECT_EQ(h.output(1)[0], -4);
  h.set_input(2, {-e * h.output(1)[0]});  // the gain in the loop, computed at the left limit
  h.set_input(1, {-1e-12});               // the position, just through the floor
  EXPECT_TRUE(h.event(1.0, {-1}));
  EXPECT_DOUBLE_EQ(h.x()[0], 3.2);
  EXPECT_DOUBLE_EQ(h.output(1)[0], 3.2);  // the right limit
  EXPECT_DOUBLE_EQ(h.output(0)[0], 3.2);
}

// ---- Limits as events ------------------------------------------------------------------------------------

TEST(IntegratorBlock, LocatedLimitSurfacesHoldTheStateExactlyOnTheLimit) {
  BlockHarness h(make_block("integrator", "{lower: -1, upper: 1}"), {1});
  h.set_locates_events(true);
  ASSERT_EQ(h.block().num_zero_crossings(), 3);
  EXPECT_EQ(h.block().crossing_directions(),
            (std::vector<Crossing>{Crossing::Rising, Crossing::Falling, Crossing::Either}));
  h.set_input(0, {2});
  h.x()[0] = 0.5;
  EXPECT_EQ(h.zero_crossings(0), (std::vector<double>{-0.5, 1.5, 1}));
  h.x()[0] = 1 + 1e-9;  // where the engine located it
  EXPECT_NEAR(h.zero_crossings(0)[0], 1e-9, 1e-15);
  EXPECT_TRUE(h.event(0.25, {1, 0, 0}));
  EXPECT_EQ(h.x()[0], 1);
  EXPECT_EQ(h.modes()[0], 1);
  EXPECT_EQ(h.derivatives(0.3)[0], 0);
  // Held: the limit surfaces are idle, the input's sign is watched.
  EXPECT_EQ(h.zero_crossings(0.3), (std::vector<double>{-1, 1, 2}));
  h.set_input(0, {-0.5});
  EXPECT_EQ(h.zero_crossings(0.4)[2], -0.5);
  EXPECT_TRUE(h.event(0.4, {0, 0, -1}));
  EXPECT_EQ(h.modes()[0], 0);
  EXPECT_EQ(h.derivatives(0.4)[0], -0.5);
  EXPECT_EQ(h.zero_crossings(0.4), (std::vector<double>{0, 2, 1}));
  // Down to the lower limit and held there.
  h.x()[0] = -1 - 1e-10;
  EXPECT_TRUE(h.event(4.4, {0, -1, 0}));
  EXPECT_EQ(h.x()[0], -1);
  EXPECT_EQ(h.modes()[0], -1);
  EXPECT_EQ(h.derivatives(4.5)[0], 0);
  h.set_input(0, {0.1});
  EXPECT_TRUE(h.event(5.0, {0, 0, 1}));
  EXPECT_EQ(h.derivatives(5.0)[0], 0.1);
}

// The bouncing ball's position, limited below by the floor: its limit and the velocity's reset fire in one
// event, so it is held with the velocity of the left limit, and the velocity's reset turns its input at
// once, with no release to locate. It integrates off the limit by the formula, is watched as free as soon
// as it is off, and its hold is dropped after the step.
TEST(IntegratorBlock, AHoldLeftWithoutALocatedReleaseIsOverOnceOffTheLimit) {
  BlockHarness h(make_block("integrator", "{lower: 0}"), {1});
  h.set_locates_events(true);
  h.set_input(0, {-4});
  h.x()[0] = -1e-12;
  h.event(1.0, {0, -1, 0});
  EXPECT_EQ(h.x()[0], 0);
  EXPECT_EQ(h.modes()[0], -1);
  h.set_input(0, {3.2});  // the bounce
  EXPECT_EQ(h.derivatives(1.0)[0], 3.2);
  h.x()[0] = 0.01;  // a step later
  EXPECT_EQ(h.zero_crossings(1.01), (std::vector<double>{-1, 0.01, 1}));
  h.constrain();
  EXPECT_EQ(h.modes()[0], 0);
}

TEST(IntegratorBlock, ALimitReachedWithTheInputAlreadyTurningBackIsNotHeld) {
  BlockHarness h(make_block("integrator", "{upper: 1}"), {1});
  h.set_locates_events(true);
  h.set_input(0, {0});
  h.x()[0] = 1 + 1e-12;
  h.event(1.0, {1, 0, 0});
  EXPECT_EQ(h.x()[0], 1);
  EXPECT_EQ(h.modes()[0], 0);
  // An infinite limit has an idle surface.
  EXPECT_EQ(h.zero_crossings(1.0)[1], 1);
}

TEST(IntegratorBlock, StartingOnALimitWithTheInputPushingOutStartsHeld) {
  BlockHarness h(make_block("integrator", "{x0: 1, upper: 1}"), {1});
  h.set_locates_events(true);
  h.set_input(0, {3});
  h.outputs(0);
  EXPECT_FALSE(h.start(0));
  EXPECT_EQ(h.modes()[0], 1);
}

// Under euler and rk4 the limit surfaces never cross and an event leaves the limits alone: constrain()
// keeps them as it always has.
TEST(IntegratorBlock, FixedStepSolversKeepTheLimitsByClamping) {
  BlockHarness h(make_block("integrator", "{lower: -1, upper: 1}"), {1});
  h.set_input(0, {2});
  h.x()[0] = 1.5;
  EXPECT_EQ(h.zero_crossings(0), (std::vector<double>{-1, 1, 1}));
  EXPECT_FALSE(h.event(0, {1, 0, 0}));
  EXPECT_EQ(h.x()[0], 1.5);
  EXPECT_EQ(h.modes()[0], 0);
}

// The fixed-step path computes bit for bit what the integrator computed before events existed: the
// formulas below are that code, copied.
TEST(IntegratorBlock, FixedStepPathIsBitIdenticalToThePreEventFormulas) {
  BlockHarness h(make_block("integrator", "{lower: [-1, -2, -1e300], upper: [1, 0.5, 1e300]}"), {3});
  BlockHarness free(make_block("integrator", "{}"), {3});
  const double lo[] = {-1, -2, -1e300}, hi[] = {1, 0.5, 1e300};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> d(-3, 3);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> x(3), u(3);
    for (int i = 0; i < 3; ++i) {
      x[i] = trial % 5 == 0 ? (i == 0 ? hi[0] : lo[i]) : d(rng);
      u[i] = trial % 7 == 0 ? 0.0 : d(rng);
    }
    h.x() = x;
    free.x() = x;
    h.set_input(0, u);
    free.set_input(0, u);
    const auto xdot = h.derivatives(0.1 * trial);
    const auto y = h.outputs(0.1 * trial);
    for (int i = 0; i < 3; ++i) {
      const bool held = (x[i] >= hi[i] && u[i] > 0) || (x[i] <= lo[i] && u[i] < 0);
      const double want_xdot = held ? 0.0 : u[i];
      const double want_y = std::clamp(x[i], lo[i], hi[i]);
      EXPECT_EQ(std::bit_cast<std::uint64_t>(xdot[i]), std::bit_cast<std::uint64_t>(want_xdot));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(y[i]), std::bit_cast<std::uint64_t>(want_y));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(free.derivatives(0)[i]), std::bit_cast<std::uint64_t>(u[i]));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(free.outputs(0)[i]), std::bit_cast<std::uint64_t>(x[i]));
    }
    h.constrain();
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(h.x()[i]),
                std::bit_cast<std::uint64_t>(std::clamp(x[i], lo[i], hi[i])));
    }
  }
}

// ---- Bad input ---------------------------------------------------------------------------------------

TEST(IntegratorBlock, UnknownResetKindIsRefusedWithTheListAndASuggestion) {
  const std::string e = testing::error_text([] { make_block("integrator", "{reset: raising}"); });
  EXPECT_NE(e.find("parameter 'reset': must be one of none, rising, falling, either, level, not 'raising'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("note: did you mean 'rising'?"), std::string::npos) << e;
  EXPECT_NE(e.find(":1:9: error: block 'blk'"), std::string::npos) << e;  // at the value
}

TEST(IntegratorBlock, BadX0SourceAndSideInputWidthsAreRefused) {
  expect_input_errors("integrator", {"{x0_source: extern}", "{reset: 1}", "{state_port: maybe}"});
  EXPECT_TRUE(
      refused_with("integrator", "{reset: rising}", {3, 2}, "input 'reset' has width 2 but must be 1 or 3"));
  EXPECT_TRUE(refused_with("integrator", "{x0_source: external}", {3, 2},
                           "input 'x0' has width 2 but must be 1 or 3"));
  EXPECT_TRUE(refused_with("integrator", "{reset: level}", {1, 0}, "input 'reset' is not connected"));
}

TEST(IntegratorBlock, AnUnwiredResetInADiagramIsRefusedAtCompileTime) {
  testing::TempDir dir;
  const std::string path = dir.write("d.yaml", R"(name: x
blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: i, type: integrator, params: {reset: rising}}
  - {name: t, type: terminator}
connections: [c -> i.u, i -> t]
)");
  const std::string e = dir.relative(testing::error_text([&] { Diagram::load(path, {}); }));
  EXPECT_EQ(e, "d.yaml:4:5: error: input 'reset' of block 'i' is not connected");
}

// Partials: y = x and xdot = u, identities; the state port is x too.
TEST(IntegratorBlock, PartialsAreIdentities) {
  BlockHarness h(make_block("integrator", "{x0: [1, 2], state_port: true}"), {2});
  h.set_input(0, {0.3, -0.7});
  Partials& d = h.partials(0);
  EXPECT_EQ(Eigen::MatrixXd(d.dy_dx(0)), Eigen::MatrixXd::Identity(2, 2));
  EXPECT_EQ(Eigen::MatrixXd(d.dy_dx(1)), Eigen::MatrixXd::Identity(2, 2));
  EXPECT_EQ(Eigen::MatrixXd(d.dxdot_du(0)), Eigen::MatrixXd::Identity(2, 2));
  EXPECT_EQ(Eigen::MatrixXd(d.dxdot_dx()), Eigen::MatrixXd::Zero(2, 2));
  testing::expect_partials_match_central_differences(h);
}

// A limited integrator held at its upper limit by an input pushing outward: xdot = 0 whatever u does nearby,
// so d xdot / du = 0 there; the free component and one on the limit with u pulling back in integrate u.
TEST(IntegratorBlock, PartialsAtALimit) {
  BlockHarness h(make_block("integrator", "{x0: 0, lower: -1, upper: 1}"), {3});
  h.set_locates_events(true);
  h.x() = {1, 0.5, 1};
  h.set_input(0, {2, 2, -2});
  Partials& d = h.partials(0);
  EXPECT_EQ(Eigen::MatrixXd(d.dxdot_du(0)), Eigen::Vector3d(0, 1, 1).asDiagonal().toDenseMatrix());
  EXPECT_EQ(Eigen::MatrixXd(d.dy_dx(0)), Eigen::MatrixXd::Identity(3, 3));
  h.x() = {0.2, 0.5, -0.4};  // inside: the output and derivatives are smooth
  testing::expect_partials_match_central_differences(h);
}

}  // namespace
}  // namespace blocksim
