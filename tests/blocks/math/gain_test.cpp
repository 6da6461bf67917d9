#include <gtest/gtest.h>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::refused_with;

TEST(GainBlock, ScalarScalesEveryComponent) {
  BlockHarness h(make_block("gain", "{k: 3}"), {2});
  ASSERT_EQ(h.output_width(0), 2);
  h.set_input(0, {1.5, -2});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{4.5, -6}));
}

TEST(GainBlock, ListIsElementwise) {
  BlockHarness h(make_block("gain", "{k: [1, 2, 3]}"), {3});
  ASSERT_EQ(h.output_width(0), 3);
  h.set_input(0, {4, 5, 6});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{4, 10, 18}));
}

TEST(GainBlock, ListSpreadsAScalarInput) {
  BlockHarness h(make_block("gain", "{k: [1, 2, 3]}"), {1});
  ASSERT_EQ(h.output_width(0), 3);
  h.set_input(0, {2});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{2, 4, 6}));
}

TEST(GainBlock, MatrixMultipliesAndGivesRowsOutputs) {
  BlockHarness h(make_block("gain", "{k: [[1, 2, 3], [4, 5, 6]]}"), {3});
  ASSERT_EQ(h.output_width(0), 2);
  h.set_input(0, {1, 1, 2});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{9, 21}));  // 1+2+6, 4+5+12
}

TEST(GainBlock, OneByOneMatrixAndOneRowMatrix) {
  BlockHarness one(make_block("gain", "{k: [[2]]}"), {1});
  one.set_input(0, {3});
  EXPECT_EQ(one.outputs(0), (std::vector<double>{6}));
  BlockHarness row(make_block("gain", "{k: [[1, -1]]}"), {2});  // a row matrix: a difference, width 1
  ASSERT_EQ(row.output_width(0), 1);
  row.set_input(0, {5, 3});
  EXPECT_EQ(row.outputs(0), (std::vector<double>{2}));
}

TEST(GainBlock, MatrixWidthMismatchNamesBothShapes) {
  EXPECT_TRUE(refused_with("gain", "{k: [[1, 2, 3], [4, 5, 6]]}", {4},
                           "block 'blk': gain k is 2x3 but input u has width 4"));
}

TEST(GainBlock, ElementwiseWidthMismatchIsAnInputError) {
  EXPECT_THROW(BlockHarness(make_block("gain", "{k: [1, 2, 3]}"), {2}), InputError);
}

// Partials (Block::partials): dy/du is k I, diag(k), a column k for a spread scalar, or K itself.
TEST(GainBlock, PartialsAreTheGain) {
  BlockHarness scalar(make_block("gain", "{k: 3}"), {2});
  EXPECT_EQ(Eigen::MatrixXd(scalar.partials(0).dy_du(0, 0)),
            (Eigen::MatrixXd(2, 2) << 3, 0, 0, 3).finished());
  BlockHarness list(make_block("gain", "{k: [1, 2, 3]}"), {3});
  EXPECT_EQ(Eigen::MatrixXd(list.partials(0).dy_du(0, 0)),
            Eigen::Vector3d(1, 2, 3).asDiagonal().toDenseMatrix());
  BlockHarness spread(make_block("gain", "{k: [1, 2, 3]}"), {1});
  EXPECT_EQ(Eigen::MatrixXd(spread.partials(0).dy_du(0, 0)), Eigen::MatrixXd(Eigen::Vector3d(1, 2, 3)));
  BlockHarness matrix(make_block("gain", "{k: [[1, 2, 3], [4, 5, 6]]}"), {3});
  EXPECT_EQ(Eigen::MatrixXd(matrix.partials(0).dy_du(0, 0)),
            (Eigen::MatrixXd(2, 3) << 1, 2, 3, 4, 5, 6).finished());
  matrix.set_input(0, {0.3, -1, 2});
  testing::expect_partials_match_central_differences(matrix);
}

}  // namespace
}  // namespace blocksim
