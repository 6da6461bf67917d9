// diagrams/puma560/trajectory_ctc.yaml: a jtraj move of the six PUMA joints tracked by computed torque with
// the arm's own model. With the feed-forward the error obeys e'' + kd e' + kp e = 0 from rest at zero, so it
// is zero but for the solver's error, and the arm ends at the goal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

std::string source(const std::string& rel) {
  return std::string(BLOCKSIM_SOURCE_DIR) + "/" + rel;
}

TEST(TrajectoryCtc, ComputedTorqueTracksTheQuinticExactly) {
  auto d = Diagram::load(source("diagrams/puma560/trajectory_ctc.yaml"));
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const double goal[6] = {0.8, -0.6, 0.5, 1.0, -0.7, 1.2};
  for (int j = 0; j < 6; ++j) {
    const std::string n = std::to_string(j + 1);
    const auto e = testing::column(ctx, "error", "e" + n);
    double worst = 0;
    for (double v : e) worst = std::max(worst, std::abs(v));
    EXPECT_LT(worst, 1e-9) << "joint " << n;  // 8e-12 rad at rk4, dt 1 ms
    EXPECT_NEAR(testing::column(ctx, "joints", "q" + n).back(), goal[j], 1e-6) << "joint " << n;
    EXPECT_EQ(testing::column(ctx, "joints", "q" + n + "_ref").back(), goal[j]) << "joint " << n;
  }
}

}  // namespace
}  // namespace blocksim
