#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

const char* kOscillator = "{A: [[0, 1], [-2, -3]], B: [[0], [1]], C: [[1, 0]], x0: [1, 2]}";

TEST(StateSpaceBlock, DerivativeAndOutputAtAKnownState) {
  BlockHarness h(make_block("state_space", kOscillator), {1});
  EXPECT_FALSE(h.block().input_ports()[0].feedthrough);  // D defaults to 0
  EXPECT_EQ(h.x(), (std::vector<double>{1, 2}));
  h.set_input(0, {5});
  EXPECT_EQ(h.derivatives(0), (std::vector<double>{2, -3}));  // [2; -2 - 6 + 5]
  EXPECT_EQ(h.outputs(0), (std::vector<double>{1}));
}

TEST(StateSpaceBlock, NonzeroDMeansFeedthrough) {
  BlockHarness h(make_block("state_space", "{A: -1, B: 1, C: 2, D: 0.5}"), {1});
  EXPECT_TRUE(h.block().input_ports()[0].feedthrough);
  h.x()[0] = 3;
  h.set_input(0, {4});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{8}));  // 2*3 + 0.5*4
}

TEST(StateSpaceBlock, MimoMatchesTheMatrixProducts) {
  // 3 states, 2 inputs, 2 outputs.
  Eigen::MatrixXd a(3, 3), b(3, 2), c(2, 3), d(2, 2);
  a << -1, 0.5, 0, 0.2, -2, 1, 0, -0.3, -0.7;
  b << 1, 0, 0, 2, -1, 0.5;
  c << 1, 1, 0, 0, -1, 3;
  d << 0, 0.1, 0.2, 0;
  BlockHarness h(
      make_block("state_space",
                 "{A: [[-1, 0.5, 0], [0.2, -2, 1], [0, -0.3, -0.7]], B: [[1, 0], [0, 2], [-1, 0.5]],"
                 " C: [[1, 1, 0], [0, -1, 3]], D: [[0, 0.1], [0.2, 0]], x0: [0.3, -0.4, 0.9]}"),
      {2});
  ASSERT_EQ(h.output_width(0), 2);
  const Eigen::Vector3d x(0.3, -0.4, 0.9);
  const Eigen::Vector2d u(1.5, -2.0);
  h.set_input(0, {u(0), u(1)});
  const Eigen::Vector3d xdot = a * x + b * u;
  const Eigen::Vector2d y = c * x + d * u;
  const auto got_xdot = h.derivatives(0);
  const auto got_y = h.outputs(0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got_xdot[i], xdot(i), 1e-15);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(got_y[i], y(i), 1e-15);
}

TEST(StateSpaceBlock, ScalarX0AppliesToEveryState) {
  BlockHarness h(make_block("state_space", "{A: [[0, 1], [0, 0]], B: [[0], [1]], C: [[1, 0]], x0: 0.5}"),
                 {1});
  EXPECT_EQ(h.x(), (std::vector<double>{0.5, 0.5}));
}

TEST(StateSpaceBlock, ARowListForAColumnBIsAnInputErrorWithAHint) {
  try {
    make_block("state_space", "{A: [[0, 1], [0, 0]], B: [0, 1], C: [[1, 0]]}");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[[b1], [b2]"), std::string::npos) << e.what();
  }
}

TEST(StateSpaceBlock, BadShapesAreInputErrors) {
  EXPECT_THROW(make_block("state_space", "{A: [[0, 1]], B: 1, C: 1}"), InputError);  // A not square
  EXPECT_THROW(make_block("state_space", "{A: [[0, 1], [0, 0]], B: [[0], [1]], C: [[1, 0, 0]]}"),  // C cols
               InputError);
  EXPECT_THROW(make_block("state_space", "{A: -1, B: 1, C: 1, D: [[1, 2]]}"), InputError);  // D shape
  EXPECT_THROW(make_block("state_space", "{A: -1, B: 1}"), InputError);                     // C missing
  EXPECT_THROW(BlockHarness(make_block("state_space", kOscillator), {2}), InputError);      // u width
}

// Partials: the four matrices themselves.
TEST(StateSpaceBlock, PartialsAreTheMatrices) {
  BlockHarness h(make_block("state_space",
                            "{A: [[0, 1], [-2, -0.5]], B: [[0, 1], [1, 0]], C: [[1, 3]], D: [[0.5, -1]]}"),
                 {2});
  Partials& d = h.partials(0);
  EXPECT_EQ(Eigen::MatrixXd(d.dxdot_dx()), (Eigen::MatrixXd(2, 2) << 0, 1, -2, -0.5).finished());
  EXPECT_EQ(Eigen::MatrixXd(d.dxdot_du(0)), (Eigen::MatrixXd(2, 2) << 0, 1, 1, 0).finished());
  EXPECT_EQ(Eigen::MatrixXd(d.dy_dx(0)), (Eigen::MatrixXd(1, 2) << 1, 3).finished());
  EXPECT_EQ(Eigen::MatrixXd(d.dy_du(0, 0)), (Eigen::MatrixXd(1, 2) << 0.5, -1).finished());
  h.x() = {0.4, -1.2};
  h.set_input(0, {2, 0.1});
  testing::expect_partials_match_central_differences(h);
}

}  // namespace
}  // namespace blocksim
