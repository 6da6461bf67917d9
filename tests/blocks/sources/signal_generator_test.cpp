#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/support/block_harness.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::refused_with;

// f = 0.25 Hz: sin(pi t / 2) is 1, 0, -1 at t = 1, 2, 3.
TEST(SignalGeneratorBlock, SineIsInHertz) {
  BlockHarness h(make_block("signal_generator", "{waveform: sine, amplitude: 3, frequency: 0.25}"), {});
  EXPECT_NEAR(h.outputs(1)[0], 3, 1e-15);
  EXPECT_NEAR(h.outputs(2)[0], 0, 1e-15);
  EXPECT_NEAR(h.outputs(3)[0], -3, 1e-15);
  EXPECT_TRUE(h.breakpoints(10).empty());
}

// f = 0.5 Hz: +2 on [0, 1), -2 on [1, 2), …; each edge a breakpoint; a stage at an edge (t_major before
// it) still sees the level its step started with.
TEST(SignalGeneratorBlock, SquareEdgesAreBreakpointsAndExact) {
  BlockHarness h(make_block("signal_generator", "{waveform: square, amplitude: 2, frequency: 0.5}"), {});
  EXPECT_EQ(h.breakpoints(3.5), (std::vector<double>{1, 2, 3}));
  for (auto [t, want] :
       std::vector<std::pair<double, double>>{{0, 2}, {0.999, 2}, {1, -2}, {1.5, -2}, {2, 2}, {3.25, -2}})
    EXPECT_EQ(h.outputs(t)[0], want) << "t = " << t;
  EXPECT_EQ(h.outputs(1, 0.9)[0], 2);  // left limit at the edge
}

// f = 0.5 Hz: from -1 at t = 0 to +1 at t = 2, linear; then back to -1.
TEST(SignalGeneratorBlock, SawtoothRisesOverEachPeriodAndJumpsBack) {
  BlockHarness h(make_block("signal_generator", "{waveform: sawtooth, frequency: 0.5}"), {});
  EXPECT_EQ(h.breakpoints(5), (std::vector<double>{2, 4}));
  for (auto [t, want] :
       std::vector<std::pair<double, double>>{{0, -1}, {0.5, -0.5}, {1, 0}, {1.5, 0.5}, {2, -1}, {3, 0}})
    EXPECT_NEAR(h.outputs(t)[0], want, 1e-15) << "t = " << t;
  EXPECT_NEAR(h.outputs(2, 1.5)[0], 1, 1e-15);  // left limit at the jump
}

// Uniform in (-A, A]: held over each period, mean 0 and variance A^2/3 over many pieces (5 sigma bounds),
// reproducible from the seed.
TEST(SignalGeneratorBlock, RandomIsUniformPiecewiseConstantAndSeeded) {
  const std::string params = "{waveform: random, amplitude: 2, period: 0.5, seed: 7}";
  BlockHarness h(make_block("signal_generator", params), {});
  EXPECT_EQ(h.breakpoints(2.2), (std::vector<double>{0.5, 1, 1.5, 2}));
  const double first = h.outputs(0)[0];
  EXPECT_EQ(h.outputs(0.25)[0], first);
  EXPECT_EQ(h.outputs(0.4999)[0], first);
  EXPECT_NE(h.outputs(0.5)[0], first);
  const int n = 20000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    const double y = h.outputs(0.5 * k + 0.1)[0];
    ASSERT_GT(y, -2);
    ASSERT_LE(y, 2);
    sum += y, sum2 += y * y;
  }
  const double var = 4.0 / 3;  // of a uniform on (-2, 2]
  EXPECT_NEAR(sum / n, 0, 5 * std::sqrt(var / n));
  EXPECT_NEAR(sum2 / n, var, 5 * std::sqrt((16.0 / 5 - var * var) / n));  // E y^4 = 16/5
  BlockHarness same(make_block("signal_generator", params), {});
  EXPECT_EQ(same.outputs(3.3)[0], h.outputs(3.3)[0]);
  BlockHarness other(make_block("signal_generator", "{waveform: random, amplitude: 2, period: 0.5, seed: 8}"),
                     {});
  EXPECT_NE(other.outputs(3.3)[0], h.outputs(3.3)[0]);
}

// The integral of the square wave is a triangle; dopri5 integrates a constant exactly, so it is exact to
// rounding only if every step lands on the edges.
TEST(SignalGeneratorBlock, SolversLandOnTheSquareEdges) {
  testing::TempDir dir;
  auto d = testing::load_text(dir, R"(name: sq
solver: {method: dopri5, t_end: 5.0, log_dt: 0.25, max_step: 0.7}
blocks:
  - {name: sq, type: signal_generator, params: {waveform: square, frequency: 0.5}}
  - {name: x, type: integrator}
  - {name: scope, type: scope, params: {file: y.csv, labels: [x]}}
connections: [sq -> x, x -> scope.u1]
)");
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto t = testing::column(ctx, "scope", "t"), x = testing::column(ctx, "scope", "x");
  ASSERT_EQ(t.size(), 21u);
  for (size_t i = 0; i < t.size(); ++i) {
    const double m = std::fmod(t[i], 2.0);
    EXPECT_NEAR(x[i], m < 1 ? m : 2 - m, 1e-12) << "t = " << t[i];
  }
}

TEST(SignalGeneratorBlock, BadParametersAreInputErrors) {
  EXPECT_TRUE(refused_with("signal_generator", "{waveform: triangle}", {}, "must be 'sine', 'square'"));
  EXPECT_TRUE(refused_with("signal_generator", "{waveform: random}", {}, "random needs period > 0"));
  EXPECT_TRUE(
      refused_with("signal_generator", "{waveform: random, period: 0}", {}, "random needs period > 0"));
  EXPECT_THROW(make_block("signal_generator", "{frequency: -1}"), InputError);
}

}  // namespace
}  // namespace blocksim
