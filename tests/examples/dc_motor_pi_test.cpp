// diagrams/examples/dc_motor_pi.yaml against scipy.signal.lsim of its closed loop, built by hand in Python
// from the same physical constants and gains (Debian's python3-scipy, run as /usr/bin/python3: the python3
// first on PATH may lack numpy).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "tests/support/run_blocksim.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

constexpr const char* kPython = "/usr/bin/python3";

// argv: R L Kt Ke J b P I w_ref TIMES_FILE; prints "w V" per time. Closed-loop state s = [w, i, xi] with
// V = P (r - w) + xi, xi' = I (r - w), L i' = V - R i - Ke w, J w' = Kt i - b w:
//   s' = A s + B r,  [w, V] = C s + D r.
constexpr const char* kLsim = R"(import sys
import numpy as np
from scipy import signal
R, L, Kt, Ke, J, b, P, I, r = map(float, sys.argv[1:10])
t = np.loadtxt(sys.argv[10], ndmin=1)
A = np.array([[-b / J, Kt / J, 0.0],
              [-(Ke + P) / L, -R / L, 1.0 / L],
              [-I, 0.0, 0.0]])
B = np.array([[0.0], [P / L], [I]])
C = np.array([[1.0, 0.0, 0.0], [-P, 0.0, 1.0]])
D = np.array([[0.0], [P]])
_, y, _ = signal.lsim((A, B, C, D), np.full(t.size, r), t)
for w, v in y:
    print(repr(float(w)), repr(float(v)))
)";

TEST(DcMotorPi, UnsaturatedResponseMatchesScipyLsimOfTheClosedLoop) {
  const testing::ProcessResult probe = testing::run_program(kPython, {"-c", "import numpy, scipy.signal"});
  ASSERT_EQ(probe.status, 0) << kPython << " cannot import numpy and scipy.signal (install Debian's "
                             << "python3-scipy): this test needs them for its reference solution\n"
                             << probe.err;

  const std::string file = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/examples/dc_motor_pi.yaml";
  auto d = Diagram::load(file);
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto t = testing::column(ctx, "scope", "t");
  const auto w = testing::column(ctx, "scope", "w");
  const auto v = testing::column(ctx, "scope", "V");
  ASSERT_EQ(t.size(), 301u);

  // The constants as the diagram has them (its parameters block), so a change there must be made here too.
  const double R = 1.0, L = 0.5, Kt = 0.01, Ke = 0.01, J = 0.01, b = 0.1, P = 100, I = 200, r = 0.1,
               Vmax = 12;
  // The response is the unsaturated one only if V stays inside the limit (V(0+) = P r, then a peak a little
  // above it while the integral builds up).
  EXPECT_DOUBLE_EQ(v[0], P * r);
  for (double vk : v) ASSERT_LT(std::abs(vk), 0.9 * Vmax);

  testing::TempDir dir;
  std::ostringstream times;
  times.precision(17);
  for (double tk : t) times << tk << "\n";
  const std::string times_file = dir.write("t.txt", times.str());
  const std::string script = dir.write("lsim.py", kLsim);
  std::vector<std::string> args = {script};
  for (double x : {R, L, Kt, Ke, J, b, P, I, r}) {
    std::ostringstream s;
    s.precision(17);
    s << x;
    args.push_back(s.str());
  }
  args.push_back(times_file);
  const testing::ProcessResult py = testing::run_program(kPython, args);
  ASSERT_EQ(py.status, 0) << py.err;

  std::istringstream in(py.out);
  double w_max = 0, v_max = 0;
  std::vector<double> w_ref, v_ref;
  for (double a, c; in >> a >> c;) {
    w_ref.push_back(a), v_ref.push_back(c);
    w_max = std::max(w_max, std::abs(a)), v_max = std::max(v_max, std::abs(c));
  }
  ASSERT_EQ(w_ref.size(), t.size()) << py.out;
  EXPECT_NEAR(w_ref.back(), r, 1e-3 * r);  // integral action: the loop has settled on the setpoint
  for (size_t k = 0; k < t.size(); ++k) {
    // 1e-6 relative, with a floor of 1e-6 of the signal's range where it passes through zero
    EXPECT_NEAR(w[k], w_ref[k], 1e-6 * std::max(std::abs(w_ref[k]), 1e-3 * w_max)) << "t = " << t[k];
    EXPECT_NEAR(v[k], v_ref[k], 1e-6 * std::max(std::abs(v_ref[k]), 1e-3 * v_max)) << "t = " << t[k];
  }
}

}  // namespace
}  // namespace blocksim
