#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::refused_with;

// rows 0, 1, 3 (u1) by cols 0, 2 (u2).
std::string table(const std::string& more = "") {
  return "{rows: [0, 1, 3], cols: [0, 2], table: [[0, 2], [10, 14], [30, 40]]" + more + "}";
}

std::vector<double> look_up(const std::string& params, std::vector<double> u1, std::vector<double> u2) {
  const int n1 = static_cast<int>(u1.size()), n2 = static_cast<int>(u2.size());
  BlockHarness h(make_block("lookup_2d", params), {n1, n2});
  h.set_input(0, std::move(u1));
  h.set_input(1, std::move(u2));
  return h.outputs(0);
}

// Bilinear by hand, as the weighted corners: at (0.5, 1) each corner of the first cell weighs 1/4, so
// (0 + 2 + 10 + 14)/4 = 6.5; at (2, 0.5) the cell [1, 3] x [0, 2] with s = 1/2, r = 1/4:
// 0.375*10 + 0.125*14 + 0.375*30 + 0.125*40 = 21.75. Breakpoints give the table itself.
TEST(Lookup2dBlock, LinearIsBilinearInEachCell) {
  EXPECT_EQ(look_up(table(), {0.5, 2, 1, 3}, {1, 0.5, 2, 0}), (std::vector<double>{6.5, 21.75, 14, 30}));
}

// (2, 9) is held at (2, 2): halfway between 14 and 40 on the last column.
TEST(Lookup2dBlock, ClipHoldsTheInputsAtTheEnds) {
  EXPECT_EQ(look_up(table(), {-1, 4, 2}, {5, -3, 9}), (std::vector<double>{2, 30, 27}));
}

// Past the ends the end cells go on: u1 = 4 is s = 1.5 in [1, 3] (10 + 1.5*20 = 40 on col 0); u2 = 3 is
// r = 1.5 on row 0 (1.5*2 = 3).
TEST(Lookup2dBlock, LinearExtrapolationExtendsTheEndCells) {
  EXPECT_EQ(look_up(table(", extrapolate: linear"), {4, 0, -1}, {0, 3, 0}),
            (std::vector<double>{40, 3, -10}));
}

TEST(Lookup2dBlock, NearestTakesTheNearestBreakpointTiesGoingUp) {
  EXPECT_EQ(look_up(table(", interpolate: nearest"), {0.4, 0.5, 2.5, 9}, {1.2, 0.9, 1.0, -9}),
            (std::vector<double>{2, 10, 40, 30}));
}

TEST(Lookup2dBlock, FlatTakesTheBreakpointAtOrBelow) {
  EXPECT_EQ(look_up(table(", interpolate: flat"), {0.99, 1, 2.9, 5}, {1.99, 2, 0.1, 5}),
            (std::vector<double>{0, 14, 10, 40}));
}

TEST(Lookup2dBlock, AWidthOneInputIsRepeated) {
  EXPECT_EQ(look_up(table(), {0, 1, 3}, {1}), (std::vector<double>{1, 12, 35}));
  EXPECT_TRUE(refused_with("lookup_2d", table(), {3, 2}, "input u2 has width 2"));
}

TEST(Lookup2dBlock, BadTablesAreInputErrors) {
  EXPECT_TRUE(refused_with("lookup_2d", "{rows: [0, 2, 1], cols: [0, 1], table: [[0, 0], [0, 0], [0, 0]]}",
                           {1, 1}, "must be strictly increasing (breakpoint 3"));
  EXPECT_TRUE(refused_with("lookup_2d", "{rows: [0, 1], cols: [0, 1, 2], table: [[0, 0], [0, 0]]}", {1, 1},
                           "is 2x2 but rows has 2 breakpoints and cols 3"));
  EXPECT_TRUE(
      refused_with("lookup_2d", table(", interpolate: cubic"), {1, 1}, "must be 'linear', 'nearest'"));
  EXPECT_TRUE(refused_with("lookup_2d", table(", interpolate: flat, extrapolate: linear"), {1, 1},
                           "linear needs interpolate: linear"));
}

}  // namespace
}  // namespace blocksim
