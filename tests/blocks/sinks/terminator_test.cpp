#include <gtest/gtest.h>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

// It never reads its input (so it cannot close an algebraic loop) and has no outputs or states.
TEST(TerminatorBlock, AcceptsAnyWidthAndDoesNothing) {
  for (int width : {1, 7}) {
    BlockHarness h(make_block("terminator", "{}"), {width});
    EXPECT_FALSE(h.block().input_ports()[0].feedthrough);
    EXPECT_TRUE(h.block().output_ports().empty());
    EXPECT_EQ(h.block().num_continuous_states() + h.block().num_discrete_states(), 0);
    h.block().outputs(BlockIo{});  // a BlockIo with no wiring at all: it must touch nothing
  }
}

}  // namespace
}  // namespace blocksim
