// The discrete LTI blocks against scipy.signal on the same coefficients and input: an independent
// implementation (dlsim for the transfer function, zero-pole and state-space forms, lfilter for the
// filter's z^-1 convention). Debian's /usr/bin/python3 with python3-scipy (scripts/setup-deps.sh installs
// it) runs the reference; without it the test fails, saying so, rather than passing unchecked.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/run_helpers.hpp"
#include "tests/support/run_python.hpp"

namespace blocksim {
namespace {

using testing::run_python;

std::vector<std::vector<double>> parse_rows(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(std::stod(f));
    rows.push_back(row);
  }
  return rows;
}

TEST(DlsimScipy, DiscreteLtiBlocksMatchScipySignal) {
  testing::TempDir dir;
  auto d = testing::load_text(dir, R"(name: dlsim
solver: {method: rk4, t_end: 5.0, dt: 0.1}
blocks:
  - {name: u, type: sine, params: {amplitude: 1, frequency: 3, bias: 0.5}}
  - {name: tf, type: discrete_transfer_fcn, sample_time: 0.1,
     params: {num: [0.5, -0.3, 0.1], den: [2, -2.4, 1]}}
  - {name: filt, type: discrete_filter, sample_time: 0.1, params: {num: [0.2, 0.3], den: [1, -0.5, 0.06]}}
  - {name: zpk, type: discrete_zero_pole, sample_time: 0.1,
     params: {zeros: [-0.5], poles: [[0.7, 0], [0.5, 0.4]], gain: 0.3}}
  - {name: ss, type: discrete_state_space, sample_time: 0.1,
     params: {A: [[0.8, 0.2], [-0.1, 0.6]], B: [[1], [0.5]], C: [[1, -1]], D: [[0.2]], x0: [0.5, -0.2]}}
  - {name: scope, type: scope, params: {file: y.csv, labels: [tf, filt, zpk, ss]}}
connections: [u -> tf, u -> filt, u -> zpk, u -> ss, tf -> scope.u1, filt -> scope.u2, zpk -> scope.u3,
              ss -> scope.u4]
)");
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);

  int status = 0;
  const std::string out = run_python(dir, R"(
import numpy as np
from scipy import signal
T, n = 0.1, 51
u = 1.0 * np.sin(3.0 * (np.arange(n) * T)) + 0.5
ys = [
    signal.dlsim(([0.5, -0.3, 0.1], [2.0, -2.4, 1.0], T), u)[1][:, 0],
    signal.lfilter([0.2, 0.3], [1.0, -0.5, 0.06], u),
    signal.dlsim(([-0.5], [0.7, 0.5 + 0.4j, 0.5 - 0.4j], 0.3, T), u)[1][:, 0],
    signal.dlsim((np.array([[0.8, 0.2], [-0.1, 0.6]]), np.array([[1.0], [0.5]]), np.array([[1.0, -1.0]]),
                  np.array([[0.2]]), T), u, x0=[0.5, -0.2])[1][:, 0],
]
for y in ys:
    print(",".join(repr(float(v)) for v in y))
)",
                                     status);
  ASSERT_EQ(status, 0) << "/usr/bin/python3 with numpy and scipy is needed for this test (Debian packages "
                       << "python3-numpy and python3-scipy; scripts/setup-deps.sh installs them). It said:\n"
                       << out;
  const auto ref = parse_rows(out);
  ASSERT_EQ(ref.size(), 4u) << out;
  const char* labels[] = {"tf", "filt", "zpk", "ss"};
  for (size_t b = 0; b < 4; ++b) {
    const auto y = testing::column(ctx, "scope", labels[b]);
    ASSERT_EQ(y.size(), ref[b].size()) << labels[b];
    double worst = 0, scale = 0;
    for (size_t k = 0; k < y.size(); ++k) {
      worst = std::max(worst, std::abs(y[k] - ref[b][k]));
      scale = std::max(scale, std::abs(ref[b][k]));
    }
    EXPECT_GT(scale, 0.1) << labels[b];  // a response, not a run of zeros
    EXPECT_LT(worst, 1e-12 * scale) << labels[b];
  }
}

}  // namespace
}  // namespace blocksim
