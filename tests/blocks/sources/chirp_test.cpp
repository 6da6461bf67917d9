#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::refused_with;

// f0 = 1, f1 = 3, T = 2: phase 2 pi (t + t^2/2). At t = 0.5 it is 1.25 pi (sin = -sqrt(2)/2); at t = 1,
// 3 pi (0); at t = 1/3, 2 pi (7/18) (sin(7 pi / 9)).
TEST(ChirpBlock, MatchesTheSweepByHand) {
  BlockHarness h(make_block("chirp", "{f0: 1, f1: 3, target_time: 2}"), {});
  EXPECT_EQ(h.outputs(0)[0], 0);
  EXPECT_NEAR(h.outputs(0.5)[0], -std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(h.outputs(1)[0], 0, 1e-14);
  EXPECT_NEAR(h.outputs(1.0 / 3)[0], std::sin(7 * std::numbers::pi / 9), 1e-15);
}

// Over [0, T] the mean frequency is (f0 + f1)/2 = 2 Hz, so 4 cycles: 7 sign changes strictly inside, and
// the last half cycle (from the frequency f1 = 3 Hz there) lasts about 1/6 s.
TEST(ChirpBlock, SweepsFromF0ToF1AtTheTargetTime) {
  BlockHarness h(make_block("chirp", "{f0: 1, f1: 3, target_time: 2}"), {});
  int changes = 0;
  double last_change = 0, prev = h.outputs(1e-6)[0];
  for (int i = 1; i < 200000; ++i) {
    const double t = 1e-6 + i * (2 - 2e-6) / 200000;
    const double y = h.outputs(t)[0];
    if ((y > 0) != (prev > 0)) ++changes, last_change = t;
    prev = y;
  }
  EXPECT_EQ(changes, 7);
  // The seventh zero is where t + t^2/2 = 7/2: t = -1 + sqrt(8).
  EXPECT_NEAR(last_change, -1 + std::sqrt(8.0), 1e-4);
}

TEST(ChirpBlock, NonPositiveTargetTimeAndNegativeFrequenciesAreInputErrors) {
  EXPECT_TRUE(refused_with("chirp", "{target_time: 0}", {}, "must be > 0"));
  EXPECT_TRUE(refused_with("chirp", "{target_time: -1}", {}, "must be > 0"));
  EXPECT_THROW(make_block("chirp", "{f0: -1}"), InputError);
  EXPECT_THROW(make_block("chirp", "{f1: -2}"), InputError);
}

}  // namespace
}  // namespace blocksim
