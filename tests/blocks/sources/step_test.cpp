#include <gtest/gtest.h>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::expect_output_at;
using testing::make_block;

TEST(StepBlock, InitialBeforeFinalFromTheStepTimeOn) {
  BlockHarness h(make_block("step", "{time: 1.5, initial: -1, final: 4}"), {});
  expect_output_at(h, {{0.0, -1}, {1.4999, -1}, {1.5, 4}, {3.0, 4}});
}

// A solver step that ends exactly on the edge evaluates its last stage at t = 1.5 while the major step began
// before it: the block must still give `initial` there, or the edge would leak into the step before it.
TEST(StepBlock, ReadsMajorStepTimeSoTheEdgeIsNotSmeared) {
  BlockHarness h(make_block("step", "{time: 1.5, initial: 0, final: 1}"), {});
  EXPECT_EQ(h.outputs(1.5, /*t_major=*/1.4)[0], 0);
  EXPECT_EQ(h.outputs(1.6, /*t_major=*/1.5)[0], 1);
  EXPECT_EQ(h.outputs(1.55, /*t_major=*/1.5)[0], 1);
}

TEST(StepBlock, DeclaresItsEdgeAsABreakpoint) {
  BlockHarness h(make_block("step", "{time: 2}"), {});
  EXPECT_EQ(h.breakpoints(10), (std::vector<double>{2}));
  EXPECT_TRUE(h.breakpoints(1).empty());  // after t_end
}

TEST(StepBlock, StepAtTimeZeroNeedsNoBreakpointAndStartsAtFinal) {
  BlockHarness h(make_block("step", "{time: 0, initial: 3, final: 5}"), {});
  EXPECT_TRUE(h.breakpoints(10).empty());
  EXPECT_EQ(h.outputs(0.0)[0], 5);
}

TEST(StepBlock, DefaultsAreSimulinks) {
  BlockHarness h(make_block("step", "{}"), {});  // time 1, 0 -> 1
  EXPECT_EQ(h.outputs(0.99)[0], 0);
  EXPECT_EQ(h.outputs(1.0)[0], 1);
}

TEST(StepBlock, VectorsStepEachComponentAtItsOwnTime) {
  BlockHarness h(make_block("step", "{time: [1, 2], initial: 0, final: [5, 6]}"), {});
  ASSERT_EQ(h.output_width(0), 2);
  EXPECT_EQ(h.outputs(0.5), (std::vector<double>{0, 0}));
  EXPECT_EQ(h.outputs(1.5), (std::vector<double>{5, 0}));
  EXPECT_EQ(h.outputs(2.0), (std::vector<double>{5, 6}));
  EXPECT_EQ(h.breakpoints(10), (std::vector<double>{1, 2}));
}

TEST(StepBlock, MismatchedVectorLengthsAreAnInputError) {
  EXPECT_THROW(make_block("step", "{initial: [1, 2], final: [1, 2, 3]}"), InputError);
}

}  // namespace
}  // namespace blocksim
