#include <gtest/gtest.h>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::expect_input_errors;
using testing::make_block;
using testing::refused_with;

TEST(SumBlock, OneSignPerInput) {
  BlockHarness h(make_block("sum", "{signs: '+-+'}"), {2, 2, 2});
  ASSERT_EQ(h.block().input_ports().size(), 3u);
  EXPECT_EQ(h.block().input_ports()[2].name, "u3");
  h.set_input(0, {1, 2});
  h.set_input(1, {3, 5});
  h.set_input(2, {10, 20});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{8, 17}));
}

TEST(SumBlock, DefaultAddsTwoInputs) {
  BlockHarness h(make_block("sum", "{}"), {1, 1});
  h.set_input(0, {2});
  h.set_input(1, {5});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{7}));
}

TEST(SumBlock, ScalarInputsBroadcastToTheVectorWidth) {
  BlockHarness h(make_block("sum", "{signs: '+-'}"), {3, 1});
  ASSERT_EQ(h.output_width(0), 3);
  h.set_input(0, {1, 2, 3});
  h.set_input(1, {1});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{0, 1, 2}));
  BlockHarness first_scalar(make_block("sum", "{signs: '-+'}"), {1, 2});
  ASSERT_EQ(first_scalar.output_width(0), 2);
  first_scalar.set_input(0, {1});
  first_scalar.set_input(1, {4, 6});
  EXPECT_EQ(first_scalar.outputs(0), (std::vector<double>{3, 5}));
}

TEST(SumBlock, SingleSignSumsTheComponents) {
  BlockHarness h(make_block("sum", "{signs: '-'}"), {3});
  ASSERT_EQ(h.output_width(0), 1);
  EXPECT_EQ(h.block().input_ports()[0].name, "u");
  h.set_input(0, {1, 2, 3});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{-6}));
}

TEST(SumBlock, SpacersAreIgnored) {
  BlockHarness h(make_block("sum", "{signs: '|+-'}"), {1, 1});
  h.set_input(0, {2});
  h.set_input(1, {5});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{-3}));
}

TEST(SumBlock, MismatchedVectorWidthsAreAnInputError) {
  EXPECT_TRUE(
      refused_with("sum", "{signs: '++'}", {2, 3}, "input u1 has width 2 but the widest input has width 3"));
}

TEST(SumBlock, BadSignsAreAnInputError) {
  expect_input_errors("sum", {"{signs: '+*'}", "{signs: ''}"});
}

// Partials: each input's sign, on the diagonal, or down the whole column for a broadcast scalar; the reducing
// form's sign across its one row.
TEST(SumBlock, PartialsAreTheSigns) {
  BlockHarness h(make_block("sum", "{signs: '+-'}"), {3, 1});
  EXPECT_EQ(Eigen::MatrixXd(h.partials(0).dy_du(0, 0)), Eigen::MatrixXd::Identity(3, 3));
  EXPECT_EQ(Eigen::MatrixXd(h.partials(0).dy_du(0, 1)), Eigen::MatrixXd::Constant(3, 1, -1));
  h.set_input(0, {1, 2, 3});
  h.set_input(1, {0.5});
  testing::expect_partials_match_central_differences(h);
  BlockHarness reduce(make_block("sum", "{signs: '-'}"), {3});
  EXPECT_EQ(Eigen::MatrixXd(reduce.partials(0).dy_du(0, 0)), Eigen::MatrixXd::Constant(1, 3, -1));
}

}  // namespace
}  // namespace blocksim
