// blocksim bode and margins against scipy.signal (Debian's python3-scipy) and against the closed-form
// margins of a sampled PI loop.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

#include "design/frequency.hpp"
#include "tests/design/design_helpers.hpp"
#include "tests/support/run_blocksim.hpp"
#include "tests/support/run_python.hpp"

namespace blocksim::testing {
namespace {

std::string tf_diagram(const std::string& num, const std::string& den) {
  return R"(name: tf
solver: {method: dopri5, t_end: 1}
blocks:
  - {name: u, type: constant, params: {value: 0}}
  - {name: g, type: transfer_fcn, params: {num: )" + num + ", den: " + den + R"(}}
  - {name: sink, type: terminator}
connections:
  - u -> g
  - g -> sink
)";
}

double value_of(const std::string& yaml, const std::string& key) {
  const std::regex re("(^|\n)" + key + ": ([^\n]+)");
  std::smatch m;
  if (!std::regex_search(yaml, m, re)) return std::nan("");
  const std::string v = m[2];
  if (v == ".inf") return INFINITY;
  if (v == ".nan") return NAN;
  return std::stod(v);
}

struct Case {
  const char* num;
  const char* den;
};

// Transfer functions with an integrator, a resonance, a zero and a pure lag; each with a gain and a phase
// crossover except the last (no phase crossover: an infinite gain margin).
const Case kCases[] = {{"[10]", "[1, 6, 5, 0]"},
                       {"[4, 12]", "[1, 0.4, 4, 0]"},
                       {"[50, 5]", "[1, 11, 10.5, 0.5, 0]"},
                       {"[3]", "[1, 1]"}};

TEST(Bode, MatchesScipy) {
  for (const Case& c : kCases) {
    TempDir dir;
    const std::string path = write_diagram(dir, "tf.yaml", tf_diagram(c.num, c.den));
    const std::string csv = dir.path() + "/bode.csv";
    const auto r = run_blocksim({"bode", path, "--in", "u.y", "--out", "g.y", "--w-min", "0.01", "--w-max", "100",
                                 "--points", "301", "--csv", csv});
    ASSERT_EQ(r.status, 0) << r.err;
    int status = 0;
    const std::string out = run_python(dir, std::string(R"(
import numpy as np, scipy.signal as sg
d = np.loadtxt(')") + csv + R"(', delimiter=',', skiprows=1)
w, mag, ph = d[:, 0], d[:, 1], d[:, 2]
assert np.allclose(w, np.logspace(-2, 2, 301), rtol=1e-12, atol=0)
_, h = sg.freqresp(sg.TransferFunction()" + c.num + ", " + c.den + R"(), w)
m_rel = np.max(np.abs(10 ** (mag / 20) / np.abs(h) - 1))
dph = (ph - np.degrees(np.angle(h)) + 180) % 360 - 180
p_rel = np.max(np.abs(dph) / np.maximum(1, np.abs(ph)))
jump = np.max(np.abs(np.diff(ph)))  # unwrapped: no 360 jumps
print(m_rel, p_rel, jump)
assert m_rel < 1e-9 and p_rel < 1e-9 and jump < 90, (m_rel, p_rel, jump)
)",
                                      status);
    EXPECT_EQ(status, 0) << c.num << "/" << c.den << ": " << out;
  }
}

TEST(Margins, MatchScipy) {
  for (const Case& c : kCases) {
    TempDir dir;
    const std::string path = write_diagram(dir, "tf.yaml", tf_diagram(c.num, c.den));
    const auto r = run_blocksim({"margins", path, "--in", "u.y", "--out", "g.y", "--w-min", "0.001", "--w-max", "1000"});
    ASSERT_EQ(r.status, 0) << r.err;
    // The crossovers found independently: brentq over a grid on scipy's response.
    int status = 0;
    const std::string out = run_python(dir, std::string(R"(
import numpy as np, scipy.signal as sg
from scipy.optimize import brentq
G = sg.TransferFunction()") + c.num + ", " + c.den + R"()
h = lambda w: sg.freqresp(G, [w])[1][0]
ws = np.logspace(-3, 3, 20001)
H = sg.freqresp(G, ws)[1]
pm = wc = gm = wp = float('inf')
for a, b, ha, hb in zip(ws[:-1], ws[1:], H[:-1], H[1:]):
    if (abs(ha) - 1) * (abs(hb) - 1) < 0:
        w = brentq(lambda x: abs(h(x)) - 1, a, b, xtol=1e-15, rtol=1e-15)
        p = 180 + np.degrees(np.angle(h(w)))
        p = p - 360 if p > 180 else p
        if abs(p) < abs(pm): pm, wc = p, w
    if ha.imag * hb.imag < 0:
        w = brentq(lambda x: h(x).imag, a, b, xtol=1e-15, rtol=1e-15)
        if h(w).real < 0 and abs(20 * np.log10(1 / abs(h(w)))) < abs(20 * np.log10(gm)):
            gm, wp = 1 / abs(h(w)), w
print(' '.join('%.17g' % (float(v) if np.isfinite(v) else -1.0) for v in (gm, wp, pm, wc)))
)",
                                      status);
    ASSERT_EQ(status, 0) << out;
    std::istringstream in(out);
    double gm = 0, wp = 0, pm = 0, wc = 0;
    in >> gm >> wp >> pm >> wc;  // -1: none (infinite)
    ASSERT_FALSE(in.fail()) << out;
    if (gm < 0) gm = INFINITY, wp = INFINITY;
    const auto near = [](double got, double want) {
      if (std::isinf(want)) return std::isinf(got) || std::isnan(got);
      return std::abs(got - want) <= 1e-9 * std::abs(want);
    };
    EXPECT_TRUE(near(value_of(r.out, "gain_margin"), gm)) << r.out << " want " << gm;
    if (std::isfinite(wp)) {
      EXPECT_TRUE(near(value_of(r.out, "phase_crossover_rad_s"), wp)) << r.out << " want " << wp;
    }
    EXPECT_TRUE(near(value_of(r.out, "phase_margin_deg"), pm)) << r.out << " want " << pm;
    EXPECT_TRUE(near(value_of(r.out, "gain_crossover_rad_s"), wc)) << r.out << " want " << wc;
    // An unstable loop (negative phase margin) has no delay to spare: 0.
    const double dm = pm > 0 ? pm * std::numbers::pi / 180 / wc : 0;
    if (dm == 0) EXPECT_EQ(value_of(r.out, "delay_margin_s"), 0) << r.out;
    else EXPECT_TRUE(near(value_of(r.out, "delay_margin_s"), dm)) << r.out;
  }
  // The textbook case: 10 / (s (s+1) (s+5)) crosses -180 deg at w = sqrt(5), where |L| = 1/3.
  TempDir dir;
  const auto r = run_blocksim({"margins", write_diagram(dir, "tf.yaml", tf_diagram("[10]", "[1, 6, 5, 0]")), "--in", "u.y",
                               "--out", "g.y"});
  EXPECT_NEAR(value_of(r.out, "gain_margin"), 3.0, 3e-12) << r.out;
  EXPECT_NEAR(value_of(r.out, "phase_crossover_rad_s"), std::sqrt(5.0), 3e-12) << r.out;
}

// A PI controller sampled at T on a plant g z^-1 (a unit delay and a gain), the loop opened at the
// controller's output: L(z) = g (kp + ki T / (z - 1)) / z = (a + b / (z - 1)) / z, a = g kp, b = g ki T. On
// the unit circle 1 / (e^{jt} - 1) = -1/2 - (j/2) cot(t/2), so C = (a - b/2) - j (b/2) cot(t/2) and |L| = |C|:
// the gain crosses 1 where cot(t/2) = sqrt(1 - (a - b/2)^2) / (b/2), with PM = 180 + arg C - t (deg). With
// a > b/2 the phase arg C - t falls to -180 deg only at z = -1 (t = pi), where L = -(a - b/2): GM = 1 / (a - b/2).
TEST(Margins, SampledPiLoopMatchesTheClosedForm) {
  TempDir dir;
  const double T = 0.05, kp = 0.75, ki = 5, g = 0.8;
  const std::string path = write_diagram(dir, "dpi.yaml", R"(name: dpi
solver: {method: euler, t_end: 1, dt: 0.05}
blocks:
  - {name: ref, type: constant, params: {value: 0}}
  - {name: pi, type: pid_controller, params: {p: 0.75, i: 5, integrator_method: forward_euler}, sample_time: 0.05}
  - {name: delay, type: unit_delay, sample_time: 0.05}
  - {name: plant, type: gain, params: {k: 0.8}}
connections:
  - ref -> pi.setpoint
  - pi -> delay
  - delay -> plant
  - plant -> pi.measurement
)");
  const auto r = run_blocksim({"margins", path, "--loop", "pi.control"});
  ASSERT_EQ(r.status, 0) << r.err;
  const double a = g * kp, b = g * ki * T;
  ASSERT_GT(a, b / 2);
  const double gm = 1 / (a - b / 2);
  const double t = 2 * std::atan((b / 2) / std::sqrt(1 - (a - b / 2) * (a - b / 2)));
  const std::complex<double> z = std::exp(std::complex<double>(0, t));
  const std::complex<double> C = a + b / (z - 1.0), L = C / z;
  const double pm = 180 + std::arg(C) * 180 / std::numbers::pi - t * 180 / std::numbers::pi;
  EXPECT_NEAR(std::abs(L), 1.0, 1e-12);  // the closed form itself
  EXPECT_NEAR(value_of(r.out, "sample_time"), T, 0) << r.out;
  EXPECT_NEAR(value_of(r.out, "gain_margin"), gm, 1e-7 * gm) << r.out;
  EXPECT_NEAR(value_of(r.out, "phase_crossover_rad_s"), std::numbers::pi / T, 1e-6) << r.out;
  EXPECT_NEAR(value_of(r.out, "phase_margin_deg"), pm, 1e-6) << r.out;
  EXPECT_NEAR(value_of(r.out, "gain_crossover_rad_s"), t / T, 1e-6 * t / T) << r.out;
  EXPECT_NEAR(value_of(r.out, "delay_margin_s"), pm * std::numbers::pi / 180 / (t / T), 1e-6) << r.out;
}

// Two inputs and two outputs: one curve per pair, labelled, each against numpy's C (jw I - A)^-1 B + D.
TEST(Bode, MimoGivesACurvePerPair) {
  TempDir dir;
  const std::string path = write_diagram(dir, "mimo.yaml", R"(name: mimo
solver: {method: dopri5, t_end: 1}
blocks:
  - {name: u1, type: constant, params: {value: 0}}
  - {name: u2, type: constant, params: {value: 0}}
  - {name: in, type: mux, params: {inputs: 2}}
  - {name: sys, type: state_space, params: {A: [[-1, 2], [-3, -0.5]], B: [[1, 0], [0.5, 2]], C: [[1, 0], [0.3, 1]], D: [[0, 0.1], [0, 0]]}}
  - {name: sink, type: terminator}
connections:
  - u1 -> in.u1
  - u2 -> in.u2
  - in -> sys
  - sys -> sink
)");
  const std::string csv = dir.path() + "/bode.csv", png = dir.path() + "/bode.png";
  const auto r = run_blocksim({"bode", path, "--in", "u1.y", "--in", "u2.y", "--out", "sys.y", "--w-min", "0.1", "--w-max",
                               "100", "--points", "201", "--csv", csv, "-o", png});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::ifstream(png).good());
  int status = 0;
  const std::string out = run_python(dir, std::string(R"(
import numpy as np
lines = open(')") + csv + R"(').read().splitlines()
assert lines[0] == ('w_rad_s,sys.y[0] / u1.y magnitude_db,sys.y[0] / u1.y phase_deg,sys.y[0] / u2.y magnitude_db,'
                    'sys.y[0] / u2.y phase_deg,sys.y[1] / u1.y magnitude_db,sys.y[1] / u1.y phase_deg,'
                    'sys.y[1] / u2.y magnitude_db,sys.y[1] / u2.y phase_deg'), lines[0]
d = np.loadtxt(lines[1:], delimiter=',')
A = np.array([[-1, 2], [-3, -0.5]]); B = np.array([[1, 0], [0.5, 2]]); C = np.array([[1, 0], [0.3, 1]]); D = np.array([[0, 0.1], [0, 0]])
worst = 0
for k, w in enumerate(d[:, 0]):
    G = C @ np.linalg.solve(1j * w * np.eye(2) - A, B) + D
    for o in range(2):
        for i in range(2):
            c = 1 + 2 * (2 * o + i)
            worst = max(worst, abs(10 ** (d[k, c] / 20) / abs(G[o, i]) - 1))
            dph = (d[k, c + 1] - np.degrees(np.angle(G[o, i])) + 180) % 360 - 180
            worst = max(worst, abs(dph) / 180)
print(worst)
assert worst < 1e-9, worst
)",
                                    status);
  EXPECT_EQ(status, 0) << out;
}

}  // namespace
}  // namespace blocksim::testing
