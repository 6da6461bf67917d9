#include <gtest/gtest.h>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::refused_with;

TEST(DemuxBlock, CountSplitsEqually) {
  BlockHarness h(make_block("demux", "{outputs: 3}"), {6});
  ASSERT_EQ(h.block().output_ports().size(), 3u);
  EXPECT_EQ(h.block().output_ports()[2].name, "y3");
  h.set_input(0, {1, 2, 3, 4, 5, 6});
  h.outputs(0);
  EXPECT_EQ(h.output(0), (std::vector<double>{1, 2}));
  EXPECT_EQ(h.output(1), (std::vector<double>{3, 4}));
  EXPECT_EQ(h.output(2), (std::vector<double>{5, 6}));
}

TEST(DemuxBlock, WidthList) {
  BlockHarness h(make_block("demux", "{outputs: [1, 3]}"), {4});
  EXPECT_EQ(h.output_width(0), 1);
  EXPECT_EQ(h.output_width(1), 3);
  h.set_input(0, {9, 8, 7, 6});
  h.outputs(0);
  EXPECT_EQ(h.output(0), (std::vector<double>{9}));
  EXPECT_EQ(h.output(1), (std::vector<double>{8, 7, 6}));
}

TEST(DemuxBlock, MinusOneTakesTheRest) {
  BlockHarness h(make_block("demux", "{outputs: [-1, 2]}"), {5});
  EXPECT_EQ(h.output_width(0), 3);
  EXPECT_EQ(h.output_width(1), 2);
  h.set_input(0, {1, 2, 3, 4, 5});
  h.outputs(0);
  EXPECT_EQ(h.output(0), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(h.output(1), (std::vector<double>{4, 5}));
}

TEST(DemuxBlock, WidthsThatDoNotAddUpAreInputErrors) {
  EXPECT_TRUE(
      refused_with("demux", "{outputs: 3}", {4}, "width 4, which cannot be split into 3 equal outputs"));
  EXPECT_THROW(BlockHarness(make_block("demux", "{outputs: [1, 2]}"), {4}), InputError);
  EXPECT_THROW(BlockHarness(make_block("demux", "{outputs: [2, -1]}"), {2}), InputError);
}

TEST(DemuxBlock, TwoInheritedWidthsAreAnInputError) {
  EXPECT_THROW(make_block("demux", "{outputs: [-1, -1, 2]}"), InputError);
}

// Partials: each output's identity at its columns of u.
TEST(DemuxBlock, PartialsPickEachPiece) {
  BlockHarness h(make_block("demux", "{outputs: [1, 2]}"), {3});
  EXPECT_EQ(Eigen::MatrixXd(h.partials(0).dy_du(0, 0)), (Eigen::MatrixXd(1, 3) << 1, 0, 0).finished());
  EXPECT_EQ(Eigen::MatrixXd(h.partials(0).dy_du(1, 0)),
            (Eigen::MatrixXd(2, 3) << 0, 1, 0, 0, 0, 1).finished());
  h.set_input(0, {4, 5, 6});
  testing::expect_partials_match_central_differences(h);
}

}  // namespace
}  // namespace blocksim
