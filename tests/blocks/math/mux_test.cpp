#include <gtest/gtest.h>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::expect_input_errors;
using testing::make_block;

TEST(MuxBlock, CountConcatenatesInputsOfAnyWidth) {
  BlockHarness h(make_block("mux", "{inputs: 3}"), {1, 2, 3});
  ASSERT_EQ(h.block().input_ports().size(), 3u);
  EXPECT_EQ(h.block().input_ports()[1].name, "u2");
  ASSERT_EQ(h.output_width(0), 6);
  h.set_input(0, {1});
  h.set_input(1, {2, 3});
  h.set_input(2, {4, 5, 6});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{1, 2, 3, 4, 5, 6}));
}

TEST(MuxBlock, DefaultIsTwoInputs) {
  BlockHarness h(make_block("mux", "{}"), {2, 1});
  EXPECT_EQ(h.output_width(0), 3);
}

TEST(MuxBlock, WidthListDeclaresInputWidths) {
  auto block = make_block("mux", "{inputs: [2, -1]}");
  EXPECT_EQ(block->input_ports()[0].width, 2);
  EXPECT_EQ(block->input_ports()[1].width, kInherit);
  BlockHarness h(std::move(block), {2, 3});
  EXPECT_EQ(h.output_width(0), 5);
}

TEST(MuxBlock, OutputWidthWaitsForEveryInput) {
  auto block = make_block("mux", "{inputs: 2}");
  std::vector<int> in{3, 0}, out{0};
  block->infer_widths(in, out);
  EXPECT_EQ(out[0], 0);
  in[1] = 2;
  block->infer_widths(in, out);
  EXPECT_EQ(out[0], 5);
}

TEST(MuxBlock, WiredWidthDifferentFromTheListIsAnInputError) {
  EXPECT_THROW(BlockHarness(make_block("mux", "{inputs: [2, 2]}"), {2, 3}), InputError);
}

TEST(MuxBlock, BadCountsAreInputErrors) {
  expect_input_errors("mux", {"{inputs: 0}", "{inputs: 1.5}", "{inputs: [2, 0]}"});
}

// Partials: each input's identity at its rows of y.
TEST(MuxBlock, PartialsPlaceEachInput) {
  BlockHarness h(make_block("mux", "{inputs: 2}"), {2, 1});
  EXPECT_EQ(Eigen::MatrixXd(h.partials(0).dy_du(0, 0)),
            (Eigen::MatrixXd(3, 2) << 1, 0, 0, 1, 0, 0).finished());
  EXPECT_EQ(Eigen::MatrixXd(h.partials(0).dy_du(0, 1)), (Eigen::MatrixXd(3, 1) << 0, 0, 1).finished());
  h.set_input(0, {1, 2});
  h.set_input(1, {3});
  testing::expect_partials_match_central_differences(h);
}

}  // namespace
}  // namespace blocksim
