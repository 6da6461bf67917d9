#include <gtest/gtest.h>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::expect_input_errors;
using testing::make_block;

// q = 0.5 by hand: u/q = 0.4 -> 0, 0.5 -> 1 (half away from zero), 1.48 -> 1, 1.5 -> 2, -0.5 -> -1,
// -0.52 -> -1, -2.6 -> -3, 0 -> 0.
TEST(QuantizerBlock, RoundsToTheNearestMultipleHalvesAwayFromZero) {
  BlockHarness h(make_block("quantizer", "{q: 0.5}"), {8});
  h.set_input(0, {0.2, 0.25, 0.74, 0.75, -0.25, -0.26, -1.3, 0});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{0, 0.5, 0.5, 1.0, -0.5, -0.5, -1.5, 0}));
}

TEST(QuantizerBlock, IsOddSymmetric) {
  BlockHarness h(make_block("quantizer", "{q: 0.25}"), {2});
  for (double u : {0.125, 0.3, 0.375, 1.0625, 7.9}) {
    h.set_input(0, {u, -u});
    const auto y = h.outputs(0);
    EXPECT_EQ(y[0], -y[1]) << "u = " << u;
  }
}

TEST(QuantizerBlock, PerComponentIntervals) {
  BlockHarness h(make_block("quantizer", "{q: [1, 0.1]}"), {2});
  h.set_input(0, {2.5, 0.26});
  const auto y = h.outputs(0);
  EXPECT_EQ(y[0], 3);
  EXPECT_DOUBLE_EQ(y[1], 0.3);  // 0.1 * 3 is 0.30000000000000004 in binary
}

TEST(QuantizerBlock, BadIntervalsAreInputErrors) {
  expect_input_errors("quantizer", {"{}", "{q: 0}", "{q: [1, -1]}"});
  EXPECT_THROW(BlockHarness(make_block("quantizer", "{q: [1, 2, 3]}"), {2}), InputError);
}

}  // namespace
}  // namespace blocksim
