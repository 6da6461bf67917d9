// Chattering as torque direction reversals (analysis/reversals.hpp), against hand-made signals and against
// the awk counter of the old demo script it replaces.
#include "analysis/reversals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "tests/support/temp_dir.hpp"

namespace blocksim::analysis {
namespace {

std::size_t count(const std::vector<double>& x, double threshold = 1.0) {
  return count_reversals(x, threshold);
}

TEST(Reversals, ConstantAndShortSignalsHaveNone) {
  EXPECT_EQ(count({}), 0u);
  EXPECT_EQ(count({3}), 0u);
  EXPECT_EQ(count({2, 2, 2, 2}), 0u);
}

TEST(Reversals, SignSwitchingReversesEverySample) {
  // The first move (0 -> 5) sets the direction; each later swing of 10 is a reversal.
  EXPECT_EQ(count({0, 5, -5, 5, -5}), 3u);
}

TEST(Reversals, WigglesBelowTheThresholdDoNotCount) {
  EXPECT_EQ(count({0, 0.5, 0, 0.5, 0, 0.5}), 0u);
  EXPECT_EQ(count({0, 5, 4.5, 5, 4.5, 5}), 0u);  // moving up, back by only 0.5 from each extreme
}

TEST(Reversals, TheFirstMoveIsMeasuredFromTheFirstSample) {
  // Before a direction is set the extreme follows the signal, and the direction is set only once the signal
  // is a threshold away from its first sample: -0.6 then +0.6 is a swing of 1.2 but neither sample is 1 from
  // 0.
  EXPECT_EQ(count({0, -0.6, 0.6}), 0u);
  EXPECT_EQ(count({0, -0.6, 0.6, 1.0, 0.0}), 1u);  // up by 1 from the first sample, then back by 1
}

TEST(Reversals, ASwingOfExactlyTheThresholdCounts) {
  EXPECT_EQ(count({0, 1, 0}), 1u);
  EXPECT_EQ(count({0, 1, 0.001}), 0u);
  EXPECT_EQ(count({0, -2, -1}), 1u);
  EXPECT_EQ(count({0, 0.5, 0}, 0.5), 1u);
}

TEST(Reversals, ATallTransientAddsOne) {
  EXPECT_EQ(count({0, 100, 400, 1000, 50, 50, 50, 49.5}), 1u);
}

TEST(Reversals, PerSecondOverTheRecord) {
  const std::vector<double> t = {0, 1, 2, 3, 4}, x = {0, 5, -5, 5, -5};
  EXPECT_DOUBLE_EQ(reversals_per_s(t, x, 1.0), 0.75);
  const std::vector<double> t0 = {2, 2};
  EXPECT_EQ(reversals_per_s(t0, std::vector<double>{0, 5}, 1.0), 0.0);
  EXPECT_THROW(count_reversals(x, 0.0), std::invalid_argument);
}

TEST(Reversals, RootMeanSquare) {
  EXPECT_DOUBLE_EQ(root_mean_square(std::vector<double>{3, -4}), std::sqrt(12.5));
  EXPECT_EQ(root_mean_square(std::vector<double>{}), 0.0);
}

// The awk program scripts/demo.sh used (one column), on a signal with a transient, a chattering stretch and
// slow wiggles: the C++ counter must give the same count.
TEST(Reversals, SameCountAsTheOldAwkCounter) {
  if (std::system("command -v awk >/dev/null 2>&1") != 0) GTEST_SKIP() << "no awk";
  testing::TempDir dir;
  std::vector<double> t, x;
  std::string csv = "t,tau1\n";
  for (int k = 0; k <= 2000; ++k) {
    const double tk = k * 0.001;
    double v = 300 * std::exp(-tk * 20) + 3 * std::sin(tk * 40);
    if (k > 300 && k < 700) v += (k % 3 == 0 ? 2.5 : -2.5);
    if (k > 1500) v += 0.7 * std::sin(tk * 900);
    t.push_back(tk), x.push_back(v);
    char line[64];
    std::snprintf(line, sizeof line, "%.17g,%.17g\n", tk, v);
    csv += line;
  }
  const std::string in = dir.write("torque.csv", csv), out = dir.file("out.txt");
  const std::string awk =
      "awk -F, 'NR == 1 { next } { v = $2 + 0; if (NR == 2) { ext = v; dir = 0; first = v; next }"
      " if (dir >= 0 && v > ext) { ext = v; if (dir == 0 && v - first >= 1) dir = 1 }"
      " else if (dir <= 0 && v < ext) { ext = v; if (dir == 0 && first - v >= 1) dir = -1 }"
      " else if (dir > 0 && ext - v >= 1) { r++; dir = -1; ext = v }"
      " else if (dir < 0 && v - ext >= 1) { r++; dir = 1; ext = v } } END { print r + 0 }' '" +
      in + "' > '" + out + "'";
  ASSERT_EQ(std::system(awk.c_str()), 0);
  std::size_t expected = 0;
  std::ifstream(out) >> expected;
  EXPECT_GT(expected, 100u);
  EXPECT_EQ(count_reversals(x, 1.0), expected);
  EXPECT_DOUBLE_EQ(reversals_per_s(t, x, 1.0), static_cast<double>(expected) / 2.0);
}

}  // namespace
}  // namespace blocksim::analysis
