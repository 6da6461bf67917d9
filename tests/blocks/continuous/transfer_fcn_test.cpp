#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::expect_input_errors;
using testing::make_block;
using cd = std::complex<double>;

TEST(TransferFcnBlock, FirstOrderLagDerivativeAtAKnownState) {
  BlockHarness h(make_block("transfer_fcn", "{num: [1], den: [1, 1]}"), {1});  // 1/(s+1)
  EXPECT_FALSE(h.block().input_ports()[0].feedthrough);
  ASSERT_EQ(h.x().size(), 1u);
  EXPECT_EQ(h.x()[0], 0);
  h.x()[0] = 2;
  h.set_input(0, {5});
  EXPECT_EQ(h.derivatives(0)[0], 3);  // x' = u - x
  EXPECT_EQ(h.outputs(0)[0], 2);      // y = x
}

TEST(TransferFcnBlock, DenominatorIsMadeMonic) {
  BlockHarness h(make_block("transfer_fcn", "{num: [2], den: [2, 4]}"), {1});  // 1/(s+2)
  h.x()[0] = 1;
  h.set_input(0, {0});
  EXPECT_EQ(h.derivatives(0)[0], -2);
  EXPECT_EQ(h.outputs(0)[0], 1);
}

TEST(TransferFcnBlock, SecondOrderControllableCanonicalForm) {
  // 1/(s^2 + 3s + 2): x1' = u - 3 x1 - 2 x2, x2' = x1, y = x2.
  BlockHarness h(make_block("transfer_fcn", "{num: 1, den: [1, 3, 2]}"), {1});
  ASSERT_EQ(h.x().size(), 2u);
  h.x() = {1, 2};
  h.set_input(0, {4});
  EXPECT_EQ(h.derivatives(0), (std::vector<double>{-3, 1}));
  EXPECT_EQ(h.outputs(0)[0], 2);
}

TEST(TransferFcnBlock, BiproperHasFeedthroughAndTheRightDcGain) {
  BlockHarness h(make_block("transfer_fcn", "{num: [1, 3], den: [1, 1]}"), {1});  // (s+3)/(s+1) = 1 + 2/(s+1)
  EXPECT_TRUE(h.block().input_ports()[0].feedthrough);
  h.set_input(0, {1});
  h.x()[0] = 1;  // the equilibrium for u = 1: x' = 0
  EXPECT_EQ(h.derivatives(0)[0], 0);
  EXPECT_EQ(h.outputs(0)[0], 3);  // H(0) = 3
}

TEST(TransferFcnBlock, LeadingZerosAreIgnoredAndAConstantIsAGain) {
  BlockHarness strictly(make_block("transfer_fcn", "{num: [0, 1], den: [1, 1]}"), {1});
  EXPECT_FALSE(strictly.block().input_ports()[0].feedthrough);
  BlockHarness gain(make_block("transfer_fcn", "{num: 3, den: 2}"), {1});
  EXPECT_TRUE(gain.block().input_ports()[0].feedthrough);
  EXPECT_EQ(gain.x().size(), 0u);
  gain.set_input(0, {4});
  EXPECT_EQ(gain.outputs(0)[0], 6);
}

// Reads (A, B, C, D) back from the block by probing, then checks C (sI - A)^-1 B + D = num(s)/den(s) at
// complex points: the realisation is the transfer function, whatever its form.
void expect_realises(const std::string& yaml, const std::vector<double>& num,
                     const std::vector<double>& den) {
  BlockHarness h(make_block("transfer_fcn", yaml), {1});
  const int n = static_cast<int>(h.x().size());
  ASSERT_EQ(n, static_cast<int>(den.size()) - 1);
  Eigen::MatrixXd a(n, n), b(n, 1), c(1, n), d(1, 1);
  for (int j = 0; j < n; ++j) {
    h.x().assign(n, 0.0);
    h.x()[j] = 1;
    h.set_input(0, {0});
    for (int i = 0; i < n; ++i) a(i, j) = h.derivatives(0)[i];
    c(0, j) = h.outputs(0)[0];
  }
  h.x().assign(n, 0.0);
  h.set_input(0, {1});
  for (int i = 0; i < n; ++i) b(i, 0) = h.derivatives(0)[i];
  d(0, 0) = h.outputs(0)[0];
  auto poly = [](const std::vector<double>& p, cd s) {
    cd v = 0;
    for (double coef : p) v = v * s + coef;
    return v;
  };
  for (cd s : {cd(0.5, 1.2), cd(-0.3, 2.0), cd(3.0, 0.0)}) {
    const Eigen::MatrixXcd si = s * Eigen::MatrixXcd::Identity(n, n) - a.cast<cd>();
    const cd h_ss = (c.cast<cd>() * si.inverse() * b.cast<cd>())(0, 0) + d(0, 0);
    const cd h_tf = poly(num, s) / poly(den, s);
    EXPECT_NEAR(std::abs(h_ss - h_tf), 0.0, 1e-12 * std::abs(h_tf)) << yaml << " at s = " << s;
  }
}

TEST(TransferFcnBlock, RealisationMatchesTheTransferFunction) {
  expect_realises("{num: [2, 3, 1], den: [1, 4, 5, 6]}", {2, 3, 1}, {1, 4, 5, 6});
  expect_realises("{num: [1, 0, 1], den: [2, 1, 3]}", {1, 0, 1}, {2, 1, 3});
  expect_realises("{num: [-1, 2, 0, 5], den: [0.5, 1, 2, 3, 4]}", {-1, 2, 0, 5}, {0.5, 1, 2, 3, 4});
}

TEST(TransferFcnBlock, ImproperOrZeroDenominatorIsAnInputError) {
  expect_input_errors("transfer_fcn", {"{num: [1, 0, 0], den: [1, 1]}", "{num: 1, den: [0, 0]}"});
}

// A zero leading denominator coefficient is refused, as Simulink does, rather than dropped: [0, 1, 2] written
// for a second-order s^2 + 2 s would otherwise become the first-order s + 2 without a word.
TEST(TransferFcnBlock, ZeroLeadingDenominatorCoefficientIsAnInputError) {
  try {
    BlockHarness(make_block("transfer_fcn", "{num: [1], den: [0, 1, 2]}"), {1});
    ADD_FAILURE() << "den [0, 1, 2] was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("zero leading coefficient"), std::string::npos) << e.what();
  }
}

TEST(TransferFcnBlock, VectorInputIsAnInputError) {
  EXPECT_THROW(BlockHarness(make_block("transfer_fcn", "{}"), {2}), InputError);
}

// Partials of the realisation of (2 s^2 + s + 1) / (s^2 + 2 s + 5): a = (2, 5), b0 = 2, so c = (1 - 2*2,
// 1 - 5*2) = (-3, -9), d = 2; x1' = -2 x1 - 5 x2 + u, x2' = x1.
TEST(TransferFcnBlock, PartialsAreTheRealisation) {
  BlockHarness h(make_block("transfer_fcn", "{num: [2, 1, 1], den: [1, 2, 5]}"), {1});
  Partials& d = h.partials(0);
  EXPECT_EQ(Eigen::MatrixXd(d.dy_dx(0)), (Eigen::MatrixXd(1, 2) << -3, -9).finished());
  EXPECT_EQ(Eigen::MatrixXd(d.dy_du(0, 0)), (Eigen::MatrixXd(1, 1) << 2).finished());
  EXPECT_EQ(Eigen::MatrixXd(d.dxdot_dx()), (Eigen::MatrixXd(2, 2) << -2, -5, 1, 0).finished());
  EXPECT_EQ(Eigen::MatrixXd(d.dxdot_du(0)), (Eigen::MatrixXd(2, 1) << 1, 0).finished());
  h.x() = {0.7, -0.2};
  h.set_input(0, {1.5});
  testing::expect_partials_match_central_differences(h);
}

}  // namespace
}  // namespace blocksim
