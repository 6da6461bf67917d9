#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::refused_with;

// The breakpoints, sorted, against the expected times to 1e-12 (they are sums of the segment times).
void expect_times(std::vector<double> got, const std::vector<double>& expected) {
  std::sort(got.begin(), got.end());
  ASSERT_EQ(got.size(), expected.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], expected[i], 1e-12) << "breakpoint " << i;
}

// 0 -> 2 in one segment of 4 s with 1 s blends. Corners at 0.5 and 4.5 s, line velocity 0.5. In the
// first blend, s = t: qd = 0.5 h(s), h = 10 s^3 - 15 s^4 + 6 s^5, and q its integral.
TEST(MstrajBlock, OneSegmentByHand) {
  BlockHarness h(make_block("mstraj", "{q0: 0, via: [2], durations: 4, t_acc: 1}"), {});
  h.outputs(0.5);  // h(0.5) = 1/2, h'(0.5) = 15/8, integral of h over [0, 0.5] = 5/64
  EXPECT_NEAR(h.output(0)[0], 0.5 * 5.0 / 64, 1e-15);
  EXPECT_NEAR(h.output(1)[0], 0.25, 1e-15);
  EXPECT_NEAR(h.output(2)[0], 0.5 * 15.0 / 8, 1e-15);
  h.outputs(1.0);  // the blend's end, on the line q = 0.5 (t - 0.5)
  EXPECT_NEAR(h.output(0)[0], 0.25, 1e-15);
  EXPECT_NEAR(h.output(1)[0], 0.5, 1e-15);
  EXPECT_NEAR(h.output(2)[0], 0, 1e-15);
  h.outputs(2.5);  // the middle of the line and of the motion
  EXPECT_NEAR(h.output(0)[0], 1, 1e-15);
  EXPECT_NEAR(h.output(1)[0], 0.5, 1e-15);
  EXPECT_EQ(h.output(2)[0], 0);
  h.outputs(4.5);  // the last blend's middle: the goal less 5/64 of dv t_acc
  EXPECT_NEAR(h.output(0)[0], 2 - 0.5 * 5.0 / 64, 1e-15);
  EXPECT_NEAR(h.output(2)[0], -0.5 * 15.0 / 8, 1e-15);
  for (double t : {5.0, 9.0}) {  // at rest at the goal: the motion lasts durations + t_acc
    h.outputs(t);
    EXPECT_NEAR(h.output(0)[0], 2, 1e-15);
    EXPECT_EQ(h.output(1)[0], 0);
    EXPECT_EQ(h.output(2)[0], 0);
  }
  h.outputs(0);
  EXPECT_EQ(h.output(0)[0], 0);
  EXPECT_EQ(h.output(1)[0], 0);
}

// Two joints through two via points: (0, 0) -> (1, 2) in 2 s -> (3, 2) in 1 s, t_acc 0.4, from t = 1.
const char* kTwoSegments = "{q0: [0, 0], via: [[1, 2], [3, 2]], durations: [2, 1], t_acc: 0.4, t_start: 1}";

TEST(MstrajBlock, PassesEachViaPointWithinFiveSixtyFourthsOfTheBlend) {
  BlockHarness h(make_block("mstraj", kTwoSegments), {});
  ASSERT_EQ(h.output_width(0), 2);
  // Corner of the via point (1, 2) at 1 + 0.2 + 2 = 3.2 s; velocities (0.5, 1) before it, (2, 0) after.
  h.outputs(3.2);
  EXPECT_NEAR(h.output(0)[0], 1 + (2 - 0.5) * 0.4 * 5 / 64, 1e-14);
  EXPECT_NEAR(h.output(0)[1], 2 + (0 - 1) * 0.4 * 5 / 64, 1e-14);
  EXPECT_NEAR(h.output(1)[0], (0.5 + 2) / 2, 1e-14);  // halfway through the velocity change
  EXPECT_NEAR(h.output(1)[1], 0.5, 1e-14);
  h.outputs(4.4);  // the goal, reached at 1 + 2 + 1 + 0.4 s
  EXPECT_NEAR(h.output(0)[0], 3, 1e-14);
  EXPECT_NEAR(h.output(0)[1], 2, 1e-14);
  EXPECT_EQ(h.output(1)[0], 0);
}

TEST(MstrajBlock, PositionVelocityAndAccelerationAreContinuousAtEveryJoin) {
  BlockHarness h(make_block("mstraj", kTwoSegments), {});
  const auto joins = h.breakpoints(100);
  expect_times(joins, {1, 1.4, 3.0, 3.4, 4.0, 4.4});
  const double eps = 1e-9;
  for (double t : joins) {
    const std::vector<double> q_before = h.outputs(t - eps), v_before = h.output(1), a_before = h.output(2);
    const std::vector<double> q_after = h.outputs(t + eps), v_after = h.output(1), a_after = h.output(2);
    for (size_t j = 0; j < 2; ++j) {
      EXPECT_NEAR(q_before[j], q_after[j], 1e-8) << "t = " << t;
      EXPECT_NEAR(v_before[j], v_after[j], 1e-7) << "t = " << t;
      EXPECT_NEAR(a_before[j], a_after[j], 1e-6) << "t = " << t;
    }
  }
}

TEST(MstrajBlock, VelocityAndAccelerationAreTheDerivativesOfPosition) {
  BlockHarness h(make_block("mstraj", kTwoSegments), {});
  const double dt = 1e-5;
  for (double t : {1.1, 1.3, 2.2, 3.1, 3.3, 3.7, 4.1, 4.35}) {
    const std::vector<double> qm = h.outputs(t - dt), vm = h.output(1);
    const std::vector<double> qp = h.outputs(t + dt), vp = h.output(1);
    h.outputs(t);
    for (size_t j = 0; j < 2; ++j) {
      EXPECT_NEAR(h.output(1)[j], (qp[j] - qm[j]) / (2 * dt), 1e-8) << "t = " << t;
      EXPECT_NEAR(h.output(2)[j], (vp[j] - vm[j]) / (2 * dt), 1e-5) << "t = " << t;
    }
  }
}

// With qd_max each segment takes the time its slowest joint needs: (0, 0) -> (1, 0.5) at (0.5, 1) needs
// max(1 / 0.5, 0.5 / 1) = 2 s; (1, 0.5) -> (1, 0.6) needs 0.1 s, raised to t_acc = 0.3; the motion lasts
// 2 + 0.3 + 0.3 s, its blends centred on 0.15, 2.15 and 2.45 s. The speed never
// exceeds the limit (a blend's velocity moves monotonically between those of its segments).
TEST(MstrajBlock, QdMaxSetsTheSegmentTimes) {
  BlockHarness h(
      make_block("mstraj", "{q0: [0, 0], via: [[1, 0.5], [1, 0.6]], qd_max: [0.5, 1], t_acc: 0.3}"), {});
  expect_times(h.breakpoints(100), {0.3, 2.0, 2.3, 2.3, 2.6});
  h.outputs(1.0);
  EXPECT_NEAR(h.output(1)[0], 0.5, 1e-15);
  EXPECT_NEAR(h.output(1)[1], 0.25, 1e-15);
  for (double t = 0; t < 3; t += 0.01) {
    h.outputs(t);
    EXPECT_LE(std::abs(h.output(1)[0]), 0.5 + 1e-15) << t;
    EXPECT_LE(std::abs(h.output(1)[1]), 1 + 1e-15) << t;
  }
  h.outputs(2.6);
  EXPECT_NEAR(h.output(0)[0], 1, 1e-15);
  EXPECT_NEAR(h.output(0)[1], 0.6, 1e-15);
}

TEST(MstrajBlock, RefusesBadParameters) {
  EXPECT_TRUE(refused_with("mstraj", "{q0: 0, via: [1], t_acc: 0.5}", {}, "either durations or qd_max"));
  EXPECT_TRUE(refused_with("mstraj", "{q0: 0, via: [1], durations: 1, qd_max: 1, t_acc: 0.5}", {},
                           "either durations or qd_max"));
  EXPECT_TRUE(refused_with("mstraj", "{q0: 0, via: [[1], [2]], durations: [1, 0.2], t_acc: 0.5}", {},
                           "segment 2 lasts"));
  EXPECT_TRUE(refused_with("mstraj", "{q0: 0, via: [1], durations: 1, t_acc: 0}", {}, "t_acc"));
  EXPECT_TRUE(refused_with("mstraj", "{q0: [0, 0, 0], via: [[1, 2]], durations: 1, t_acc: 0.5}", {}, "q0"));
  EXPECT_TRUE(
      refused_with("mstraj", "{q0: 0, via: [[1], [2]], durations: [1, 1, 1], t_acc: 0.5}", {}, "durations"));
  EXPECT_TRUE(refused_with("mstraj", "{q0: 0, via: [1], qd_max: 0, t_acc: 0.5}", {}, "qd_max"));
}

}  // namespace
}  // namespace blocksim
