// diagrams/examples/dead_time_pi.yaml against the sampled loop computed by hand: the plant K/(T s + 1)
// driven by the controller's held output is exact at any time inside a period, and the dead time 0.35 s =
// 4 Ts - Ts/2 makes each hit read the plant half a period after the hit four periods back (the modified
// z-transform's split of a delay into whole samples and a fraction).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

TEST(DeadTimePi, MatchesTheSampledLoopOfTheModifiedZTransform) {
  auto d = Diagram::load(std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/examples/dead_time_pi.yaml");
  Context ctx(d);
  const RunResult run = simulate(ctx, d->solver());
  ASSERT_TRUE(run.ok) << run.message;
  const auto t = testing::column(ctx, "scope", "t"), u = testing::column(ctx, "scope", "u"),
             yp = testing::column(ctx, "scope", "y_plant"), y = testing::column(ctx, "scope", "y");
  ASSERT_EQ(t.size(), 601u);  // rows every dt = 0.01 s

  // The numbers as the diagram has them, so that a change there must be made here too.
  const double K = 1, T = 1, Ts = 0.1, Kc = 1.25, Ki = 1.25, t_step = 1, r_final = 1;
  constexpr int kRowsPerHit = 10, kDelayRows = 35;  // Ts and theta in rows of 0.01 s
  const int hits = 60;

  // The plant at each hit, y_p[j] = y_p(j Ts), and the controller's output over period j, u[j]; the
  // measurement at hit j is y_p(j Ts - 0.35) = y_p((j - 4) Ts + Ts/2), 0 before t = 0.35.
  const double a = std::exp(-Ts / T), a_half = std::exp(-Ts / 2 / T);
  std::vector<double> plant(hits + 2, 0.0), control(hits + 1, 0.0);
  double integral = 0;
  for (int j = 0; j <= hits; ++j) {
    const double r = j * Ts >= t_step - 1e-12 ? r_final : 0;
    const double measured = j >= 4 ? a_half * plant[j - 4] + K * (1 - a_half) * control[j - 4] : 0;
    const double e = r - measured;
    control[j] = Kc * e + integral;
    integral += Ts * Ki * e;
    plant[j + 1] = a * plant[j] + K * (1 - a) * control[j];
  }

  double peak = 0, peak_t = 0;
  for (size_t row = 0; row < t.size(); ++row) {
    const int j = static_cast<int>(row) / kRowsPerHit;  // the period the row is in
    const double since = t[row] - j * Ts;
    const double want = std::exp(-since / T) * plant[j] + K * (1 - std::exp(-since / T)) * control[j];
    // rk4 at 0.01 on a 1 s time constant: about 1e-12 per step, far below this
    EXPECT_NEAR(yp[row], want, 1e-9) << "t = " << t[row];
    EXPECT_NEAR(u[row], control[j], 1e-9) << "t = " << t[row];
    // The measurement is the plant 35 rows before, to the bit (the delay is a whole number of dt), and
    // exactly 0 until the setpoint's effect has come through the dead time.
    if (row < kDelayRows) {
      EXPECT_EQ(y[row], 0) << "t = " << t[row];
    } else {
      EXPECT_EQ(y[row], yp[row - kDelayRows]) << "t = " << t[row];
    }
    if (t[row] < t_step + 0.35 - 1e-9) {
      EXPECT_EQ(y[row], 0) << "t = " << t[row];
    }
    if (t[row] <= t_step + 1e-9) {
      EXPECT_EQ(yp[row], 0) << "t = " << t[row];
    }
    if (y[row] > peak) peak = y[row], peak_t = t[row];
  }
  EXPECT_GT(y[136], 0);  // and it does move right after t = 1.35
  // The response the yaml's comment states: a 4.7 % overshoot at t = 2.95, within 2 % of 1 from t = 3.73.
  EXPECT_NEAR(peak, 1.0468, 1e-4);
  EXPECT_NEAR(peak_t, 2.95, 1e-9);
  for (size_t row = 373; row < t.size(); ++row) EXPECT_LT(std::abs(y[row] - 1), 0.02) << "t = " << t[row];
  EXPECT_GT(std::abs(y[372] - 1), 0.02);
}

}  // namespace
}  // namespace blocksim
