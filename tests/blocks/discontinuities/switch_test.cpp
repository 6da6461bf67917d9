#include <gtest/gtest.h>

#include "tests/support/block_harness.hpp"
#include "tests/support/error_text.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;

// u1 = 10, u3 = -10, u2 swept over the threshold 1.
std::vector<double> sweep(const char* params) {
  BlockHarness h(make_block("switch", params), {1, 1, 1});
  h.set_input(0, {10});
  h.set_input(2, {-10});
  std::vector<double> ys;
  double t = 0;
  for (double u2 : {0.0, 1.0, 2.0, -1.0}) {
    h.set_input(1, {u2});
    ys.push_back(h.outputs(t)[0]);
    t += 0.1;
  }
  return ys;
}

TEST(SwitchBlock, Criteria) {
  EXPECT_EQ(sweep("{threshold: 1}"), (std::vector<double>{-10, 10, 10, -10}));  // u2>=threshold
  EXPECT_EQ(sweep("{criteria: 'u2>threshold', threshold: 1}"), (std::vector<double>{-10, -10, 10, -10}));
  EXPECT_EQ(sweep("{criteria: u2 > threshold, threshold: 1}"), (std::vector<double>{-10, -10, 10, -10}));
  EXPECT_EQ(sweep("{criteria: u2~=0, threshold: 1}"), (std::vector<double>{-10, 10, 10, 10}));
  EXPECT_EQ(sweep("{criteria: u2!=0}"), (std::vector<double>{-10, 10, 10, 10}));
}

// Modes: 1 where u1 passes, 3 where u3 does, decided at major steps and held at the stages between.
TEST(SwitchBlock, SolverStagesHoldTheChoice) {
  BlockHarness h(make_block("switch", "{}"), {2, 2, 2});
  EXPECT_EQ(h.modes(), (std::vector<double>{3, 3}));
  h.set_input(0, {1, 2});
  h.set_input(1, {1, -1});
  h.set_input(2, {5, 6});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{1, 6}));
  EXPECT_EQ(h.modes(), (std::vector<double>{1, 3}));
  h.set_input(0, {1.5, 2.5});
  h.set_input(1, {-1, 1});
  EXPECT_EQ(h.outputs(0.1, 0, false), (std::vector<double>{1.5, 6}));
  EXPECT_FALSE(h.event(0.1, {-1, 1}));
  EXPECT_EQ(h.output(), (std::vector<double>{5, 2.5}));
}

// A u2 of width 1 chooses for every component; u1 and u3 of width 1 are broadcast.
TEST(SwitchBlock, ScalarInputsBroadcast) {
  BlockHarness h(make_block("switch", "{threshold: 0.5}"), {3, 1, 1});
  ASSERT_EQ(h.output_width(0), 3);
  ASSERT_EQ(h.block().num_modes(), 1);
  h.set_input(0, {1, 2, 3});
  h.set_input(1, {0.5});
  h.set_input(2, {-7});
  EXPECT_EQ(h.outputs(0), (std::vector<double>{1, 2, 3}));
  h.set_input(1, {0.25});
  EXPECT_EQ(h.outputs(0.1), (std::vector<double>{-7, -7, -7}));
}

// u2 - threshold per component of u2; u2 itself for u2~=0.
TEST(SwitchBlock, Surfaces) {
  BlockHarness h(make_block("switch", "{threshold: [1, -1]}"), {2, 2, 2});
  EXPECT_EQ(h.block().crossing_directions(), std::vector<Crossing>(2, Crossing::Either));
  h.set_input(1, {0.5, 0.5});
  EXPECT_EQ(h.zero_crossings(0), (std::vector<double>{-0.5, 1.5}));
  BlockHarness nz(make_block("switch", "{criteria: 'u2~=0', threshold: 3}"), {1, 1, 1});
  nz.set_input(1, {0.5});
  EXPECT_EQ(nz.zero_crossings(0), (std::vector<double>{0.5}));
}

TEST(SwitchBlock, RefusedParameters) {
  const std::string text = testing::error_text([] { make_block("switch", "{criteria: 'u2>=treshold'}"); });
  EXPECT_NE(text.find("unknown criteria 'u2>=treshold'"), std::string::npos) << text;
  EXPECT_NE(text.find("did you mean 'u2>=threshold'?"), std::string::npos) << text;
  EXPECT_TRUE(testing::refused_with("switch", "{}", {2, 3, 3}, "input u1 has width 2"));
  EXPECT_TRUE(testing::refused_with("switch", "{threshold: [1, 2]}", {3, 3, 3}, "threshold"));
}

// Partials: 1 from the input the held mode passes (a broadcast one down its single column), 0 from u2.
TEST(SwitchBlock, PartialsFollowTheHeldChoice) {
  BlockHarness h(make_block("switch", "{}"), {2, 2, 1});
  h.set_input(0, {1, 2});
  h.set_input(1, {1, -1});
  h.set_input(2, {5});
  h.outputs(0);  // modes: u1 passes in the first component, u3 in the second
  Partials& d = h.partials(0.1);
  EXPECT_EQ(Eigen::MatrixXd(d.dy_du(0, 0)), (Eigen::MatrixXd(2, 2) << 1, 0, 0, 0).finished());
  EXPECT_EQ(Eigen::MatrixXd(d.dy_du(0, 1)), Eigen::MatrixXd::Zero(2, 2));
  EXPECT_EQ(Eigen::MatrixXd(d.dy_du(0, 2)), (Eigen::MatrixXd(2, 1) << 0, 1).finished());
  testing::expect_partials_match_central_differences(h, 0.1);
}

}  // namespace
}  // namespace blocksim
