// A sampled loop - a continuous plant under sampled blocks - linearised in the z-domain at the blocks' rate
// (the plant discretised exactly by zero-order hold), and its continuous equivalent: against the closed
// forms of a ZOH-sampled lag and of a sampled integrator loop's margins, against scipy's cont2discrete,
// and the round trip continuous -> sampled -> continuous.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <regex>
#include <sstream>

#include "design/frequency.hpp"
#include "design/sampling.hpp"
#include "tests/design/design_helpers.hpp"
#include "tests/support/run_blocksim.hpp"
#include "tests/support/run_python.hpp"
#include "util/input_error.hpp"

namespace blocksim::testing {
namespace {

using design::LinearizeOptions;

// u -> a zero-order hold at T -> a continuous plant -> out.
std::string held_plant(const std::string& plant, double T) {
  return R"(name: held
solver: {method: dopri5, t_end: 1}
blocks:
  - {name: u, type: constant, params: {value: 0}}
  - {name: hold, type: zero_order_hold, sample_time: )" +
         std::to_string(T) + R"(}
  - )" + plant + R"(
  - {name: sink, type: terminator}
connections:
  - u -> hold
  - hold -> plant
  - plant -> sink
)";
}

// a / (s + a) held at T: (1 - e^{-aT}) / (z - e^{-aT}), at every frequency up to Nyquist.
TEST(SampledLoop, HeldLagIsItsClosedForm) {
  const double a = 3.0, T = 0.1;
  TempDir dir;
  const std::string path = write_diagram(dir, "lag.yaml", held_plant("{name: plant, type: transfer_fcn, params: {num: [3], den: [1, 3]}}", T));
  LinearizeOptions o;
  o.in = {"u.y"}, o.out = {"plant.y"};
  const auto m = linearize_file(path, o);
  EXPECT_EQ(m.sample_time, T);
  ASSERT_EQ(m.A.rows(), 1);
  const double p = std::exp(-a * T);
  EXPECT_NEAR(m.A(0, 0), p, 1e-12);
  for (double w : {0.01, 0.3, 1.0, 7.0, 20.0, 31.0}) {
    const std::complex<double> z = std::exp(std::complex<double>(0, w * T));
    const std::complex<double> want = (1 - p) / (z - p);
    EXPECT_LT(std::abs(design::response(m, w) - want), 1e-9 * std::abs(want)) << "w = " << w;
  }
  // Its continuous equivalent is the lag again.
  const auto c = design::to_continuous(m);
  EXPECT_EQ(c.sample_time, 0);
  EXPECT_NEAR(c.A(0, 0), -a, 1e-9);
  for (double w : {0.1, 3.0, 30.0}) {
    const std::complex<double> want = a / (std::complex<double>(0, w) + a);
    EXPECT_LT(std::abs(design::response(c, w) - want), 1e-9) << "w = " << w;
  }
}

// The loop k / s under a zero-order hold at T, opened at the hold: L(z) = K / (z - 1), K = k T. With z = e^{jθ},
// |z - 1| = 2 sin(θ/2) and arg(z - 1) = θ/2 + 90 deg: the gain crossover is at θc = 2 asin(K/2), where the
// phase margin is 90 deg - θc/2; the phase reaches -180 deg at Nyquist (θ = π), where |L| = K/2: a gain margin
// of 2 / K.
TEST(SampledLoop, HeldIntegratorLoopMarginsAreTheTextbookOnes) {
  const double k = 5.0, T = 0.05, K = k * T;
  TempDir dir;
  const std::string path = write_diagram(dir, "loop.yaml", R"(name: loop
solver: {method: dopri5, t_end: 1}
blocks:
  - {name: ref, type: constant, params: {value: 0}}
  - {name: err, type: sum, params: {signs: "+-"}}
  - {name: hold, type: zero_order_hold, sample_time: 0.05}
  - {name: ctrl, type: gain, params: {k: 5}}
  - {name: plant, type: transfer_fcn, params: {num: [1], den: [1, 0]}}
connections:
  - ref -> err.u1
  - plant -> err.u2
  - err -> hold
  - hold -> ctrl
  - ctrl -> plant
)");
  const auto r = run_blocksim({"margins", path, "--loop", "hold.y"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto value = [&](const std::string& key) {
    std::smatch mt;
    EXPECT_TRUE(std::regex_search(r.out, mt, std::regex("(^|\n)" + key + ": ([^\n]+)"))) << key << "\n" << r.out;
    return std::stod(mt[2]);
  };
  const double theta = 2 * std::asin(K / 2), wc = theta / T;
  const double pm = 90 - theta / 2 * 180 / std::numbers::pi;
  EXPECT_EQ(value("sample_time"), T);
  EXPECT_NEAR(value("gain_crossover_rad_s"), wc, 1e-9 * wc);
  EXPECT_NEAR(value("phase_margin_deg"), pm, 1e-9 * pm);
  EXPECT_NEAR(value("delay_margin_s"), pm * std::numbers::pi / 180 / wc, 1e-9);
  EXPECT_NEAR(value("gain_margin"), 2 / K, 1e-9 * 2 / K);
  EXPECT_NEAR(value("upper_gain_margin_db"), 20 * std::log10(2 / K), 1e-9);
  EXPECT_NEAR(value("phase_crossover_rad_s"), std::numbers::pi / T, 1e-6);
}

// diagrams/examples/discrete_pi.yaml: the PI (kp z + ki T - kp) / (z - 1) at T = 0.01 on 1 / (0.2 s + 1), held:
// L(z) = (kp z + ki T - kp) / (z - 1) (1 - p) / (z - p), p = e^{-T/0.2}. Its phase crossover is at Nyquist
// (z = -1), where the gain margin is 2 (1 + p) / ((2 kp - ki T)(1 - p)); the gain crossover from brentq on L.
TEST(SampledLoop, DiscretePiOnAHeldLagHasTheTextbookMargins) {
  const std::string path = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/examples/discrete_pi.yaml";
  const auto r = run_blocksim({"margins", path, "--loop", "pi.y", "--poles"});
  ASSERT_EQ(r.status, 0) << r.err;
  const double kp = 2, ki = 10, T = 0.01, p = std::exp(-T / 0.2);
  const double gm = 2 * (1 + p) / ((2 * kp - ki * T) * (1 - p));
  const auto value = [&](const std::string& key) {
    std::smatch mt;
    EXPECT_TRUE(std::regex_search(r.out, mt, std::regex("(^|\n)" + key + ": ([^\n]+)"))) << key << "\n" << r.out;
    return std::stod(mt[2]);
  };
  EXPECT_NEAR(value("gain_margin"), gm, 1e-9 * gm);
  EXPECT_NEAR(value("phase_crossover_rad_s"), std::numbers::pi / T, 1e-9);
  TempDir dir;
  int status = 0;
  const std::string out = run_python(dir, R"(
import numpy as np
from scipy.optimize import brentq
kp, ki, T = 2.0, 10.0, 0.01
p = np.exp(-T / 0.2)
L = lambda w: (lambda z: (kp * z + ki * T - kp) / (z - 1) * (1 - p) / (z - p))(np.exp(1j * w * T))
wc = brentq(lambda w: abs(L(w)) - 1, 0.1, 300, xtol=1e-14, rtol=1e-15)
print('%.17g %.17g' % (wc, 180 + np.degrees(np.angle(L(wc)))))
)",
                                      status);
  ASSERT_EQ(status, 0) << out;
  std::istringstream in(out);
  double wc = 0, pm = 0;
  in >> wc >> pm;
  EXPECT_NEAR(value("gain_crossover_rad_s"), wc, 1e-8 * wc);
  EXPECT_NEAR(value("phase_margin_deg"), pm, 1e-8 * pm);
}

// A second-order plant held at T against scipy.signal.cont2discrete(..., method='zoh').
TEST(SampledLoop, HeldPlantMatchesScipyCont2discrete) {
  TempDir dir;
  const std::string path = write_diagram(
      dir, "ss.yaml",
      held_plant("{name: plant, type: state_space, params: {A: [[0, 1], [-4, -0.6]], B: [[0], [2]], C: [[1, 0.5]], D: [[0.1]]}}", 0.07));
  const std::string model = dir.path() + "/model.py";
  const auto r = run_blocksim({"linearize", path, "--in", "u.y", "--out", "plant.y", "--format", "numpy", "-o", model});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("sampled, T = 0.07 s"), std::string::npos) << r.err;
  int status = 0;
  const std::string out = run_python(dir, R"(
import numpy as np, scipy.signal as sg
exec(open(')" + model + R"(').read())
Ad, Bd, Cd, Dd, dt = sg.cont2discrete((np.array([[0, 1], [-4, -0.6]]), np.array([[0], [2]]), np.array([[1, 0.5]]), np.array([[0.1]])), 0.07, method='zoh')
err = max(np.max(np.abs(A - Ad)), np.max(np.abs(B - Bd)), np.max(np.abs(C - Cd)), np.max(np.abs(D - Dd)))
print(err)
assert Ts == 0.07 and err < 1e-9, err
)",
                                      status);
  EXPECT_EQ(status, 0) << out;
}

// d2c(c2d(G)) = G for a random stable (and an oscillating) plant.
TEST(SampledLoop, ContinuousEquivalentInvertsTheHold) {
  design::LinearModel g;
  g.A.resize(3, 3), g.B.resize(3, 2), g.C.resize(1, 3), g.D.resize(1, 2);
  g.A << -1.3, 0.4, 0.2, -2.0, -0.5, 1.1, 0.3, -0.7, -2.4;
  g.B << 1, 0, 0.5, -1, 0.2, 0.3;
  g.C << 1, -2, 0.5;
  g.D << 0, 0.1;
  for (double T : {0.01, 0.2, 1.0}) {
    const auto back = design::to_continuous(design::to_discrete(g, T));
    EXPECT_LT((back.A - g.A).cwiseAbs().maxCoeff(), 1e-10) << "T = " << T;
    EXPECT_LT((back.B - g.B).cwiseAbs().maxCoeff(), 1e-10) << "T = " << T;
    EXPECT_EQ(back.C, g.C);
    EXPECT_EQ(back.D, g.D);
  }
}

// A pole at z = 0 (a delay) or on the negative real axis has no continuous equivalent.
TEST(SampledLoop, NoContinuousEquivalentIsAnError) {
  for (double z : {0.0, -0.5}) {
    design::LinearModel m;
    m.A = Eigen::MatrixXd::Constant(1, 1, z), m.B = Eigen::MatrixXd::Ones(1, 1);
    m.C = Eigen::MatrixXd::Ones(1, 1), m.D = Eigen::MatrixXd::Zero(1, 1);
    m.sample_time = 0.1;
    try {
      design::to_continuous(m);
      ADD_FAILURE() << "no error for a pole at " << z;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("negative real axis"), std::string::npos) << e.what();
    }
  }
  TempDir dir;
  const std::string path = write_diagram(dir, "delay.yaml", R"(name: delay
solver: {method: euler, t_end: 1, dt: 0.1}
blocks:
  - {name: u, type: constant, params: {value: 0}}
  - {name: d, type: unit_delay, sample_time: 0.1}
  - {name: sink, type: terminator}
connections:
  - u -> d
  - d -> sink
)");
  const auto r = run_blocksim({"linearize", path, "--in", "u.y", "--out", "d.y", "--continuous"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("pure delay"), std::string::npos) << r.err;
}

// Sampled blocks at two rates: an error naming both rates and their blocks.
TEST(SampledLoop, TwoRatesAreAnErrorNamingThem) {
  TempDir dir;
  const std::string path = write_diagram(dir, "rates.yaml", R"(name: rates
solver: {method: dopri5, t_end: 1}
blocks:
  - {name: u, type: constant, params: {value: 0}}
  - {name: fast, type: zero_order_hold, sample_time: 0.01}
  - {name: slow, type: zero_order_hold, sample_time: 0.05}
  - {name: plant, type: transfer_fcn, params: {num: [1], den: [1, 1]}}
  - {name: sink, type: terminator}
connections:
  - u -> fast
  - fast -> slow
  - slow -> plant
  - plant -> sink
)");
  const auto r = run_blocksim({"linearize", path, "--in", "u.y", "--out", "plant.y"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("0.01 s ('fast')"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0.05 s ('slow')"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace blocksim::testing
