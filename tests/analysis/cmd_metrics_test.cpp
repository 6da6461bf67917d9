// `blocksim metrics` end to end: a first-order step response written as a scope file, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "tests/support/run_blocksim.hpp"
#include "util/number_format.hpp"

namespace blocksim::testing {
namespace {

// Scope file of y = 1 − e^{−(t−1)/τ} after a reference step at t = 1, plus a ±1 20 Hz square-ish torque.
std::string first_order_csv(double tau) {
  std::string s = "t,q1[rad],q1_ref[rad],tau1[Nm]\n";
  for (int i = 0; i <= 4000; ++i) {
    const double t = i * 1e-3;
    const double y = t < 1 ? 0 : 1 - std::exp(-(t - 1) / tau);
    s += format_number(t) + "," + format_number(y) + "," + (t < 1 ? "0" : "1") + "," +
         ((i / 25) % 2 ? "-1" : "1") + "\n";
  }
  return s;
}

std::vector<std::vector<std::string>> parse_lines(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) rows.push_back(csv_fields(line));
  return rows;
}

TEST(CmdMetrics, FirstOrderStepThroughTheCommand) {
  const TempDir dir;
  const double tau = 0.4;
  const std::string csv = dir.write("joints.csv", first_order_csv(tau));
  const ProcessResult r = run_blocksim({"metrics", csv, "--torque", "tau1"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = parse_lines(r.out);
  ASSERT_EQ(rows.size(), 3u) << r.out;
  ASSERT_EQ(rows[0].size(), 13u);
  EXPECT_EQ(rows[0][2], "rise_time_s");
  EXPECT_EQ(rows[1][0], "q1[rad]");
  EXPECT_EQ(std::stod(rows[1][1]), 0);
  EXPECT_NEAR(std::stod(rows[1][2]), tau * std::log(9.0), 1e-5);
  EXPECT_NEAR(std::stod(rows[1][3]), tau * std::log(50.0), 1e-5);  // counted from the step at t = 1
  EXPECT_EQ(rows[1][10], "");
  EXPECT_EQ(rows[2][0], "tau1[Nm]");
  EXPECT_EQ(rows[2][1], "");
  EXPECT_EQ(std::stod(rows[2][10]), 1);
  // Sign flips every 25 samples: 160 flips of 2 in 4 s.
  EXPECT_NEAR(std::stod(rows[2][11]), 160 * 2 / 4.0, 1e-9);
  EXPECT_GT(std::stod(rows[2][12]), 0.9);  // a 20 Hz square wave is nearly all above 5 Hz
}

TEST(CmdMetrics, NeverSettlingPrintsNan) {
  const TempDir dir;
  const std::string csv = dir.write("half.csv", "t,y\n0,0\n1,0.2\n2,0.5\n");
  const ProcessResult r = run_blocksim({"metrics", csv, "--ref", "1", "--format", "md"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| y | 0 | nan | nan |"), std::string::npos) << r.out;
}

TEST(CmdMetrics, BandOption) {
  const TempDir dir;
  const std::string csv = dir.write("ramp.csv", "t,y\n0,0\n1,0.5\n2,1\n3,1\n");
  const ProcessResult r = run_blocksim({"metrics", csv, "--ref", "1", "--band", "0.1"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(parse_lines(r.out)[1][3], "1.8");  // within 10 % from y = 0.9, at t = 1.8
}

TEST(CmdMetrics, InputErrorsExitWith2AndALocation) {
  const TempDir dir;
  const std::string bad = dir.write("bad.csv", "t,a\n0,1\n1,x\n");
  ProcessResult r = run_blocksim({"metrics", bad, "--ref", "1"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, bad + ":3:3: error: 'x' is not a number\n");
  EXPECT_EQ(r.out, "");

  const std::string ragged = dir.write("ragged.csv", "t,a,b\n0,1,2\n1,2\n");
  r = run_blocksim({"metrics", ragged, "--ref", "1"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, ragged + ":3:4: error: row has 2 cells, the header has 3 columns\n");

  r = run_blocksim({"metrics", dir.path() + "/missing.csv"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.csv: error: cannot open file"), std::string::npos);

  const std::string ok = dir.write("ok.csv", "t,q1\n0,0\n1,1\n");
  r = run_blocksim({"metrics", ok, "--ref", "q9"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(":1:1: error: --ref 'q9' is neither a number nor a column"), std::string::npos);
  EXPECT_NE(r.err.find("note: did you mean 'q1'?"), std::string::npos);

  r = run_blocksim({"metrics", ok, "--ref", "1", "--band", "1.5"});
  EXPECT_EQ(r.status, 2);
  r = run_blocksim({"metrics", ok, "--ref", "1", "--format", "xml"});
  EXPECT_EQ(r.status, 2);
}

}  // namespace
}  // namespace blocksim::testing
