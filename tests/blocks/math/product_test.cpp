#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

TEST(ProductBlock, DefaultMultipliesTwoInputsElementwise) {
  BlockHarness h(make_block("product", "{}"), {2, 2});
  h.set_input(0, {2, 3});
  h.set_input(1, {4, -5});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{8, -15}));
}

TEST(ProductBlock, SlashDivides) {
  BlockHarness h(make_block("product", "{ops: '*/'}"), {2, 2});
  h.set_input(0, {8, 9});
  h.set_input(1, {2, 3});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{4, 3}));
  BlockHarness first(make_block("product", "{ops: '/*'}"), {1, 1});  // (1/u1)*u2
  first.set_input(0, {4});
  first.set_input(1, {2});
  EXPECT_EQ(first.outputs(0), (std::vector<double>{0.5}));
}

TEST(ProductBlock, ScalarInputsBroadcast) {
  BlockHarness h(make_block("product", "{ops: '**/'}"), {3, 1, 1});
  ASSERT_EQ(h.output_width(0), 3);
  h.set_input(0, {1, 2, 3});
  h.set_input(1, {6});
  h.set_input(2, {2});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{3, 6, 9}));
}

TEST(ProductBlock, SingleOpReducesTheComponents) {
  BlockHarness prod(make_block("product", "{ops: '*'}"), {3});
  ASSERT_EQ(prod.output_width(0), 1);
  prod.set_input(0, {2, 3, 4});
  EXPECT_EQ(prod.outputs(0), (std::vector<double>{24}));
  BlockHarness recip(make_block("product", "{ops: '/'}"), {2});
  recip.set_input(0, {2, 4});
  EXPECT_EQ(recip.outputs(0), (std::vector<double>{0.125}));
}

// No check of its own: Inf reaches the simulator, which stops the run naming this block.
TEST(ProductBlock, DivisionByZeroGivesInf) {
  BlockHarness h(make_block("product", "{ops: '*/'}"), {1, 1});
  h.set_input(0, {1});
  h.set_input(1, {0});
  EXPECT_TRUE(std::isinf(h.outputs(0)[0]));
}

TEST(ProductBlock, MismatchedWidthsAndBadOpsAreInputErrors) {
  EXPECT_THROW(BlockHarness(make_block("product", "{}"), {2, 3}), InputError);
  EXPECT_THROW(make_block("product", "{ops: '*+'}"), InputError);
}

// Partials of y = u1 ./ u2 at u1 = (2, 3), u2 = (4, 5): diag(1/4, 1/5) and diag(-2/16, -3/25).
TEST(ProductBlock, PartialsOfAQuotient) {
  BlockHarness h(make_block("product", "{ops: '*/'}"), {2, 2});
  h.set_input(0, {2, 3});
  h.set_input(1, {4, 5});
  EXPECT_EQ(Eigen::MatrixXd(h.partials(0).dy_du(0, 0)),
            Eigen::Vector2d(0.25, 0.2).asDiagonal().toDenseMatrix());
  EXPECT_EQ(Eigen::MatrixXd(h.partials(0).dy_du(0, 1)),
            Eigen::Vector2d(-2.0 / 16, -3.0 / 25).asDiagonal().toDenseMatrix());
  testing::expect_partials_match_central_differences(h);
}

// A broadcast scalar factor reaches every component: y = u1 * s, dy/ds = u1; dy/du1 = s I.
TEST(ProductBlock, PartialsOfABroadcastFactor) {
  BlockHarness h(make_block("product", "{ops: '**'}"), {3, 1});
  h.set_input(0, {1, -2, 4});
  h.set_input(1, {3});
  EXPECT_EQ(Eigen::MatrixXd(h.partials(0).dy_du(0, 1)), Eigen::MatrixXd(Eigen::Vector3d(1, -2, 4)));
  EXPECT_EQ(Eigen::MatrixXd(h.partials(0).dy_du(0, 0)), 3 * Eigen::MatrixXd::Identity(3, 3));
  testing::expect_partials_match_central_differences(h);
}

// The reducing forms: d(u1 u2 u3)/du at (2, 3, 0) is (0, 0, 6), the product of the others, not 0/0; d(1/(u1
// u2))/du at (2, 4) is (-4, -2) / 64.
TEST(ProductBlock, PartialsOfTheReducingForms) {
  BlockHarness prod(make_block("product", "{ops: '*'}"), {3});
  prod.set_input(0, {2, 3, 0});
  EXPECT_EQ(Eigen::MatrixXd(prod.partials(0).dy_du(0, 0)), (Eigen::MatrixXd(1, 3) << 0, 0, 6).finished());
  BlockHarness inv(make_block("product", "{ops: '/'}"), {2});
  inv.set_input(0, {2, 4});
  EXPECT_EQ(Eigen::MatrixXd(inv.partials(0).dy_du(0, 0)),
            (Eigen::MatrixXd(1, 2) << -1.0 / 16, -1.0 / 32).finished());
  testing::expect_partials_match_central_differences(inv);
}

}  // namespace
}  // namespace blocksim
