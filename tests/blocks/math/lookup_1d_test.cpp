#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

// Points (0, 0), (1, 10), (3, -10): slopes 10 and -10.
const char* kTable = "{x: [0, 1, 3], y: [0, 10, -10]}";

TEST(Lookup1dBlock, InterpolatesBetweenBreakpointsByHand) {
  BlockHarness h(make_block("lookup_1d", kTable), {6});
  h.set_input(0, {0, 0.5, 1, 1.5, 2, 3});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{0, 5, 10, 5, 0, -10}));
}

TEST(Lookup1dBlock, ClipsAtTheEndsByDefault) {
  BlockHarness h(make_block("lookup_1d", kTable), {3});
  h.set_input(0, {-1, 5, 1e300});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{0, -10, -10}));
}

TEST(Lookup1dBlock, LinearExtrapolationExtendsTheEndSegments) {
  BlockHarness h(make_block("lookup_1d", "{x: [0, 1, 3], y: [0, 10, -10], extrapolate: linear}"), {4});
  h.set_input(0, {-1, 5, 0.5, 3});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{-10, -30, 5, -10}));
}

TEST(Lookup1dBlock, TwoPointTableIsALine) {
  BlockHarness h(make_block("lookup_1d", "{x: [-1, 1], y: [-2, 2], extrapolate: linear}"), {1});
  for (double u : {-3.0, -0.25, 0.0, 0.75, 4.0}) {
    h.set_input(0, {u});
    EXPECT_EQ(h.outputs(0)[0], 2 * u) << "u = " << u;
  }
}

TEST(Lookup1dBlock, NanInGivesNanOut) {
  BlockHarness h(make_block("lookup_1d", kTable), {1});
  h.set_input(0, {std::nan("")});
  EXPECT_TRUE(std::isnan(h.outputs(0)[0]));
}

TEST(Lookup1dBlock, BreakpointsNotStrictlyIncreasingAreAnErrorAtTheParameter) {
  try {
    make_block("lookup_1d", "{x: [0, 1, 1], y: [0, 1, 2]}");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, "<params of blk>");
    EXPECT_EQ(e.loc().line, 1);
    EXPECT_EQ(e.loc().col, 5);  // where the value of x starts
    EXPECT_NE(std::string(e.what()).find("parameter 'x'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("strictly increasing"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_block("lookup_1d", "{x: [0, 2, 1], y: [0, 1, 2]}"), InputError);
}

TEST(Lookup1dBlock, OtherBadTablesAreInputErrors) {
  EXPECT_THROW(make_block("lookup_1d", "{x: [0, 1]}"), InputError);                // no y
  EXPECT_THROW(make_block("lookup_1d", "{x: [0, 1], y: [0, 1, 2]}"), InputError);  // sizes differ
  EXPECT_THROW(make_block("lookup_1d", "{x: 0, y: 1}"), InputError);               // one point
  EXPECT_THROW(make_block("lookup_1d", "{x: [0, 1], y: [0, 1], extrapolate: cubic}"), InputError);
}

}  // namespace
}  // namespace blocksim
